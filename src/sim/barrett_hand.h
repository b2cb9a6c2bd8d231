// The simulated BarrettHand BH8-280 controller (the real effector E_gr): four motors (spread,
// F1, F2, F3), each position controlled with a maximum velocity and a current (torque) limit,
// driving its finger through a non-back-drivable worm gear and the TorqueSwitch clutch.
//
// Model, per finger (all angles are the proximal joint's, distal = proximal / 3 while coupled):
// - the motor setpoint theta moves towards the target at most at the maximum velocity; the motor
//   torque is tau = kp (theta - q) + kd (theta_dot - q_dot), clamped to +-(current limit x
//   torque_per_amp); a blocked finger therefore squeezes with the current-limited torque;
// - worm brake: while the motor closes the finger, the finger cannot be pushed back open beyond the
//   largest angle it reached (a one-way stiff spring), and it keeps the torque it was wound to
//   while blocked even when the current drops, as the real worm is not back-drivable; opening
//   releases both;
// - TorqueSwitch: when the proximal link is blocked (speed below blocked_speed) with the motor
//   torque at or above breakaway_torque for breakaway_time, the clutch slips: the proximal link is
//   locked at its break angle q_b, the distal coupling (an equality constraint) is switched off and
//   the motor drives the distal alone towards theta / 3; it re-engages when the setpoint opens back
//   below q_b.
// - spread: F1 and F2 mirrored through an equality, one position-controlled motor.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <string>

#include "robot/barrett_hand.h"

namespace wg::sim {

// Every constant of the controller model below, in one place: the controller reads them from here
// and nowhere else, and the grasp generator keys its grasp sets on Serialise() (a changed hand must
// never reuse grasps made with the old one). The defaults are the shipped hand.
struct HandControllerParams {
  // Joint torque per ampere of motor current at the finger joints: 0.0177 Nm/A (motor constant)
  // x 125 (proximal reduction, libbarrett's J2_RATIO) x ~0.45 (worm efficiency).
  double torque_per_amp = 1.0;     // [Nm/A]
  double motor_kp = 20.0;          // [Nm/rad] motor position loop, at the joint
  double motor_kd = 0.3;           // [Nm s/rad]
  double spread_kp = 30.0;         // [Nm/rad] the spread motor's position loop
  double spread_kd = 0.5;          // [Nm s/rad]
  double brake_kp = 150.0;         // [Nm/rad] stiffness of the worm's hold
  double brake_kd = 0.5;           // [Nm s/rad]
  double brake_max = 10.0;         // [Nm] the worm strips beyond this
  double preload_fraction = 0.95;  // a blocked motor at this share of its limit winds the worm
  double breakaway_torque = 1.0;   // [Nm] proximal torque at which the clutch slips
  double breakaway_time = 0.02;    // [s] the torque must persist this long
  double blocked_speed = 0.05;     // [rad/s] a finger slower than this is blocked
  double angle_tolerance = 1e-3;   // [rad] closing / distal-stop / re-engage hysteresis
  // the motor limits Reset sets, held until the next SetCommand: they drive the hand while it
  // holds its preshape, e.g. during the grasp generator's approach
  double reset_velocity = 2.0;  // [rad/s]
  double reset_current = 1.5;   // [A]

  // Every field, with full precision, in declaration order.
  std::string Serialise() const;
};

using robot::barrett::kDistalMax;
using robot::barrett::kProximalMax;
using robot::barrett::kSpreadMax;

// Motor order: 0 spread, 1 F1, 2 F2, 3 F3. Angles: spread and proximal joint angles [rad].
struct HandCommand {
  Eigen::Vector4d target = Eigen::Vector4d::Zero();
  Eigen::Vector4d max_velocity = Eigen::Vector4d::Constant(2.0);  // [rad/s]
  Eigen::Vector4d max_current = Eigen::Vector4d::Constant(1.5);   // [A]
};

struct HandState {
  Eigen::Vector4d q = Eigen::Vector4d::Zero();         // spread, F1/F2/F3 proximal
  Eigen::Vector3d q_distal = Eigen::Vector3d::Zero();  // F1/F2/F3 distal (relative) joint
  Eigen::Vector4d setpoint = Eigen::Vector4d::Zero();  // motor setpoints theta
  Eigen::Vector4d torque = Eigen::Vector4d::Zero();    // motor torque at the joint
  std::array<bool, 3> broken_away{false, false, false};
};

class BarrettHandController {
 public:
  // Looks the hand's joints, actuators and couplings up by name; throws std::runtime_error when
  // the model has no BarrettHand. `m` must outlive the controller (its eq_active is switched).
  explicit BarrettHandController(mjModel* m, const HandControllerParams& params = {});
  const HandControllerParams& params() const { return params_; }

  // Sets the hand's configuration directly (before the simulation starts): joints, setpoints,
  // brakes, and a command holding q with the reset limits (none of an earlier command survives).
  void Reset(mjData* d, const Eigen::Vector4d& q);
  void SetCommand(const HandCommand& command);
  const HandCommand& command() const { return command_; }

  // One control step: writes the finger actuator controls of `d`. Call before mj_step.
  void Update(mjData* d, double dt);
  HandState State(const mjData* d) const;

 private:
  struct Finger {
    int prox_qpos, prox_dof, dist_qpos, dist_dof;
    int prox_act, dist_act, coupling_eq;
    bool broken = false;
    double q_break = 0;
    double q_hold = 0;  // worm brake: largest angle reached while closing
    double blocked_time = 0;
    double tau_locked = 0;  // worm preload: the largest motor torque wound in while blocked
  };
  double MotorTorque(double theta, double theta_dot, double q, double qdot, double limit) const;

  mjModel* m_;
  HandControllerParams params_;
  HandCommand command_;
  std::array<Finger, 3> fingers_{};
  int spread_qpos_, spread_dof_, spread_act_;
  Eigen::Vector4d theta_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d theta_dot_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d torque_ = Eigen::Vector4d::Zero();
};

}  // namespace wg::sim
