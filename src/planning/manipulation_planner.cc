#include "planning/manipulation_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/error.h"

namespace wg::planning {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

constexpr double kProximalMax = 2.443389;  // BH8-280 proximal limit (URDF)

}  // namespace

const char* StepName(PlanStep step) {
  switch (step) {
    case PlanStep::kNone:
      return "none";
    case PlanStep::kGraspIk:
      return "grasp_ik";
    case PlanStep::kPreshape:
      return "preshape";
    case PlanStep::kRetreat:
      return "retreat";
    case PlanStep::kJointPath:
      return "joint_path";
    case PlanStep::kGrasp:
      return "grasp";
    case PlanStep::kTaskPath:
      return "task_path";
  }
  return "?";
}

void StepTimes::Add(const StepTimes& o) {
  ik += o.ik;
  rrt += o.rrt;
  rrt_checks += o.rrt_checks;
  checks += o.checks;
  total += o.total;
}

ManipulationProblem ProblemFromScenario(const core::Scenario& scenario, const CollisionWorld& world,
                                        std::vector<GraspCandidate> grasps) {
  if (!scenario.task) throw core::InputError(scenario.file, "task", "the scenario has no task");
  ManipulationProblem p;
  p.object = world.FindObject(scenario.task->object);
  if (p.object < 0)
    throw core::InputError(scenario.file, "task.object",
                           "'" + scenario.task->object + "' is not an object of the scenario");
  p.X_WO_task = core::TaskObjectPoses(world.objects()[p.object].X_WO, *scenario.task);
  for (const core::TaskPoseSpec& t : scenario.task->poses) p.task_durations.push_back(t.duration);
  p.q_start = scenario.robot.q0;
  p.hand_start = scenario.robot.hand_q0;
  p.grasps = std::move(grasps);
  return p;
}

ManipulationPlanner::ManipulationPlanner(const CollisionWorld& world, const LwrIk& ik,
                                         ManipulationOptions options)
    : world_(world), ik_(ik), options_(std::move(options)) {
  if (!(options_.pregrasp_distance > 0) || options_.max_ik_candidates <= 0 ||
      !(options_.grasp_finger_velocity > 0) || !(options_.preshape_velocity > 0))
    throw std::invalid_argument("ManipulationPlanner: options must be positive");
}

