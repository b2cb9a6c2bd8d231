// Joint-space motion planning (the paper's BiRRT): OMPL's RRTConnect on a 7-D RealVectorStateSpace
// bounded by the joint limits, motions checked at a stated joint-space resolution, then path
// shortcutting, and timing into MoveJoint segments <q, qdot, t> that respect the velocity limits.
//
// Determinism: Plan() calls ompl::RNG::setSeed(seed) and only then creates the OMPL objects (space,
// planner, simplifier), so every random number generator they own is seeded from `seed`; the
// planner stops on an iteration budget (deterministic), with a wall-clock cap only as a safety
// net. Same inputs and seed, same path. OMPL's seed generator is process-global: Plan() calls
// must not run concurrently (the validity function may be called from any thread).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/plan.h"
#include "core/pose.h"
#include "core/status.h"

namespace wg::planning {

struct JointPlannerOptions {
  // Largest joint-space (Euclidean, [rad]) distance between two states checked along a motion.
  // 0.01 rad moves a point 1 m from the axis by 1 cm, the size of the objects' inflation.
  double resolution = 0.01;
  double range = 0.5;          // [rad] RRTConnect's extension step
  int max_iterations = 20000;  // planner loop budget (termination, deterministic)
  double max_seconds = 5.0;    // wall-clock safety cap
  int shortcut_rounds = 2;     // rounds of reduceVertices + shortcutPath
};

struct JointPath {
  core::Status status;
  std::vector<core::Vector7> waypoints;  // start first, goal last, after shortcutting
  double plan_seconds = 0;               // RRTConnect
  double simplify_seconds = 0;           // shortcutting
  long validity_checks = 0;              // calls of the validity function
};

class JointPlanner {
 public:
  // Thread-safe: true when the configuration is valid (collision-free); the limits are checked by
  // the planner.
  using ValidityFn = std::function<bool(const core::Vector7&)>;
  // Says why a configuration is invalid, for the reason of a rejected start or goal.
  using DescribeFn = std::function<std::string(const core::Vector7&)>;

  // Precondition: lower < upper componentwise, options positive; throws std::invalid_argument.
  JointPlanner(const core::Vector7& lower, const core::Vector7& upper, ValidityFn valid,
               JointPlannerOptions options = {}, DescribeFn describe = nullptr);

  // A collision-free path from start to goal, or a status saying why not: start or goal outside
  // the limits or invalid (with the colliding pair when describe is set), or no path found within
  // the budget.
  JointPath Plan(const core::Vector7& start, const core::Vector7& goal, unsigned seed) const;

  // True when every state along the straight segment a -> b, at most `resolution` apart, is valid
  // (both ends included).
  bool CheckMotion(const core::Vector7& a, const core::Vector7& b, double resolution) const;
  bool CheckPath(const std::vector<core::Vector7>& waypoints, double resolution) const;

  const JointPlannerOptions& options() const { return options_; }

 private:
  core::Vector7 lower_, upper_;
  ValidityFn valid_;
  JointPlannerOptions options_;
  DescribeFn describe_;
};

// Timing (MoveJoint segments). Waypoint velocities: per joint, the smaller in magnitude of the two
// adjacent segments' mean velocities when they have the same sign, else 0; 0 at the last waypoint
// (the first segment starts from rest). With such end velocities a cubic Hermite segment is
// monotone per joint and its peak speed is at most 1.5 times its mean speed, so segment i lasts
//   t_i = max(min_segment_time, 1.5 max_j |dq_ij| / (velocity_fraction v_max_j))
// and no joint ever exceeds velocity_fraction of its limit.
struct TimingOptions {
  double velocity_fraction = 0.5;  // of the URDF velocity limits
  double min_segment_time = 0.05;  // [s]
};

// Segments for waypoints[1..] (waypoints[0] is where the arm is). Precondition: >= 2 waypoints,
// v_max > 0; throws std::invalid_argument.
std::vector<core::JointWaypoint> TimeJointPath(const std::vector<core::Vector7>& waypoints,
                                               const core::Vector7& v_max,
                                               const TimingOptions& options = {});

// The timed trajectory as the effector plays it (cubic Hermite from q_start at rest), sampled so
// that consecutive samples are at most `resolution` apart in joint space; every sample is passed to
// `visit` with its segment index, and sampling stops when visit returns false (returned then).
bool SampleJointTrajectory(const core::Vector7& q_start,
                           const std::vector<core::JointWaypoint>& segments, double resolution,
                           const std::function<bool(int, const core::Vector7&)>& visit);

// The largest |qdot_j| / v_max_j along the trajectory (sampled every 1 ms).
double PeakVelocityRatio(const core::Vector7& q_start,
                         const std::vector<core::JointWaypoint>& segments,
                         const core::Vector7& v_max);

// Times the path, then checks the spline itself (it leaves the checked polyline where the
// waypoint velocities are not 0): a segment whose spline hits an invalid state gets zero velocity
// at both its ends, which makes it the straight, checked segment, and the check repeats. Returns
// the segments, or a failing status if the straight path itself is invalid.
struct TimedJointPath {
  core::Status status;
  std::vector<core::JointWaypoint> segments;
  int straightened = 0;  // waypoints whose velocity was zeroed
};
TimedJointPath TimeAndCheck(const std::vector<core::Vector7>& waypoints, const core::Vector7& v_max,
                            const JointPlanner::ValidityFn& valid, double resolution,
                            const TimingOptions& options = {});

}  // namespace wg::planning
