#include "planning/manipulation_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "core/error.h"
#include "core/parallel_for.h"
#include "core/task_wrench_schedule.h"
#include "planning/reach.h"
#include "robot/barrett_hand.h"

namespace wg::planning {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

using robot::barrett::kProximalMax;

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
                                        std::vector<SelectedGrasp> grasps) {
  if (!scenario.task) throw core::InputError(scenario.file, "task", "the scenario has no task");
  ManipulationProblem p = ProblemFromTask(scenario.file, *scenario.task, world, std::move(grasps));
  p.q_start = scenario.robot.q0;
  p.hand_start = scenario.robot.hand_q0;
  return p;
}

ManipulationProblem ProblemFromTask(const std::string& source, const core::TaskSpec& task,
                                    const CollisionWorld& world,
                                    std::vector<SelectedGrasp> grasps) {
  ManipulationProblem p;
  p.object = world.FindObject(task.object);
  if (p.object < 0)
    throw core::InputError(source, "task.object",
                           "'" + task.object + "' is not an object of the scenario");
  p.X_WO_task = core::TaskObjectPoses(world.objects()[p.object].X_WO, task);
  for (const core::TaskPoseSpec& t : task.poses) p.task_durations.push_back(t.duration);
  p.task_pose_dwell = core::TaskPoseDwell(task);
  p.grasps = std::move(grasps);
  return p;
}

ManipulationPlanner::ManipulationPlanner(const CollisionWorld& world, const LwrIk& ik,
                                         ManipulationOptions options)
    : world_(world), ik_(ik), options_(std::move(options)) {
  if (!(options_.pregrasp_distance > 0) || options_.max_ik_candidates <= 0 ||
      !(options_.closing.velocity > 0) || !(options_.preshape_velocity > 0))
    throw std::invalid_argument("ManipulationPlanner: options must be positive");
}

namespace {

// Why one IK candidate of a grasp failed: the step and the reason.
struct StepFailure {
  PlanStep step = PlanStep::kNone;
  std::string reason;
  bool every_candidate = false;  // the failure does not depend on the IK candidate
};

// The verified motions of one IK candidate, from which its plan is made.
struct CandidateMotions {
  TaskPathResult retreat;  // grasp -> pre-grasp; its sample time is the approach's duration
  core::Vector7 q_pregrasp = core::Vector7::Zero();
  TaskPathResult task;        // along T with the object attached
  TaskPathResult release;     // the back-off from T's last pose once the hand let go (placement)
  TimedJointPath joint_path;  // start -> pre-grasp
  TimedJointPath home;        // after the back-off, back to the start (placement)
};

bool NearAny(const std::vector<core::Vector7>& tried, const core::Vector7& q, double separation) {
  for (const core::Vector7& t : tried)
    if ((t - q).cwiseAbs().maxCoeff() < separation) return true;
  return false;
}

// The steps of ManipulationPlanner::PlanGrasp for one grasp; they account their time in `out`.
class GraspSteps {
 public:
  GraspSteps(const CollisionWorld& world, const LwrIk& ik, const ManipulationOptions& options,
             const ManipulationProblem& problem, const SelectedGrasp& grasp, GraspOutcome& out)
      : world_(world),
        ik_(ik),
        options_(options),
        problem_(problem),
        grasp_(grasp),
        out_(out),
        X_WB_(world.X_WB()),
        X_WE_grasp_(world.objects().at(problem.object).X_WO * grasp.X_OE),
        v_max_(world.arm().velocity_limits()),
        holding_{ObjectModel::kInflated, Attachment{problem.object, grasp.X_OE.inverse()}} {}

  // Step 2: the preshape motion at the start configuration, with inflated objects.
  std::optional<StepFailure> CheckPreshape() {
    for (int k = 0; k <= 4; ++k) {
      const HandConfig h = problem_.hand_start + (grasp_.q_pre - problem_.hand_start) * (k / 4.0);
      const CollisionVerdict v = TimedCheck(problem_.q_start, h, kInflated);
      if (v.collision)
        return StepFailure{PlanStep::kPreshape,
                           "preshape at the start configuration: " + v.Describe()};
    }
    return std::nullopt;
  }

  // Step 1: every IK solution at the grasp pose.
  IkResult SolveGraspIk() {
    const auto t_ik = Clock::now();
    IkResult ik = ik_.SolveSweep(X_WB_.inverse() * X_WE_grasp_, IkFrame::kHand);
    out_.time.ik += Seconds(t_ik);
    out_.ik_solutions = static_cast<int>(ik.solutions.size());
    return ik;
  }

