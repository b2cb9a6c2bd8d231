#include "agent/gripper_effector.h"

#include <cmath>
#include <cstdio>

#include "robot/barrett_hand.h"

namespace wg::agent {

GripperEffector::GripperEffector(HandInterface& hand, GripperConfig config)
    : hand_(hand), config_(config) {
  reading_ = hand_.Read();
  setpoint_.target = reading_.q;
  start_ = goal_ = reading_.q;
}

void GripperEffector::StartMove(const core::MoveGripperAction& action, double t_now) {
  reading_ = hand_.Read();
  start_ = setpoint_.target;  // continue from the last command
  // the hand's joint ranges (spread 0..pi, proximal 0..140 deg): the motors stop there, and a goal
  // beyond them would look like a finger lagging its command, i.e. like a contact
  const Eigen::Vector4d hi = robot::barrett::MotorUpperLimits();
  goal_ = action.q.cwiseMax(Eigen::Vector4d::Zero()).cwiseMin(hi);
  t_profile_end_ = t_now;
  for (int k = 0; k < 4; ++k) {
    profile_[k] =
        core::Trapezoid::Make(std::abs(goal_(k) - start_(k)), action.qdot(k), config_.acceleration);
    t_profile_end_ = std::max(t_profile_end_, t_now + profile_[k].Duration());
  }
  // the motors' own limiter sits just above the profile so it never clips it
  setpoint_.max_velocity = action.qdot * 1.05;
  setpoint_.max_current = action.current;
  t_start_ = t_now;
  t_still_ = -1;
  moving_ = true;
  status_ = {EffectorState::kRunning, ""};
}

EffectorStatus GripperEffector::Step(double t_now) {
  reading_ = hand_.Read();
  if (moving_) {
    const double s = t_now - t_start_;
    for (int k = 0; k < 4; ++k) {
      const double dir = goal_(k) >= start_(k) ? 1.0 : -1.0;
      setpoint_.target(k) = start_(k) + dir * profile_[k].Position(s);
      profile_velocity_(k) = dir * profile_[k].Velocity(s);
    }
    if (t_now >= t_profile_end_) {
      setpoint_.target = goal_;
      profile_velocity_.setZero();
      // done once the fingers have stopped (at the goal or stalled on an object)
      const double dt = t_now - last_t_;
      const double speed = dt > 0 ? (reading_.q - last_q_).cwiseAbs().maxCoeff() / dt : 0.0;
      if (speed > config_.settle_speed) {
        t_still_ = -1;
      } else if (t_still_ < 0) {
        t_still_ = t_now;
      }
      if (t_now - t_profile_end_ >= config_.timeout ||
          (t_still_ >= 0 && t_now - t_still_ >= config_.settle_time)) {
        moving_ = false;
        status_ = {EffectorState::kDone, ""};
      }
    }
  }
  last_q_ = reading_.q;
  last_t_ = t_now;
  hand_.Command(setpoint_);
  return status_;
}

std::array<bool, 3> GripperEffector::FingerContacts() const {
  std::array<bool, 3> contact{};
  for (int k = 0; k < 3; ++k) {
    const bool lagging =
        std::abs(setpoint_.target(k + 1) - reading_.q(k + 1)) > config_.contact_joint_error;
    const bool touching =
        reading_.tactile.segment<24>(24 * (k + 1)).maxCoeff() > config_.contact_pressure;
    contact[k] = lagging || touching;
  }
  return contact;
}

GraspCheck GripperEffector::Grasp() const {
  GraspCheck g;
  g.psi = reading_.tactile;
  g.finger_contact = FingerContacts();
  g.ok = true;
  for (int k = 0; k < 3; ++k) {
    if (g.finger_contact[k]) continue;
    g.ok = false;
    char msg[160];
    std::snprintf(msg, sizeof(msg),
                  "%sfinger F%d has no contact (joint error %.2f deg, pad max %.3f N/cm^2)",
                  g.reason.empty() ? "" : "; ", k + 1,
                  std::abs(setpoint_.target(k + 1) - reading_.q(k + 1)) * 180 / M_PI,
                  reading_.tactile.segment<24>(24 * (k + 1)).maxCoeff());
    g.reason += msg;
  }
  return g;
}

}  // namespace wg::agent
