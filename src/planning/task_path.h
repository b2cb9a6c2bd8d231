// Task-space trajectory check (the paper's step 5, also used for the straight approach): the hand
// frame E moves through a list of poses X_WE_k, by slerp in orientation and linearly in the
// position of a point fixed in E (as the Cartesian effector interpolates MoveTask). The motion is
// sampled at a stated step; at each sample the IK is solved with the free joint at its previous
// value and its neighbours, the solution closest to the previous configuration is kept (bounded
// joint jump: the closed form can jump branches near singularities, which the arm could not
// follow), and the configuration is collision-checked. The result is a MoveTask segment list with
// durations that respect a maximum Cartesian speed, and the joint configuration at the end.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/plan.h"
#include "core/pose.h"
#include "core/status.h"
#include "planning/ik_lwr.h"

namespace wg::planning {

struct TaskPathOptions {
  double position_step = 0.005;             // [m] between samples
  double rotation_step = 2.0 * M_PI / 180;  // [rad] between samples
  double max_joint_jump = 0.15;             // [rad] largest joint change between two samples
  int free_neighbours = 2;  // free joint tried at q_prev +- k increments, k = 0..free_neighbours
  // When no solution is near enough at a sample: every free value within max_joint_jump is
  // tried, then the sample is split into this many finer steps (see SolveAcrossFreeJoint).
  int split_steps = 4;
  double max_linear_speed = 0.05;  // [m/s] of E
  double max_angular_speed = 0.5;  // [rad/s] of E
  // The joint speeds implied by the samples must stay below this fraction of the limits.
  double joint_velocity_fraction = 1.0;
  // The point of E that moves straight while E turns (core::InterpolatePose): the carried object's
  // centre for the carry, as the Cartesian effector interpolates it (MoveTaskAction::pivot_E).
  Eigen::Vector3d pivot_E = Eigen::Vector3d::Zero();
};

struct TaskPathResult {
  core::Status status;                  // fails naming the segment, the sample and the reason
  std::vector<core::TaskWaypoint> s_r;  // one per target pose
  std::vector<core::Vector7> q;         // the configuration at every sample, start included
  core::Vector7 q_end = core::Vector7::Zero();
  int samples = 0;
  double ik_seconds = 0, check_seconds = 0;
};

// Thread-safe validity of a configuration; returns "" when valid, else why not.
using ConfigurationCheck = std::function<std::string(const core::Vector7&)>;

// Precondition: ik and v_max describe the same arm; `X_WB` is the arm base; `durations` is empty
// or as long as X_WE_targets (a value <= 0: the duration the speed limits give; a shorter given
// duration is kept, as the user asked for it, but the joint-speed check still applies).
TaskPathResult CheckTaskPath(const LwrIk& ik, const core::Pose& X_WB, const core::Vector7& v_max,
                             const core::Vector7& q_start, const core::Pose& X_WE_start,
                             const std::vector<core::Pose>& X_WE_targets,
                             const std::vector<double>& durations, const ConfigurationCheck& check,
                             const TaskPathOptions& options = {});

// The IK solution for X_WE closest to q_prev with the free joint near q_prev's (see above), or
// nullopt. Used for single poses (the pre-grasp) too.
std::optional<IkSolution> SolveNear(const LwrIk& ik, const core::Pose& X_WB, const core::Pose& X_WE,
                                    const core::Vector7& q_prev, double max_jump,
                                    int free_neighbours);

// The retry of a sample X_to that SolveNear could not reach from q_from (at X_from): the whole
// free-joint range within one jump, then the step split into options.split_steps; the split's
// intermediate configurations are appended to q_between. nullopt: the path is discontinuous here.
std::optional<IkSolution> SolveAcrossFreeJoint(const LwrIk& ik, const core::Pose& X_WB,
                                               const core::Pose& X_from, const core::Pose& X_to,
                                               const core::Vector7& q_from,
                                               const TaskPathOptions& options,
                                               std::vector<core::Vector7>* q_between);

}  // namespace wg::planning
