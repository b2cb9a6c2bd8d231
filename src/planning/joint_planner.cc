#include "planning/joint_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/interpolation.h"

namespace wg::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The one place where OMPL states are cast to and from joint vectors (raw OMPL state
// casts stay inside one adapter).
class OmplAdapter {
 public:
  static core::Vector7 ToVector(const ob::State* s) {
    const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
    core::Vector7 q;
    for (int i = 0; i < 7; ++i) q(i) = r->values[i];
    return q;
  }
  static void FromVector(const core::Vector7& q, ob::State* s) {
    auto* r = s->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < 7; ++i) r->values[i] = q(i);
  }
  static std::vector<core::Vector7> Waypoints(const og::PathGeometric& path) {
    std::vector<core::Vector7> out;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
      out.push_back(ToVector(path.getState(i)));
    return out;
  }
};

// OMPL's seed generator complains (an error message, not an error) when it is re-seeded after
// generators were created; re-seeding still makes every later generator deterministic, which is
// what Plan() relies on, so the message is silenced for that one call.
void SeedOmpl(unsigned seed) {
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed == 0 ? 1 : seed);
  ompl::msg::setLogLevel(level);
}

}  // namespace

JointPlanner::JointPlanner(const core::Vector7& lower, const core::Vector7& upper, ValidityFn valid,
                           JointPlannerOptions options, DescribeFn describe)
    : lower_(lower),
      upper_(upper),
      valid_(std::move(valid)),
      options_(options),
      describe_(std::move(describe)) {
  if (!((upper_ - lower_).minCoeff() > 0))
    throw std::invalid_argument("JointPlanner: lower must be < upper");
  if (!(options_.resolution > 0) || !(options_.range > 0) || options_.max_iterations <= 0 ||
      !(options_.max_seconds > 0))
    throw std::invalid_argument("JointPlanner: options must be positive");
  if (!valid_) throw std::invalid_argument("JointPlanner: no validity function");
}

bool JointPlanner::CheckMotion(const core::Vector7& a, const core::Vector7& b,
                               double resolution) const {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / resolution)));
  for (int k = 0; k <= n; ++k) {
    if (!valid_(a + (b - a) * (static_cast<double>(k) / n))) return false;
  }
  return true;
}

bool JointPlanner::CheckPath(const std::vector<core::Vector7>& waypoints, double resolution) const {
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    if (!CheckMotion(waypoints[i], waypoints[i + 1], resolution)) return false;
  }
  return waypoints.size() != 1 || valid_(waypoints[0]);
}

JointPath JointPlanner::Plan(const core::Vector7& start, const core::Vector7& goal,
                             unsigned seed) const {
  JointPath out;
  auto checks = std::make_shared<std::atomic<long>>(0);
  auto reject = [&](const char* what, const core::Vector7& q) {
    std::string why = std::string(what) + " configuration ";
    const bool inside = ((q - lower_).minCoeff() >= 0) && ((upper_ - q).minCoeff() >= 0);
    if (!inside) {
      why += "outside the joint limits";
    } else {
      why += "in collision";
      if (describe_) why += ": " + describe_(q);
    }
    out.status = core::Status::Fail(why);
    return out;
  };
  auto within = [&](const core::Vector7& q) {
    return ((q - lower_).minCoeff() >= 0) && ((upper_ - q).minCoeff() >= 0);
  };
  if (!within(start) || !valid_(start)) return reject("start", start);
  if (!within(goal) || !valid_(goal)) return reject("goal", goal);
  if ((goal - start).norm() < 1e-12) {
    out.waypoints = {start, goal};
    return out;
  }

  // every OMPL object is created after seeding, so all their generators derive from `seed`
  SeedOmpl(seed);
  if (ompl::msg::getLogLevel() < ompl::msg::LOG_WARN) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto space = std::make_shared<ob::RealVectorStateSpace>(7);
  ob::RealVectorBounds bounds(7);
  for (int i = 0; i < 7; ++i) {
    bounds.setLow(i, lower_(i));
    bounds.setHigh(i, upper_(i));
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const ValidityFn valid = valid_;
  si->setStateValidityChecker([valid, checks](const ob::State* s) {
    ++*checks;
    return valid(OmplAdapter::ToVector(s));
  });
  // the discrete motion validator checks every (fraction x extent) of L2 joint distance
  si->setStateValidityCheckingResolution(options_.resolution / space->getMaximumExtent());
  si->setup();

  ob::ScopedState<> s(space), g(space);
  OmplAdapter::FromVector(start, s.get());
  OmplAdapter::FromVector(goal, g.get());
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setRange(options_.range);
  planner->setProblemDefinition(pdef);
  planner->setup();

  int iterations = 0;
  const int budget = options_.max_iterations;
  const ob::PlannerTerminationCondition ptc = ob::plannerOrTerminationCondition(
      ob::PlannerTerminationCondition([&iterations, budget] { return ++iterations > budget; }),
      ob::timedPlannerTerminationCondition(options_.max_seconds));
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = planner->solve(ptc);
  out.plan_seconds = Seconds(t0);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    out.status = core::Status::Fail("RRTConnect found no path (" + status.asString() + ") within " +
                                    std::to_string(options_.max_iterations) + " iterations / " +
                                    std::to_string(options_.max_seconds) + " s");
    out.validity_checks = *checks;
    return out;
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  const auto t1 = std::chrono::steady_clock::now();
  og::PathSimplifier simplifier(si);
  for (int r = 0; r < options_.shortcut_rounds; ++r) {
    simplifier.reduceVertices(*path);
    simplifier.shortcutPath(*path);
  }
  simplifier.reduceVertices(*path);
  out.simplify_seconds = Seconds(t1);
  out.waypoints = OmplAdapter::Waypoints(*path);
  // the simplifier keeps the ends, but be exact about them
  out.waypoints.front() = start;
  out.waypoints.back() = goal;
  out.validity_checks = *checks;
  return out;
}

std::vector<core::JointWaypoint> TimeJointPath(const std::vector<core::Vector7>& waypoints,
                                               const core::Vector7& v_max,
                                               const TimingOptions& options) {
  if (waypoints.size() < 2) throw std::invalid_argument("TimeJointPath: needs >= 2 waypoints");
  if (!(v_max.minCoeff() > 0) || !(options.velocity_fraction > 0))
    throw std::invalid_argument("TimeJointPath: velocity limits must be > 0");
  const std::size_t n = waypoints.size() - 1;
  std::vector<core::JointWaypoint> seg(n);
  std::vector<core::Vector7> mean(n);
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vector7 dq = waypoints[i + 1] - waypoints[i];
    const double t =
        1.5 * (dq.cwiseAbs().cwiseQuotient(options.velocity_fraction * v_max)).maxCoeff();
    seg[i].q = waypoints[i + 1];
    seg[i].t = std::max(options.min_segment_time, t);
    mean[i] = dq / seg[i].t;
  }
  for (std::size_t i = 0; i < n; ++i) {
    seg[i].qdot.setZero();
    if (i + 1 == n) continue;  // at rest at the goal
    for (int j = 0; j < 7; ++j) {
      const double a = mean[i](j), b = mean[i + 1](j);
      if (a * b > 0) seg[i].qdot(j) = std::abs(a) < std::abs(b) ? a : b;
    }
  }
  return seg;
}