  // Best IK cost first; ties: nearer to the start configuration.
  std::vector<const IkSolution*> Ranked(const IkResult& ik) const {
    std::vector<const IkSolution*> ranked;
    for (const IkSolution& s : ik.solutions) ranked.push_back(&s);
    std::sort(ranked.begin(), ranked.end(), [&](const IkSolution* a, const IkSolution* b) {
      if (a->cost != b->cost) return a->cost < b->cost;
      return (a->q - problem_.q_start).norm() < (b->q - problem_.q_start).norm();
    });
    return ranked;
  }

  // The grasp configuration with the hand in preshape against the exact objects.
  CollisionVerdict CheckAtGrasp(const core::Vector7& q) {
    return TimedCheck(q, grasp_.q_pre, kExact);
  }

  // Steps 3-5 for the IK candidate q_grasp: retreat to the pre-grasp configuration, closing and
  // the task path, then the joint path from the start (the cheap checks first).
  std::optional<StepFailure> VerifyCandidate(const core::Vector7& q_grasp, unsigned seed,
                                             CandidateMotions* motions) {
    if (auto f = Retreat(q_grasp, motions)) return f;
    if (auto f = CarryAlongTask(q_grasp, motions)) return f;
    if (auto f = Release(motions)) return f;
    if (auto f = PlanJointPath(seed, motions)) return f;
    return ReturnHome(seed, motions);
  }

  // The plan of a verified candidate: preshape, joint path, approach, closing in two moves
  // (core/finger_closing.h), Grasp, carry.
  void MakePlan(const IkSolution& s, const CandidateMotions& m) {
    out_.ik_cost = s.cost;
    out_.q_grasp = s.q;
    out_.q_pregrasp = m.q_pregrasp;
    out_.q_task = m.task.q;
    core::MoveGripperAction preshape;
    preshape.q = grasp_.q_pre;
    preshape.qdot.setConstant(options_.preshape_velocity);
    preshape.current.setConstant(options_.preshape_current);
    core::MoveJointAction move;
    move.s_q = m.joint_path.segments;
    core::MoveTaskAction approach;
    approach.s_r.push_back({X_WE_grasp_, m.retreat.s_r.front().t, s.q});
    const core::FingerClosing close =
        core::PlanFingerClosing(grasp_.q_pre, grasp_.q_gr, options_.closing);
    core::MoveTaskAction carry;
    // the hand holds still at each task pose while the task's wrenches act (none for gravity only)
    carry.s_r = core::WithTaskPoseDwells(m.task.s_r, problem_.task_pose_dwell);
    carry.pivot_E = ObjectCentreInE();
    out_.plan.actions = {preshape, move, approach, close.reach, close.squeeze, core::GraspAction{},
                         carry};
    if (problem_.release) {
      core::MoveGripperAction open = preshape;  // back to the preshape, at its speed
      core::MoveTaskAction back_off;
      back_off.s_r = m.release.s_r;
      core::MoveJointAction home;
      home.s_q = m.home.segments;
      out_.plan.actions.push_back(open);
      out_.plan.actions.push_back(back_off);
      out_.plan.actions.push_back(home);
    }
    out_.status = core::Status::Ok();
    out_.failed_step = PlanStep::kNone;
  }

 private:
  // A collision check whose time counts as the outcome's checks.
  CollisionVerdict TimedCheck(const core::Vector7& q, const HandConfig& hand_q,
                              const CheckOptions& options) {
    const auto t0 = Clock::now();
    const CollisionVerdict v = world_.Check(q, hand_q, options);
    out_.time.checks += Seconds(t0);
    return v;
  }

  // The straight move of the hand in preshape from X_WE back along -z_E by pregrasp_distance,
  // sampled from q and checked against `objects`.
  TaskPathResult BackOff(const core::Vector7& q, const core::Pose& X_WE,
                         const CheckOptions& objects) {
    const core::Pose X_WE_off =
        X_WE * core::Pose(Eigen::Translation3d(0, 0, -options_.pregrasp_distance));
    TaskPathResult path = CheckTaskPath(
        ik_, X_WB_, v_max_, q, X_WE, {X_WE_off}, {},
        [&](const core::Vector7& q_sample) {
          const CollisionVerdict c = world_.Check(q_sample, grasp_.q_pre, objects);
          return c.collision ? c.Describe() : std::string();
        },
        options_.task);
    out_.time.ik += path.ik_seconds;
    out_.time.checks += path.check_seconds;
    return path;
  }

