// Virtual effector e_gr (paper III-C, IV-D): MoveGripper as a trapezoidal velocity profile per
// joint within the maximum velocities, the current limits passed to the motors; reads the joint
// positions and the 96-cell tactile vector psi; detects finger contacts; performs Grasp.
#pragma once

#include <array>
#include <string>

#include "agent/effector_status.h"
#include "agent/hardware.h"
#include "core/interpolation.h"
#include "core/plan.h"

namespace wg::agent {

struct GripperConfig {
  double acceleration = 8.0;                        // [rad/s^2] of the trapezoidal profiles
  double contact_joint_error = 1.0 * M_PI / 180.0;  // a finger lagging its command by more: contact
  double contact_pressure = 4.0 / 256.0;  // [N/cm^2] a pad cell above this: contact (4 counts)
  double settle_speed = 0.02;             // [rad/s] fingers slower than this have stopped
  double settle_time = 0.1;               // [s] stopped this long after the profile: done
  double timeout = 2.0;  // [s] after the profile, done even if a finger still creeps
};

struct GraspCheck {
  bool ok = false;
  std::array<bool, 3> finger_contact{};
  TactileVector psi = TactileVector::Zero();
  std::string reason;
};

class GripperEffector {
 public:
  explicit GripperEffector(HandInterface& hand, GripperConfig config = {});

  void StartMove(const core::MoveGripperAction& action, double t_now);
  // One control step (1 ms): streams the profile, reports running/done.
  EffectorStatus Step(double t_now);
  const EffectorStatus& status() const { return status_; }

  // Finger k (0..2 = F1..F3) is in contact when its joint error exceeds contact_joint_error or
  // its fingertip pad reads above contact_pressure.
  std::array<bool, 3> FingerContacts() const;
  // The paper's Grasp action: reads psi and checks that every finger has contact.
  GraspCheck Grasp() const;

  const HandReading& reading() const { return reading_; }
  const HandSetpoint& setpoint() const { return setpoint_; }
  // The profile's commanded velocity of joint k at the last step [rad/s].
  double profile_velocity(int k) const { return profile_velocity_(k); }

 private:
  HandInterface& hand_;
  GripperConfig config_;
  HandReading reading_;
  HandSetpoint setpoint_;
  EffectorStatus status_;
  std::array<core::Trapezoid, 4> profile_{};
  Eigen::Vector4d start_ = Eigen::Vector4d::Zero(), goal_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d profile_velocity_ = Eigen::Vector4d::Zero();
  double t_start_ = 0, t_profile_end_ = 0, t_still_ = -1, last_t_ = 0;
  Eigen::Vector4d last_q_ = Eigen::Vector4d::Zero();
  bool moving_ = false;
};

}  // namespace wg::agent
