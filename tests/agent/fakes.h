// Fake hardware for testing the agent without MuJoCo: a first-order arm that follows its setpoint
// and a hand whose fingers stop at per-finger obstacles.
#pragma once

#include <algorithm>

#include "agent/hardware.h"

namespace wg::agent::testing {

// Joints follow the setpoint with a lag; an optional "wall" stops joint `blocked_joint` at a value.
class FakeArm : public ArmInterface {
 public:
  ArmReading Read() const override { return reading_; }
  void Command(const ArmSetpoint& sp) override { setpoint_ = sp; }
  void Advance(double dt) {
    reading_.time += dt;
    if (setpoint_.mode == ArmControlMode::kJointImpedance) {
      const Vector7 before = reading_.q;
      reading_.q += (setpoint_.q_d - reading_.q) * std::min(1.0, dt / lag_);
      if (blocked_joint_ >= 0)
        reading_.q(blocked_joint_) = std::min(reading_.q(blocked_joint_), wall_);
      reading_.qdot = (reading_.q - before) / dt;
    } else {
      core::Pose& X = reading_.X_WE;
      X.translation() +=
          (setpoint_.X_WE_d.translation() - X.translation()) * std::min(1.0, dt / lag_);
      X.linear() = setpoint_.X_WE_d.linear();
    }
    reading_.tau_measured = tau_ext_ + reading_.tau_model;
  }
  void Block(int joint, double wall) { blocked_joint_ = joint, wall_ = wall; }
  ArmReading& reading() { return reading_; }
  const ArmSetpoint& setpoint() const { return setpoint_; }
  Vector7 tau_ext_ = Vector7::Zero();

 private:
  ArmReading reading_;
  ArmSetpoint setpoint_;
  double lag_ = 0.01;
  int blocked_joint_ = -1;
  double wall_ = 0;
};

// Each joint moves towards its target at most at max_velocity; finger k stops at obstacle_[k].
class FakeHand : public HandInterface {
 public:
  HandReading Read() const override { return reading_; }
  void Command(const HandSetpoint& sp) override { setpoint_ = sp; }
  void Advance(double dt) {
    for (int k = 0; k < 4; ++k) {
      const double step =
          std::clamp(setpoint_.target(k) - reading_.q(k), -setpoint_.max_velocity(k) * dt,
                     setpoint_.max_velocity(k) * dt);
      reading_.q(k) += step;
      if (k > 0 && reading_.q(k) > obstacle_(k - 1)) {
        reading_.q(k) = obstacle_(k - 1);
        reading_.tactile.segment<24>(24 * k).setConstant(0.5);  // the pad presses on the obstacle
      }
    }
  }
  Eigen::Vector3d obstacle_ = Eigen::Vector3d::Constant(10);
  const HandSetpoint& setpoint() const { return setpoint_; }

 private:
  HandReading reading_;
  HandSetpoint setpoint_;
};

}  // namespace wg::agent::testing