GraspOutcome ManipulationPlanner::PlanGrasp(const ManipulationProblem& problem,
                                            const GraspCandidate& grasp, unsigned seed) const {
  const auto t_start = Clock::now();
  GraspOutcome out;
  out.grasp_id = grasp.id;
  out.M = grasp.M;
  const core::Pose& X_WB = world_.X_WB();
  const core::Pose X_WO = world_.objects().at(problem.object).X_WO;
  const core::Pose X_WE_grasp = X_WO * grasp.X_OE;
  const core::Vector7 v_max = world_.arm().velocity_limits();
  auto fail = [&](PlanStep step, const std::string& why) {
    out.status = core::Status::Fail(why);
    out.failed_step = step;
    out.plan.actions.clear();
    out.time.total = Seconds(t_start);
    return out;
  };

  // timed collision checks
  auto timed = [&](auto&& fn) {
    const auto t0 = Clock::now();
    auto r = fn();
    out.time.checks += Seconds(t0);
    return r;
  };
  const CheckOptions exact{ObjectModel::kExact, std::nullopt};
  const CheckOptions inflated{ObjectModel::kInflated, std::nullopt};
  const CheckOptions holding{ObjectModel::kInflated,
                             Attachment{problem.object, grasp.X_OE.inverse()}};

  // step 2 (checked first, it does not depend on the arm's goal): preshape at the start
  for (int k = 0; k <= 4; ++k) {
    const HandConfig h = problem.hand_start + (grasp.q_pre - problem.hand_start) * (k / 4.0);
    const CollisionVerdict v = timed([&] { return world_.Check(problem.q_start, h, inflated); });
    if (v.collision)
      return fail(PlanStep::kPreshape, "preshape at the start configuration: " + v.Describe());
  }

  // step 1: every IK solution at the grasp pose, best cost first
  const auto t_ik = Clock::now();
  const IkResult ik = ik_.SolveSweep(X_WB.inverse() * X_WE_grasp, IkFrame::kHand);
  out.time.ik += Seconds(t_ik);
  out.ik_solutions = static_cast<int>(ik.solutions.size());
  if (ik.solutions.empty()) return fail(PlanStep::kGraspIk, "no IK solution: " + ik.status.reason);
  std::vector<const IkSolution*> ranked;
  for (const IkSolution& s : ik.solutions) ranked.push_back(&s);
  std::sort(ranked.begin(), ranked.end(), [&](const IkSolution* a, const IkSolution* b) {
    if (a->cost != b->cost) return a->cost < b->cost;
    return (a->q - problem.q_start).norm() < (b->q - problem.q_start).norm();
  });

  std::vector<core::Vector7> tried;
  PlanStep first_step = PlanStep::kNone;
  std::string first_reason, last_collision;
  for (const IkSolution* s : ranked) {
    if (out.candidates_tried >= options_.max_ik_candidates) break;
    bool near_tried = false;
    for (const core::Vector7& q : tried)
      near_tried = near_tried || (q - s->q).cwiseAbs().maxCoeff() < options_.candidate_separation;
    if (near_tried) continue;
    const CollisionVerdict v = timed([&] { return world_.Check(s->q, grasp.q_pre, exact); });
    if (v.collision) {
      last_collision = v.Describe();
      continue;
    }
    tried.push_back(s->q);
    ++out.candidates_tried;
    auto note = [&](PlanStep step, const std::string& why) {
      if (first_step == PlanStep::kNone) {
        first_step = step;
        first_reason = why;
      }
    };

    // the pre-grasp configuration: the straight retreat from the grasp, sampled
    const core::Pose X_WE_pre =
        X_WE_grasp * core::Pose(Eigen::Translation3d(0, 0, -options_.pregrasp_distance));
    const TaskPathResult retreat = CheckTaskPath(
        ik_, X_WB, v_max, s->q, X_WE_grasp, {X_WE_pre}, {},
        [&](const core::Vector7& q) {
          const CollisionVerdict c = world_.Check(q, grasp.q_pre, exact);
          return c.collision ? c.Describe() : std::string();
        },
        options_.task);
    out.time.ik += retreat.ik_seconds;
    out.time.checks += retreat.check_seconds;
    if (!retreat.status.ok) {
      note(PlanStep::kRetreat, "approach: " + retreat.status.reason);
      continue;
    }
    const core::Vector7 q_pre = retreat.q_end;
    const CollisionVerdict vp = timed([&] { return world_.Check(q_pre, grasp.q_pre, inflated); });
    if (vp.collision) {
      note(PlanStep::kRetreat, "pre-grasp configuration with inflated objects: " + vp.Describe());
      continue;
    }

    // step 4: closing at the grasp configuration, then step 5 along T with the object attached
    std::vector<core::Pose> X_WE_task;
    for (const core::Pose& X : problem.X_WO_task) X_WE_task.push_back(X * grasp.X_OE);
    const TaskPathResult task = CheckTaskPath(
        ik_, X_WB, v_max, s->q, X_WE_grasp, X_WE_task, problem.task_durations,
        [&](const core::Vector7& q) {
          const CollisionVerdict c = world_.Check(q, grasp.q_gr, holding);
          return c.collision ? c.Describe() : std::string();
        },
        options_.task);
    out.time.ik += task.ik_seconds;
    out.time.checks += task.check_seconds;
    if (!task.status.ok) {
      const bool at_grasp = task.samples == 0;  // the start configuration itself failed
      note(at_grasp ? PlanStep::kGrasp : PlanStep::kTaskPath,
           (at_grasp ? "grasp: " : "task path: ") + task.status.reason);
      continue;
    }

    // step 3: BiRRT from the start to the pre-grasp configuration
    double rrt_check_seconds = 0;
    const JointPlanner::ValidityFn valid = [&](const core::Vector7& q) {
      const auto t0 = Clock::now();
      const bool free = world_.IsFree(q, grasp.q_pre, inflated);
      rrt_check_seconds += Seconds(t0);
      return free;
    };
    const JointPlanner planner(
        world_.arm().lower(), world_.arm().upper(), valid, options_.joint,
        [&](const core::Vector7& q) { return world_.Check(q, grasp.q_pre, inflated).Describe(); });
    const auto t_rrt = Clock::now();
    const JointPath path = planner.Plan(problem.q_start, q_pre, seed + out.candidates_tried - 1);
    out.time.rrt += Seconds(t_rrt);
    out.time.rrt_checks += rrt_check_seconds;
    if (!path.status.ok) {
      note(PlanStep::kJointPath, "joint path: " + path.status.reason);
      continue;
    }
    const auto t_time = Clock::now();
    const TimedJointPath timed_path = TimeAndCheck(
        path.waypoints, v_max,
        [&](const core::Vector7& q) { return world_.IsFree(q, grasp.q_pre, inflated); },
        options_.joint.resolution, options_.timing);
    out.time.checks += Seconds(t_time);
    if (!timed_path.status.ok) {
      note(PlanStep::kJointPath, "joint path timing: " + timed_path.status.reason);
      continue;
    }

    // the plan
    out.ik_cost = s->cost;
    out.q_grasp = s->q;
    out.q_pregrasp = q_pre;
    out.q_task = task.q;
    core::MoveGripperAction preshape;
    preshape.q = grasp.q_pre;
    preshape.qdot.setConstant(options_.preshape_velocity);
    preshape.current.setConstant(options_.preshape_current);
    core::MoveJointAction move;
    move.s_q = timed_path.segments;
    core::MoveTaskAction approach;
    approach.s_r.push_back({X_WE_grasp, retreat.s_r.front().t});
    core::MoveGripperAction close;
    close.q = grasp.q_gr;
    for (int f = 1; f < 4; ++f)
      close.q(f) = std::min(kProximalMax, grasp.q_gr(f) + options_.finger_squeeze);
    close.qdot << options_.preshape_velocity, options_.grasp_finger_velocity,
        options_.grasp_finger_velocity, options_.grasp_finger_velocity;
    close.current << options_.preshape_current, options_.grasp_finger_current,
        options_.grasp_finger_current, options_.grasp_finger_current;
    core::MoveTaskAction carry;
    carry.s_r = task.s_r;
    out.plan.actions = {preshape, move, approach, close, core::GraspAction{}, carry};
    out.status = core::Status::Ok();
    out.failed_step = PlanStep::kNone;
    out.time.total = Seconds(t_start);
    return out;
  }
  if (first_step == PlanStep::kNone)
    return fail(PlanStep::kGraspIk, "no collision-free IK solution among " +
                                        std::to_string(out.ik_solutions) +
                                        " (last: " + last_collision + ")");
  return fail(first_step, first_reason + " (" + std::to_string(out.candidates_tried) +
                              " IK candidate(s) tried)");
}