bool SampleJointTrajectory(const core::Vector7& q_start,
                           const std::vector<core::JointWaypoint>& segments, double resolution,
                           const std::function<bool(int, const core::Vector7&)>& visit) {
  core::Vector7 q0 = q_start, v0 = core::Vector7::Zero();
  if (!visit(0, q0)) return false;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const core::JointWaypoint& s = segments[i];
    // a bound on the speed of each joint along the segment (the Hermite basis derivatives peak at
    // 1.5 for the positions and 1 for the end velocities)
    const core::Vector7 speed =
        1.5 * (s.q - q0).cwiseAbs() / s.t + v0.cwiseAbs() + s.qdot.cwiseAbs();
    const int n = std::max(1, static_cast<int>(std::ceil(speed.norm() * s.t / resolution)));
    for (int k = 1; k <= n; ++k) {
      core::Vector7 q, v;
      core::HermiteAt(q0, v0, s.q, s.qdot, s.t, s.t * k / n, &q, &v);
      if (!visit(static_cast<int>(i), q)) return false;
    }
    q0 = s.q;
    v0 = s.qdot;
  }
  return true;
}

double PeakVelocityRatio(const core::Vector7& q_start,
                         const std::vector<core::JointWaypoint>& segments,
                         const core::Vector7& v_max) {
  double peak = 0;
  core::Vector7 q0 = q_start, v0 = core::Vector7::Zero();
  for (const core::JointWaypoint& s : segments) {
    const int n = std::max(1, static_cast<int>(std::ceil(s.t / 1e-3)));
    for (int k = 0; k <= n; ++k) {
      core::Vector7 q, v;
      core::HermiteAt(q0, v0, s.q, s.qdot, s.t, s.t * k / n, &q, &v);
      peak = std::max(peak, v.cwiseAbs().cwiseQuotient(v_max).maxCoeff());
    }
    q0 = s.q;
    v0 = s.qdot;
  }
  return peak;
}

TimedJointPath TimeAndCheck(const std::vector<core::Vector7>& waypoints, const core::Vector7& v_max,
                            const JointPlanner::ValidityFn& valid, double resolution,
                            const TimingOptions& options) {
  TimedJointPath out;
  out.segments = TimeJointPath(waypoints, v_max, options);
  // zeroing velocities only shrinks them, so this ends after at most one pass per waypoint
  for (std::size_t pass = 0; pass <= out.segments.size(); ++pass) {
    int bad = -1;
    SampleJointTrajectory(waypoints.front(), out.segments, resolution,
                          [&](int i, const core::Vector7& q) {
                            if (valid(q)) return true;
                            bad = i;
                            return false;
                          });
    if (bad < 0) return out;
    const bool start_moving = bad > 0 && !out.segments[bad - 1].qdot.isZero();
    const bool end_moving = !out.segments[bad].qdot.isZero();
    if (!start_moving && !end_moving) {
      out.status = core::Status::Fail("joint path segment " + std::to_string(bad) +
                                      " is invalid even as a straight segment");
      return out;
    }
    if (start_moving) out.segments[bad - 1].qdot.setZero(), ++out.straightened;
    if (end_moving) out.segments[bad].qdot.setZero(), ++out.straightened;
  }
  out.status = core::Status::Fail("joint path timing did not converge");
  return out;
}

}  // namespace wg::planning
