// The manipulation plan P of the paper (Table I): a list of actions, read and written as YAML
// (JSON, a subset of YAML, is read too and can be written).
//
//   actions:
//     - MoveGripper: {q: [spread, f1, f2, f3], qdot: [4 max velocities], current: [4 max currents
//     A]}
//     - MoveJoint:   {s_q: [{q: [7], qdot: [7], t: seconds}, ...], stiffness: [7] (opt), damping: z
//     (opt)}
//     - Grasp:       {}
//     - MoveTask:    {s_r: [{pose: [x, y, z, qw, qx, qy, qz], t: seconds}, ...],
//                     stiffness: [kx, ky, kz, krx, kry, krz] (opt), damping: z (opt)}
//
// Segment semantics: every element is a waypoint reached `t` seconds after the previous one (the
// first after the motion starts, from the configuration the arm is in); t is a duration, > 0.
// MoveJoint interpolates with cubic Hermite splines through (q, qdot); MoveTask interpolates the
// hand frame E linearly in position and by slerp in orientation; poses are X_WE (hand frame in the
// world).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/pose.h"

namespace wg::core {

// The shortest segment a plan may hold: one control step of the 1 kHz loop (a shorter one would
// ask for a jump within a step; the planner never writes one).
constexpr double kMinSegmentDuration = 0.001;  // [s]

struct JointWaypoint {
  Vector7 q = Vector7::Zero();
  Vector7 qdot = Vector7::Zero();
  double t = 0;
};
struct TaskWaypoint {
  Pose X_WE = Pose::Identity();
  double t = 0;
  // The arm configuration the planner reaches this pose with (plan key "q", omitted when absent):
  // the Cartesian impedance's null-space target moves towards it along the segment, so that the
  // redundant arm takes the elbow path that was checked (against joint limits and collisions)
  // instead of drifting back to where the motion began.
  std::optional<Vector7> q;
};

struct MoveJointAction {
  std::vector<JointWaypoint> s_q;
  std::optional<Vector7> stiffness;  // [Nm/rad]; the effector's default when absent
  std::optional<double> damping;     // damping ratio
};
struct MoveTaskAction {
  std::vector<TaskWaypoint> s_r;
  // The point of E's frame that moves straight between waypoints while E turns (InterpolatePose):
  // the carried object's centre for the carry, so the object turns about it as the task states;
  // E's origin (zero) otherwise. Plan key "pivot" [x y z], in E, omitted when zero.
  Eigen::Vector3d pivot_E = Eigen::Vector3d::Zero();
  std::optional<Vector6> stiffness;  // [N/m x3, Nm/rad x3]
  std::optional<double> damping;
};
struct MoveGripperAction {
  Eigen::Vector4d q = Eigen::Vector4d::Zero();
  Eigen::Vector4d qdot = Eigen::Vector4d::Constant(1.0);
  Eigen::Vector4d current = Eigen::Vector4d::Constant(1.5);
};
struct GraspAction {};

using PlanAction = std::variant<MoveJointAction, MoveTaskAction, MoveGripperAction, GraspAction>;

struct Plan {
  std::vector<PlanAction> actions;
};

// Name of an action as written in files: "MoveJoint", "MoveTask", "MoveGripper", "Grasp".
std::string ActionName(const PlanAction& action);

// Reads a plan file (YAML or JSON). Throws InputError naming the file, the action index and the
// field ("actions[2].MoveJoint.s_q[0].q") for: unknown actions, wrong vector lengths, missing
// fields, non-positive durations, zero-norm quaternions, non-finite numbers.
Plan LoadPlan(const std::string& path);
Plan ParsePlan(const std::string& text, const std::string& source);

std::string PlanToYaml(const Plan& plan);
std::string PlanToJson(const Plan& plan, int indent = 2);
// Writes YAML (or JSON when the path ends in .json) atomically (temporary file + rename).
void SavePlan(const Plan& plan, const std::string& path);

}  // namespace wg::core
