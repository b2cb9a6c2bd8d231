// Virtual effector e_man (paper III-B): turns MoveJoint / MoveTask actions into 1 kHz setpoints for
// the arm, watches the tracking error, and estimates the external wrench at the tool.
// Behaviours: joint-impedance motion with cubic Hermite splines through <q, qdot, t> waypoints,
// Cartesian-impedance motion with linear + slerp interpolation of <X_WE, t> waypoints, idle (holds
// the last setpoint). When the joint error (joint mode) or the hand pose error (Cartesian mode)
// exceeds the tolerances kept in its memory, it reports an error naming the joint or axis and stops
// commanding motion (holds where the arm is).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agent/effector_status.h"
#include "agent/hardware.h"
#include "core/plan.h"
#include "core/wrench.h"

namespace wg::agent {

struct ManipulatorConfig {
  double joint_tolerance = 0.05;     // [rad] |q_d - q| per joint
  double position_tolerance = 0.03;  // [m] hand position error in Cartesian mode
  double rotation_tolerance = 0.25;  // [rad] hand rotation error in Cartesian mode
  double settle_time = 0.3;          // [s] after the last waypoint before the motion counts as done
  Vector7 joint_stiffness = (Vector7() << 1000, 1000, 800, 800, 400, 300, 200).finished();
  double joint_damping = 0.7;
  // pre-grasp and grasping Cartesian stiffness (the paper's code: 1000 N/m, 300 Nm/rad; 500, 150)
  Vector6 free_stiffness = (Vector6() << 1000, 1000, 1000, 300, 300, 300).finished();
  Vector6 grasping_stiffness = (Vector6() << 500, 500, 500, 150, 150, 150).finished();
  double cartesian_damping = 0.7;
};

class ManipulatorEffector {
 public:
  explicit ManipulatorEffector(ArmInterface& arm, ManipulatorConfig config = {});

  // Starts a motion from the current state; the previous one is replaced.
  void StartJoint(const core::MoveJointAction& action, double t_now);
  void StartTask(const core::MoveTaskAction& action, double t_now);
  // Holds the arm where it is (joint impedance at the measured configuration).
  void HoldHere();
  // Selects the default Cartesian stiffness: grasping (softer) or free.
  void SetGrasping(bool grasping) { grasping_ = grasping; }
  // The controller's load data from now on (mass 0: none); see ArmSetpoint.
  void SetLoad(double mass, const Eigen::Vector3d& com_E) {
    setpoint_.load_mass = mass;
    setpoint_.load_com_E = com_E;
  }

  // One control step: reads the arm, writes its setpoint, checks tolerances. Call once per 1 ms.
  EffectorStatus Step(double t_now);
  const EffectorStatus& status() const { return status_; }

  // External wrench on the hand estimated from joint torques (tau_measured - tau_model through the
  // Jacobian), expressed in E about E's origin; from the last Step.
  core::Wrench EstimatedToolWrench() const { return wrench_E_; }
  const ArmSetpoint& setpoint() const { return setpoint_; }
  const ArmReading& reading() const { return reading_; }
  // Largest tracking error of the current motion so far: joint [rad] or position [m].
  double max_tracking_error() const { return max_error_; }
  const ManipulatorConfig& config() const { return config_; }

 private:
  enum class Motion { kNone, kJoint, kTask };
  void Fail(const std::string& reason);
  void EstimateWrench();

  ArmInterface& arm_;
  ManipulatorConfig config_;
  ArmReading reading_;
  ArmSetpoint setpoint_;
  EffectorStatus status_;
  Motion motion_ = Motion::kNone;
  bool grasping_ = false;
  bool have_setpoint_ = false;
  double t_start_ = 0, t_end_ = 0;
  std::vector<double> times_;  // waypoint times from t_start_ (first = 0: the start state)
  std::vector<Vector7> q_way_, v_way_;
  std::vector<core::Pose> X_way_;
  std::vector<Vector7> q_null_way_;                    // null-space targets at the task waypoints
  Eigen::Vector3d pivot_E_ = Eigen::Vector3d::Zero();  // of the running MoveTask
  core::Wrench wrench_E_ = core::Wrench::Zero();
  double max_error_ = 0;
};

}  // namespace wg::agent
