// Task-space trajectory check (the paper's step 5, also used for the straight approach): the hand
// frame E moves through a list of poses X_WE_k, by slerp in orientation and linearly in the
// position of a point fixed in E (as the Cartesian effector interpolates MoveTask). The motion is
// sampled at a stated step; at each sample the IK is solved with the free joint at its previous
// value and its neighbours, the solution closest to the previous configuration is kept (bounded
// joint jump: the closed form can jump branches near singularities, which the arm could not
// follow), and the configuration is collision-checked. The result is a MoveTask segment list with
// durations that respect a maximum Cartesian speed, and the joint configuration at the end.
//
// That walk is greedy: it keeps the free joint near where it was, so a path that the arm can only
// follow by moving its elbow early (around the wrist singularity, away from the table) is called
// discontinuous. When the walk fails past the start, SearchTaskPath (task_path_search.h) searches
// the same samples over every free-joint value and IK branch before the path is given up.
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
  // [rad] every sample's configuration keeps this far inside each joint's limits. The arm follows
  // the path with an impedance controller whose tracking error is a few hundredths of a radian;
  // a path that rides a limit (the walk can, by moving the free joint) makes that joint stop
  // against it while the hand falls behind its goal.
  double limit_margin = 0.1;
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
  // The search after a failed walk: the free joint on a grid of this step [rad] (the walk's
  // continuity bound still applies between samples); false keeps the greedy walk's verdict.
  bool search_on_failure = true;
  double search_free_step = 0.05;
  // The search finds a path, then collision-checks it; a colliding sample's reachable
  // configurations are all checked and the search is repeated, at most this many times.
  int search_max_repairs = 12;
  // Added per sample to the search's path cost ||dq||^2, times the IK cost of the configuration
  // (ik_lwr.h), so that among continuous paths it keeps away from joint limits and the wrist
  // singularity as the IK ranking does. A joint step of 0.03 rad costs 9e-4.
  double search_ik_cost_weight = 1e-2;
};

// The samples CheckTaskPath (and the search) visit: the poses, and the time between a sample and
// the one before it; segment[k] holds target k's first sample index, count and duration.
struct TaskPathSamples {
  struct Segment {
    int first = 0, n = 0;
    double t = 0;  // [s]
  };
  std::vector<core::Pose> X_WE;
  std::vector<double> dt;
  std::vector<Segment> segments;
};
TaskPathSamples SampleTaskPath(const core::Pose& X_WE_start,
                               const std::vector<core::Pose>& X_WE_targets,
                               const std::vector<double>& durations,
                               const TaskPathOptions& options);
// "segment k, sample i/n" of sample index j, as failures name it.
std::string SampleName(const TaskPathSamples& samples, int j);
// Whether sample j is the last of its segment, i.e. at the segment's target pose.
bool IsLastOfItsSegment(const TaskPathSamples& samples, int j);
// The largest |dq_i| / dt / v_max_i: 1 is a joint at its speed limit.
double JointSpeedRatio(const core::Vector7& dq, double dt, const core::Vector7& v_max);

struct TaskPathResult {
  core::Status status;                  // fails naming the segment, the sample and the reason
  std::vector<core::TaskWaypoint> s_r;  // one per target pose, with the configuration there
  std::vector<core::Vector7> q;         // the configuration at every sample, start included
  core::Vector7 q_end = core::Vector7::Zero();
  int samples = 0;
  bool searched = false;  // the greedy walk failed and SearchTaskPath gave this result
  // A sample has no IK solution at all: the path fails from every start configuration.
  bool no_solution_at_a_sample = false;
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

// The IK solution for X_WE closest to q_prev with the free joint near q_prev's (see above), at
// least limit_margin inside every joint limit, or nullopt.
std::optional<IkSolution> SolveNear(const LwrIk& ik, const core::Pose& X_WB, const core::Pose& X_WE,
                                    const core::Vector7& q_prev, double max_jump,
                                    int free_neighbours, double limit_margin);

// Whether q is at least `margin` inside each joint's limits.
bool ClearOfLimits(const LwrIk& ik, const core::Vector7& q, double margin);

// The retry of a sample X_to that SolveNear could not reach from q_from (at X_from): the whole
// free-joint range within one jump, then the step split into options.split_steps; the split's
// intermediate configurations are appended to q_between. nullopt: the path is discontinuous here.
std::optional<IkSolution> SolveAcrossFreeJoint(const LwrIk& ik, const core::Pose& X_WB,
                                               const core::Pose& X_from, const core::Pose& X_to,
                                               const core::Vector7& q_from,
                                               const TaskPathOptions& options,
                                               std::vector<core::Vector7>* q_between);

}  // namespace wg::planning