ManipulationResult ManipulationPlanner::Plan(const ManipulationProblem& problem) const {
  const auto t0 = Clock::now();
  ManipulationResult r;
  if (problem.object < 0 || problem.object >= static_cast<int>(world_.objects().size()))
    throw std::out_of_range("ManipulationPlanner::Plan: object index");
  std::string reasons;
  for (std::size_t k = 0; k < problem.grasps.size(); ++k) {
    r.outcomes.push_back(
        PlanGrasp(problem, problem.grasps[k], options_.seed + 1000 * static_cast<unsigned>(k)));
    const GraspOutcome& o = r.outcomes.back();
    r.time.Add(o.time);
    if (!o.status.ok) {
      reasons += (reasons.empty() ? "" : "; ") + std::string("grasp ") +
                 std::to_string(o.grasp_id) + ": " + StepName(o.failed_step) + ": " +
                 o.status.reason;
      continue;
    }
    if (r.best < 0) {
      r.best = static_cast<int>(k);
      continue;
    }
    const GraspOutcome& b = r.outcomes[r.best];
    if (o.ik_cost < b.ik_cost || (o.ik_cost == b.ik_cost && o.M > b.M))
      r.best = static_cast<int>(k);
  }
  r.time.total = Seconds(t0);
  if (problem.grasps.empty()) {
    r.status = core::Status::Fail("no grasps to plan for");
  } else if (r.best < 0) {
    r.status = core::Status::Fail("no grasp yields a plan: " + reasons);
  } else {
    r.plan = r.outcomes[r.best].plan;
  }
  return r;
}

GraspCandidate TopGrasp(const CollisionWorld& world, int object, const TopGraspOptions& options) {
  const MovableObject& o = world.objects().at(object);
  const Eigen::Matrix3d& R_WO = o.X_WO.linear();
  // the object axis most nearly up, with its sign
  int up = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(R_WO(2, i)) > std::abs(R_WO(2, up))) up = i;
  }
  const double sign = R_WO(2, up) >= 0 ? 1.0 : -1.0;
  const int a = (up + 1) % 3, b = (up + 2) % 3;
  const int narrow = o.size(a) <= o.size(b) ? a : b;
  Eigen::Matrix3d R_OE;
  R_OE.col(2) = -sign * Eigen::Vector3d::Unit(up);
  R_OE.col(1) = Eigen::Vector3d::Unit(narrow);
  R_OE.col(0) = R_OE.col(1).cross(R_OE.col(2));
  GraspCandidate g;
  g.id = options.id;
  g.X_OE.linear() = R_OE;
  g.X_OE.translation() =
      sign * Eigen::Vector3d::Unit(up) * (o.size(up) / 2 + options.palm_surface + options.gap);
  g.q_pre << 0, options.preshape, options.preshape, options.preshape;
  g.q_gr = ClosingContact(world, object, g.X_OE, g.q_pre);
  return g;
}

HandConfig ClosingContact(const CollisionWorld& world, int object, const core::Pose& X_OE,
                          const HandConfig& q_pre) {
  const core::Pose X_WE = world.objects().at(object).X_WO * X_OE;
  HandConfig q_gr = q_pre;
  for (int f = 1; f < 4; ++f) {
    HandConfig h = q_pre;
    double q = q_pre(f);
    for (; q <= kProximalMax; q += 0.01) {
      h(f) = q;
      if (world.CheckHand(X_WE, h, object, ObjectModel::kExact).collision) break;
    }
    q_gr(f) = std::min(q, kProximalMax);
  }
  return q_gr;
}

}  // namespace wg::planning