  // the pre-grasp configuration: the straight retreat from the grasp, sampled
  std::optional<StepFailure> Retreat(const core::Vector7& q_grasp, CandidateMotions* m) {
    m->retreat = BackOff(q_grasp, X_WE_grasp_, kExact);
    if (!m->retreat.status.ok)
      return StepFailure{PlanStep::kRetreat, "approach: " + m->retreat.status.reason,
                         m->retreat.no_solution_at_a_sample};
    m->q_pregrasp = m->retreat.q_end;
    const CollisionVerdict vp = TimedCheck(m->q_pregrasp, grasp_.q_pre, kInflated);
    if (vp.collision)
      return StepFailure{PlanStep::kRetreat,
                         "pre-grasp configuration with inflated objects: " + vp.Describe()};
    return std::nullopt;
  }

  // The carried object's centre (its frame's origin) in the hand frame E.
  Eigen::Vector3d ObjectCentreInE() const { return grasp_.X_OE.inverse().translation(); }

  // step 4: closing at the grasp configuration, then step 5 along T with the object attached
  std::optional<StepFailure> CarryAlongTask(const core::Vector7& q_grasp, CandidateMotions* m) {
    std::vector<core::Pose> X_WE_task;
    for (const core::Pose& X : problem_.X_WO_task) X_WE_task.push_back(X * grasp_.X_OE);
    TaskPathOptions carry = options_.task;
    carry.pivot_E = ObjectCentreInE();  // the object turns about its centre, as the task says
    m->task = CheckTaskPath(
        ik_, X_WB_, v_max_, q_grasp, X_WE_grasp_, X_WE_task, problem_.task_durations,
        [&](const core::Vector7& q) {
          const CollisionVerdict c = world_.Check(q, grasp_.q_gr, holding_);
          return c.collision ? c.Describe() : std::string();
        },
        carry);
    out_.time.ik += m->task.ik_seconds;
    out_.time.checks += m->task.check_seconds;
    if (m->task.status.ok) return std::nullopt;
    const bool at_grasp = m->task.samples == 0;  // the start configuration itself failed
    return StepFailure{at_grasp ? PlanStep::kGrasp : PlanStep::kTaskPath,
                       (at_grasp ? "grasp: " : "task path: ") + m->task.status.reason,
                       m->task.no_solution_at_a_sample};
  }

  // With problem_.release: the hand, open, backs away from T's last pose along -z_E. The object
  // stays in the world model where it stood, not where T leaves it, so the check carries it with
  // the hand as during the carry (the hand is then clear of whatever the object occupies).
  std::optional<StepFailure> Release(CandidateMotions* m) {
    if (!problem_.release) return std::nullopt;
    m->release = BackOff(m->task.q_end, problem_.X_WO_task.back() * grasp_.X_OE, holding_);
    if (m->release.status.ok) return std::nullopt;
    return StepFailure{PlanStep::kTaskPath, "release: " + m->release.status.reason,
                       m->release.no_solution_at_a_sample};
  }

  // step 3: BiRRT from the start to the pre-grasp configuration, then its timing
  std::optional<StepFailure> PlanJointPath(unsigned seed, CandidateMotions* m) {
    m->joint_path = JointMotion(problem_.q_start, m->q_pregrasp, seed);
    if (!m->joint_path.status.ok)
      return StepFailure{PlanStep::kJointPath, m->joint_path.status.reason};
    return std::nullopt;
  }

  // With problem_.release: from the back-off to the start configuration, where the camera saw
  // the object before (a hand left near it hides its markers from the next look). The object is
  // checked where it stood, inflated: turned about its own vertical axis it stays within that
  // but for its corners' last few millimetres, and the hand has backed away from it.
  std::optional<StepFailure> ReturnHome(unsigned seed, CandidateMotions* m) {
    if (!problem_.release) return std::nullopt;
    m->home = JointMotion(m->release.q_end, problem_.q_start, seed);
    if (!m->home.status.ok)
      return StepFailure{PlanStep::kJointPath,
                         "return after the release: " + m->home.status.reason};
    return std::nullopt;
  }

  // BiRRT from `from` to `to` with the hand in preshape and inflated objects, then its timing.
  TimedJointPath JointMotion(const core::Vector7& from, const core::Vector7& to, unsigned seed) {
    double rrt_check_seconds = 0;
    const JointPlanner::ValidityFn valid = [&](const core::Vector7& q) {
      const auto t0 = Clock::now();
      const bool free = world_.IsFree(q, grasp_.q_pre, kInflated);
      rrt_check_seconds += Seconds(t0);
      return free;
    };
    const JointPlanner planner(world_.arm().lower(), world_.arm().upper(), valid, options_.joint,
                               [&](const core::Vector7& q) {
                                 return world_.Check(q, grasp_.q_pre, kInflated).Describe();
                               });
    const auto t_rrt = Clock::now();
    const planning::JointPath path = planner.Plan(from, to, seed);
    out_.time.rrt += Seconds(t_rrt);
    out_.time.rrt_checks += rrt_check_seconds;
    TimedJointPath timed;
    if (!path.status.ok) {
      timed.status = core::Status::Fail("joint path: " + path.status.reason);
      return timed;
    }
    const auto t_time = Clock::now();
    timed = TimeAndCheck(
        path.waypoints, v_max_,
        [&](const core::Vector7& q) { return world_.IsFree(q, grasp_.q_pre, kInflated); },
        options_.joint.resolution, options_.timing);
    out_.time.checks += Seconds(t_time);
    if (!timed.status.ok)
      timed.status = core::Status::Fail("joint path timing: " + timed.status.reason);
    return timed;
  }

  static inline const CheckOptions kExact{ObjectModel::kExact, std::nullopt};
  static inline const CheckOptions kInflated{ObjectModel::kInflated, std::nullopt};

  const CollisionWorld& world_;
  const LwrIk& ik_;
  const ManipulationOptions& options_;
  const ManipulationProblem& problem_;
  const SelectedGrasp& grasp_;
  GraspOutcome& out_;
  const core::Pose X_WB_;
  const core::Pose X_WE_grasp_;
  const core::Vector7 v_max_;
  const CheckOptions holding_;
};

}  // namespace

GraspOutcome ManipulationPlanner::PlanGrasp(const ManipulationProblem& problem,
                                            const SelectedGrasp& grasp, unsigned seed) const {
  const auto t_start = Clock::now();
  GraspOutcome out;
  out.grasp_id = grasp.id;
  out.M = grasp.M;
  auto fail = [&](PlanStep step, const std::string& why) {
    out.status = core::Status::Fail(why);
    out.failed_step = step;
    out.plan.actions.clear();
    out.time.total = Seconds(t_start);
    return out;
  };
  GraspSteps steps(world_, ik_, options_, problem, grasp, out);

  // step 2 (checked first, it does not depend on the arm's goal): preshape at the start
  if (const std::optional<StepFailure> f = steps.CheckPreshape()) return fail(f->step, f->reason);

  // step 1: every IK solution at the grasp pose, best cost first
  const IkResult ik = steps.SolveGraspIk();
  if (ik.solutions.empty()) return fail(PlanStep::kGraspIk, "no IK solution: " + ik.status.reason);

  // steps 3-5 for each collision-free IK candidate, distinct from those tried, until one passes
  std::vector<core::Vector7> tried;
  std::optional<StepFailure> first_failure;
  std::string last_collision;
  for (const IkSolution* s : steps.Ranked(ik)) {
    if (out.candidates_tried >= options_.max_ik_candidates) break;
    if (NearAny(tried, s->q, options_.candidate_separation)) continue;
    const CollisionVerdict v = steps.CheckAtGrasp(s->q);
    if (v.collision) {
      last_collision = v.Describe();
      continue;
    }
    tried.push_back(s->q);
    ++out.candidates_tried;
    CandidateMotions motions;
    std::optional<StepFailure> f =
        steps.VerifyCandidate(s->q, seed + out.candidates_tried - 1, &motions);
    if (f) {
      const bool every_candidate = f->every_candidate;
      if (!first_failure) first_failure = std::move(f);
      if (every_candidate) break;  // the other candidates would fail the same way
      continue;
    }
    steps.MakePlan(*s, motions);
    out.time.total = Seconds(t_start);
    return out;
  }
  if (!first_failure)
    return fail(PlanStep::kGraspIk, "no collision-free IK solution among " +
                                        std::to_string(out.ik_solutions) +
                                        " (last: " + last_collision + ")");
  return fail(first_failure->step, first_failure->reason + " (" +
                                       std::to_string(out.candidates_tried) +
                                       " IK candidate(s) tried)");
}

double ManipulationPlanner::LowestIkCost(const ManipulationProblem& problem,
                                         const SelectedGrasp& grasp) const {
  const core::Pose X_WE = world_.objects().at(problem.object).X_WO * grasp.X_OE;
  const IkResult ik = ik_.SolveSweep(world_.X_WB().inverse() * X_WE, IkFrame::kHand);
  double lowest = std::numeric_limits<double>::infinity();
  for (const IkSolution& s : ik.solutions) lowest = std::min(lowest, s.cost);
  return lowest;
}

namespace {

// The paper's rule among plannable grasps: lowest IK cost, then higher M, then the earlier grasp
// (of G_best, which is ordered by M).
bool Better(double cost_a, double M_a, int a, double cost_b, double M_b, int b) {
  if (cost_a != cost_b) return cost_a < cost_b;
  if (M_a != M_b) return M_a > M_b;
  return a < b;
}

}  // namespace

ManipulationResult ManipulationPlanner::Plan(const ManipulationProblem& problem) const {
  const auto t0 = Clock::now();
  ManipulationResult r;
  if (problem.object < 0 || problem.object >= static_cast<int>(world_.objects().size()))
    throw std::out_of_range("ManipulationPlanner::Plan: object index");
  const int n = static_cast<int>(problem.grasps.size());
  // the order of planning: by the lowest IK cost each grasp could reach, then by M
  std::vector<double> bound(n);
  std::vector<int> order(n);
  // a full IK sweep is ~1 ms, G_best's 40 are spread over the cores (the sweeps are pure)
  core::ParallelFor(size_t(n), 4,
                    [&](size_t k) { bound[k] = LowestIkCost(problem, problem.grasps[k]); });
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (bound[a] != bound[b]) return bound[a] < bound[b];
    return problem.grasps[a].M > problem.grasps[b].M;
  });
  r.outcomes.resize(n);
  std::vector<bool> planned(n, false);
  int extra = options_.extra_alternatives;
  for (int k : order) {
    // a grasp that could not win even at its lowest IK cost is skipped (and so are the rest, in
    // this order); one without any IK solution fails at once and is reported with its reason
    const GraspOutcome* best = r.best >= 0 ? &r.outcomes[r.best] : nullptr;
    const bool beaten =
        best && !Better(bound[k], problem.grasps[k].M, k, best->ik_cost, best->M, r.best);
    if (beaten && std::isfinite(bound[k]) && options_.extra_alternatives >= 0 && extra-- <= 0) {
      extra = 0;
      continue;
    }
    // each grasp keeps the seed of its position in G_best, so its plan does not depend on order
    r.outcomes[k] = PlanGrasp(problem, problem.grasps[k], options_.seed + 1000 * unsigned(k));
    planned[k] = true;
    const GraspOutcome& o = r.outcomes[k];
    r.time.Add(o.time);
    if (o.status.ok && (r.best < 0 || Better(o.ik_cost, o.M, k, r.outcomes[r.best].ik_cost,
                                             r.outcomes[r.best].M, r.best)))
      r.best = k;
  }
  std::string reasons;
  for (int k = 0; k < n; ++k) {
    GraspOutcome& o = r.outcomes[k];
    if (!planned[k]) {
      o = GraspOutcome{};
      o.grasp_id = problem.grasps[k].id;
      o.M = problem.grasps[k].M;
      o.planned = false;
      o.status = core::Status::Fail(
          "not planned: at its lowest IK cost " + std::to_string(bound[k]) +
          " it cannot beat the chosen grasp " + std::to_string(r.outcomes[r.best].grasp_id) +
          " (IK cost " + std::to_string(r.outcomes[r.best].ik_cost) + ", higher M first)");
    } else if (!o.status.ok) {
      reasons += (reasons.empty() ? "" : "; ") + std::string("grasp ") +
                 std::to_string(o.grasp_id) + ": " + StepName(o.failed_step) + ": " +
                 o.status.reason;
    }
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

SelectedGrasp TopGrasp(const CollisionWorld& world, int object, const TopGraspOptions& options) {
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
  SelectedGrasp g;
  g.id = options.id;
  g.X_OE.linear() = R_OE;
  g.X_OE.translation() =
      sign * Eigen::Vector3d::Unit(up) * (o.size(up) / 2 + options.palm_surface + options.gap);
  g.q_pre << 0, options.preshape, options.preshape, options.preshape;
  g.q_gr = ClosingContact(world, object, g.X_OE, g.q_pre);
  return g;
}

core::Status CheckGraspInWorkcell(const CollisionWorld& world, const LwrIk& ik,
                                  const core::Pose& X_WO, const SelectedGrasp& grasp) {
  // the arm's workspace first: a hand pose beyond the wrist's reach needs no collision check
  const core::Pose X_WE = X_WO * grasp.X_OE;
  const core::Status reach = WithinReach(ik, world.X_WB().inverse() * X_WE);
  if (!reach.ok) return reach;
  CollisionVerdict v = world.CheckHandInWorkcell(X_WE, grasp.q_pre);
  if (!v.collision) v = world.CheckHandInWorkcell(X_WE, grasp.q_gr);
  return v.collision ? core::Status::Fail("hand in the workcell at the grasp: " + v.Describe())
                     : core::Status::Ok();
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
