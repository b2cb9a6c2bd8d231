#include "agent/control_subsystem.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "grasp/quality.h"
#include "grasp/task_selection.h"
#include "grasp/task_wrenches.h"

namespace wg::agent {

const char* BehaviourName(Behaviour b) {
  switch (b) {
    case Behaviour::kEnv:
      return "B_env";
    case Behaviour::kGenGrasps:
      return "B_gengr";
    case Behaviour::kPlan:
      return "B_plan";
    case Behaviour::kTaskExecution:
      return "B_tkex";
    case Behaviour::kGraspVerification:
      return "B_grver";
    case Behaviour::kSuccess:
      return "success";
    default:
      return "failure";
  }
}

ControlSubsystem::ControlSubsystem(const core::Scenario& scenario, MarkerReceptor& r_cam,
                                   GraspSource& grasps, TaskPlanner& planner,
                                   ManipulatorEffector& e_man, GripperEffector& e_gr,
                                   ControlConfig config, GraspTrialRunner* trials)
    : scenario_(scenario),
      r_cam_(r_cam),
      grasps_(grasps),
      planner_(planner),
      e_man_(e_man),
      e_gr_(e_gr),
      trials_(trials),
      executor_(e_man, e_gr),
      config_(config) {}

const char* BehaviourRecord::StatusName() const {
  if (!status) return "running";
  return status->ok ? "ok" : "error";
}

const std::string& BehaviourRecord::reason() const {
  static const std::string kNone;
  return status ? status->reason : kNone;
}

const BehaviourRecord* ControlSubsystem::failure() const {
  for (const auto& r : history_)
    if (r.status && !r.status->ok) return &r;
  return nullptr;
}

void ControlSubsystem::Enter(Behaviour b, double t_now) {
  if (!history_.empty() && history_.back().t_end < 0) {
    history_.back().t_end = t_now;
    if (!history_.back().status) history_.back().status = core::Status::Ok();
  }
  state_ = b;
  if (b != Behaviour::kSuccess && b != Behaviour::kFailure)
    history_.push_back({b, t_now, -1, 0, std::nullopt});
}

// The FSM's order: B_env -> B_gengr -> B_plan -> B_tkex -> B_grver -> success; a regrasp's
// placement goes from B_tkex back to B_env, to perceive the object where it was set down.
Behaviour ControlSubsystem::NextBehaviour(Behaviour b) {
  switch (b) {
    case Behaviour::kEnv:
      return Behaviour::kGenGrasps;
    case Behaviour::kGenGrasps:
      return Behaviour::kPlan;
    case Behaviour::kPlan:
      return Behaviour::kTaskExecution;
    case Behaviour::kTaskExecution:
      if (placing()) {
        memory_.regrasp->placed = true;
        memory_.alpha.reset();  // the task's grasp takes its own snapshot
        memory_.alpha_time = -1;
        plan_started_ = false;
        return Behaviour::kEnv;
      }
      return Behaviour::kGraspVerification;
    default:
      return Behaviour::kSuccess;
  }
}

void ControlSubsystem::End(const core::Status& status, double t_now) {
  if (status.ok) {
    Enter(NextBehaviour(state_), t_now);
    return;
  }
  history_.back().status = status;
  history_.back().t_end = t_now;
  state_ = Behaviour::kFailure;
}

ControlSubsystem::Outcome ControlSubsystem::EnvironmentModelBehaviour() {
  // B_env: object poses from the markers in r_cam's output buffer; static bodies are the workcell's
  memory_.environment =
      perception::EstimateEnvironment(scenario_.objects, r_cam_.Sense(), config_.fusion);
  const perception::ObjectEstimate* target = memory_.environment.Find(scenario_.task->object);
  if (!target || !target->localised()) {
    return core::Status::Fail(
        "task object '" + scenario_.task->object + "' " +
        (target ? target->status.reason : std::string("is not in the environment model")));
  }
  return core::Status::Ok();
}

ControlSubsystem::Outcome ControlSubsystem::GraspGenerationBehaviour() {
  // B_gengr: the grasp set G of the task object from the database (generated when missing); after
  // a regrasp's placement G is the object's already
  if (!memory_.G.empty()) return core::Status::Ok();
  const core::ObjectSpec& object = *scenario_.FindObject(scenario_.task->object);
  GraspSet set = grasps_.Load(object, [](int, int) {});
  if (!set.status.ok)
    return core::Status::Fail("no grasp set for '" + object.name + "': " + set.status.reason);
  if (set.grasps.empty())
    return core::Status::Fail("the grasp set of '" + object.name + "' is empty");
  memory_.G = std::move(set.grasps);
  memory_.grasps_generated = set.generated;
  return core::Status::Ok();
}

core::Status ControlSubsystem::SelectGraspsForTask(const core::ObjectSpec& object) {
  // G_ev = EW(G, W), M = min over W of WQ; G_best = {M >= gamma M_best} among the grasps whose hand
  // is clear of the static workcell (a palm under the object, in the table, cannot be executed
  // whatever the arm does)
  const core::Pose X_WO = memory_.environment.Find(object.name)->X_WO;
  memory_.W = grasp::ScenarioTaskWrenches(*memory_.task, object.mass, X_WO);
  const grasp::FeasibilityCheck feasibility = [&](const std::vector<grasp::GraspRecord>& G) {
    std::vector<planning::SelectedGrasp> hands;
    for (const grasp::GraspRecord& g : G) hands.push_back(PlannerGrasp(g, 0));
    return planner_.CheckGrasps(memory_.environment, object.name, hands);
  };
  grasp::TaskSelection selection =
      grasp::SelectForTask(memory_.G, memory_.W, scenario_.planner.gamma, feasibility);
  memory_.M = std::move(selection.M);
  memory_.feasible = std::move(selection.feasible);
  memory_.M_best = selection.M_best;
  memory_.G_best = std::move(selection.G_best);
  return selection.status;
}

namespace {

// The grasps of G outside G_best that may still be planned when no grasp of G_best yields a plan,
// best first: the feasible ones in order of M (a face at a time, see below), then the others;
// grasps with M = 0 cannot resist some wrench of the task at all and are never tried.
std::vector<int> FallbackOrder(const Memory& m) {
  std::vector<bool> in_best(m.G.size(), false);
  for (int i : m.G_best) in_best[i] = true;
  std::vector<int> order;
  for (int i = 0; i < int(m.G.size()); ++i)
    if (!in_best[i] && m.M[i] > 0) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (m.feasible[a].ok != m.feasible[b].ok) return m.feasible[a].ok;
    return m.M[a] > m.M[b];
  });
  // round robin over the faces the hand approaches: neighbouring grasps of one face tend to fail
  // the same way (the wrist meets the table on the same rotation), so the best of every face
  // comes before the second best of any
  std::vector<int> rank(order.size());
  std::map<std::pair<bool, int>, int> taken;  // (feasible, face) -> grasps ranked so far
  for (std::size_t k = 0; k < order.size(); ++k)
    rank[k] = taken[{m.feasible[order[k]].ok, m.G[order[k]].candidate.face}]++;
  std::vector<std::size_t> by_round(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) by_round[k] = k;
  std::stable_sort(by_round.begin(), by_round.end(), [&](std::size_t a, std::size_t b) {
    const bool fa = m.feasible[order[a]].ok, fb = m.feasible[order[b]].ok;
    if (fa != fb) return fa;
    return rank[a] < rank[b];
  });
  std::vector<int> out;
  for (std::size_t k : by_round) out.push_back(order[k]);
  return out;
}

}  // namespace

planning::ManipulationResult ControlSubsystem::PlanGrasps(const std::vector<int>& indices,
                                                          bool release) {
  std::vector<planning::SelectedGrasp> candidates;
  for (int i : indices) candidates.push_back(PlannerGrasp(memory_.G[i], memory_.M[i]));
  planning::ManipulationResult result =
      planner_.Plan(memory_.environment, *memory_.task, release, candidates, e_man_.reading().q,
                    e_gr_.reading().q);
  memory_.planning_outcomes.insert(memory_.planning_outcomes.end(), result.outcomes.begin(),
                                   result.outcomes.end());
  return result;
}

core::Wrench ControlSubsystem::WeakestWrench(int grasp) const {
  // the column of W with the lowest WQ: the wrench that sets the grasp's M
  const grasp::GraspRecord& g = memory_.G[grasp];
  int weakest = 0;
  double worst = INFINITY;
  for (int k = 0; k < memory_.W.cols(); ++k) {
    const double q = grasp::WrenchQuality(g.gws, memory_.W.col(k));
    if (q < worst) worst = q, weakest = k;
  }
  return memory_.W.col(weakest);
}

std::optional<TrialVerdict> ControlSubsystem::TrialOf(int grasp) {
  if (!trials_ || int(memory_.trials.size()) >= config_.max_trials) return std::nullopt;
  const core::ObjectSpec& object = *scenario_.FindObject(scenario_.task->object);
  const core::Pose X_WO = memory_.environment.Find(object.name)->X_WO;
  TrialVerdict v =
      trials_->Trial(object, X_WO, *memory_.task, memory_.G[grasp], WeakestWrench(grasp));
  // a grasp the pads cannot see would end in B_grver unverified whenever the wrist cannot judge
  // either (a load that does not hang free): set it aside while others may pass
  const VerificationParams verification = ScenarioVerification();
  if (v.passed && verification.method == VerificationMethod::kPads && v.psi_closed &&
      !AnyPadTouches(*v.psi_closed, verification.contact_force)) {
    v.passed = false;
    v.reason =
        "no tactile pad touches the object after closing: B_grver could not tell a slip from a "
        "hold";
  }
  // the object's motion in the hand through the task comes after the in-hand correction, which
  // measures it once the fingers have closed: what the trial saw of it, the run repeats
  const core::PoseTolerance& tolerance = memory_.task->tolerance;
  v.within_tolerance = v.drift_m <= tolerance.m && v.drift_deg <= tolerance.deg;
  memory_.trials.push_back({grasp, v});
  return v;
}

std::vector<int> ControlSubsystem::NextCandidates(const std::vector<int>& order,
                                                  std::size_t* next) {
  // the next batch of G outside G_best in order of M, within the fallback budget
  const std::size_t budget = std::size_t(config_.fallback_budget);
  if (*next >= order.size() || memory_.fallback_tried.size() >= budget) return {};
  const std::size_t n = std::min({std::size_t(config_.fallback_batch), order.size() - *next,
                                  budget - memory_.fallback_tried.size()});
  std::vector<int> batch(order.begin() + *next, order.begin() + *next + n);
  *next += n;
  memory_.fallback_tried.insert(memory_.fallback_tried.end(), batch.begin(), batch.end());
  return batch;
}

core::Status ControlSubsystem::PlanBestGrasps(bool with_trials, bool release) {
  // The paper: plan every grasp of G_best, the lowest IK cost wins. Beyond it: the winner is
  // re-simulated in the hand-only task trial first; a grasp that fails there is set aside and the
  // planner chooses again among the others. A grasp that passes but whose object moved in the hand
  // beyond the task's tolerance in the trial is set aside the same way, and taken when no other
  // grasp of its batch passes within the tolerance. When no grasp of a batch yields a plan (or
  // every planned one failed its trial), the next grasps of G in order of M, within the fallback
  // budget.
  // the fallback ranks all of G by M, which the selection evaluated only where it could reach
  // gamma M_best: the rest of G_ev is evaluated when the fallback is first needed
  std::optional<std::vector<int>> fallback;
  const auto order = [&]() -> const std::vector<int>& {
    if (!fallback) {
      grasp::EvaluateRemaining(memory_.G, memory_.W, memory_.M);
      fallback = FallbackOrder(memory_);
    }
    return *fallback;
  };
  memory_.fallback_tried.clear();  // each task planned has the whole budget
  std::size_t next = 0;
  std::vector<bool> set_aside(memory_.G.size(), false);
  for (int i : memory_.refused) set_aside[i] = true;
  std::string first_failure;
  bool g_best_done = false;
  std::optional<std::pair<int, planning::ManipulationResult>> best_failed_trial;
  // the first grasp that passed its trial but moved in the hand beyond the task's tolerance
  std::optional<std::pair<int, planning::ManipulationResult>> imprecise;
  double best_k = -1;
  const auto commit = [this](int chosen, planning::ManipulationResult result) {
    memory_.planning = std::move(result);
    memory_.P = memory_.planning.plan;
    memory_.chosen = chosen;
    return core::Status::Ok();
  };
  while (true) {
    std::vector<int> batch = g_best_done ? NextCandidates(order(), &next) : memory_.G_best;
    g_best_done = true;
    if (batch.empty()) break;
    while (true) {
      std::vector<int> candidates;
      for (int i : batch)
        if (!set_aside[i]) candidates.push_back(i);
      if (candidates.empty()) break;
      planning::ManipulationResult result = PlanGrasps(candidates, release);
      if (!result.status.ok || result.best < 0) {
        if (first_failure.empty()) first_failure = result.status.reason;
        break;
      }
      const int chosen = candidates[result.best];
      const std::optional<TrialVerdict> trial =
          with_trials ? TrialOf(chosen) : std::optional<TrialVerdict>();
      if (!trial || (trial->passed && trial->within_tolerance))
        return commit(chosen, std::move(result));
      set_aside[chosen] = true;
      if (trial->passed) {
        // it holds, but the object would reach the task's poses off by what it moved in the hand:
        // kept for when no other grasp of this batch does better
        if (!imprecise) imprecise.emplace(chosen, std::move(result));
        if (int(memory_.trials.size()) >= config_.max_trials) break;
        continue;
      }
      const double k = trial->held_task ? trial->k_star : -1;
      if (trial->held_task && k > best_k) best_k = k, best_failed_trial.emplace(chosen, result);
      if (int(memory_.trials.size()) >= config_.max_trials) break;
    }
    // a grasp that holds is not given up for the fallback's planning (up to fallback_budget
    // grasps) in search of a more precise one
    if (imprecise) break;
    if (with_trials && trials_ && int(memory_.trials.size()) >= config_.max_trials) break;
  }
  if (imprecise) return commit(imprecise->first, std::move(imprecise->second));
  if (best_failed_trial) {
    // no grasp passed with the safety factor: the planned one that held the task with the
    // largest margin
    return commit(best_failed_trial->first, std::move(best_failed_trial->second));
  }
  if (!memory_.trials.empty())
    return core::Status::Fail("none of the " + std::to_string(memory_.trials.size()) +
                              " planned grasps held the task in the hand-only trial (first: " +
                              memory_.trials.front().second.reason + ")" +
                              (first_failure.empty() ? "" : "; no plan for the others"));
  const bool all_tried = memory_.fallback_tried.size() == order().size();
  return core::Status::Fail(
      "no plan for any of the " + std::to_string(memory_.G_best.size()) + " grasps of G_best (" +
      first_failure + ") nor for " +
      (all_tried ? "any of the " + std::to_string(order().size()) +
                       " other grasps of G with M > 0: no grasp of the set can carry out the task "
                       "from where the object stands"
                 : "the " + std::to_string(memory_.fallback_tried.size()) +
                       " next grasps of G in order of M (the fallback budget)"));
}

core::Status ControlSubsystem::PlanTask(const core::ObjectSpec& object, const core::TaskSpec& task,
                                        bool with_trials, bool release) {
  memory_.task = task;
  const core::Status selected = SelectGraspsForTask(object);
  if (!selected.ok) return selected;
  return PlanBestGrasps(with_trials, release);
}

namespace {

// What B_plan leaves in the memory for the report, kept across a regrasp that finds nothing.
struct PlanningRecord {
  grasp::WrenchMatrix W;
  std::vector<double> M;
  std::vector<core::Status> feasible;
  std::vector<int> G_best, fallback_tried;
  double M_best = 0;
  planning::ManipulationResult planning;
  std::optional<core::TaskSpec> task;
};

PlanningRecord KeepPlanning(const Memory& m) {
  return {m.W, m.M, m.feasible, m.G_best, m.fallback_tried, m.M_best, m.planning, m.task};
}

void RestorePlanning(PlanningRecord r, Memory& m) {
  m.W = std::move(r.W);
  m.M = std::move(r.M);
  m.feasible = std::move(r.feasible);
  m.G_best = std::move(r.G_best);
  m.fallback_tried = std::move(r.fallback_tried);
  m.M_best = r.M_best;
  m.planning = std::move(r.planning);
  m.task = std::move(r.task);
}

std::string TurnName(double turn_deg) {
  char text[40];
  std::snprintf(text, sizeof(text), "turned %.1f deg", turn_deg);
  return text;
}

}  // namespace

core::Status ControlSubsystem::PlanRegrasp(const core::ObjectSpec& object,
                                           const core::Status& failure) {
  RegraspRecord r;
  r.why = failure.reason;
  perception::ObjectEstimate* seen = nullptr;
  for (perception::ObjectEstimate& e : memory_.environment.objects)
    if (e.name == object.name) seen = &e;
  r.X_WO_start = seen->X_WO;
  std::vector<double> turns = PlacementTurns(r.X_WO_start, config_.regrasp.min_turn_deg);
  if (int(turns.size()) > config_.regrasp_turns) turns.resize(std::size_t(config_.regrasp_turns));
  PlanningRecord before = KeepPlanning(memory_);
  // the grasps that slipped in their trial would slip from the turned pose too
  for (const auto& [grasp, verdict] : memory_.trials) memory_.refused.push_back(grasp);
  std::string why_not;
  for (const double turn : turns) {
    r.turns_tried.push_back(turn);
    why_not += (why_not.empty() ? "" : ", ") + TurnName(turn);
    // the task from the turned pose, the arm starting where it stands now; the trial comes once
    // the object is there
    const core::Pose X_target = r.X_WO_target();
    seen->X_WO = X_target;
    const core::Status from_there =
        PlanTask(object, TaskFromPlacedPose(*scenario_.task, r.X_WO_start, X_target), false, false);
    seen->X_WO = r.X_WO_start;
    if (!from_there.ok) {
      why_not += ": no plan for the task from there";
      continue;
    }
    const core::Status placement =
        PlanTask(object, PlacementTask(object.name, turn, config_.regrasp), false, true);
    if (!placement.ok) {
      why_not += ": no plan for the placement";
      continue;
    }
    r.grasp = memory_.chosen;
    r.plan = memory_.P;
    memory_.regrasp = r;
    return core::Status::Ok();
  }
  RestorePlanning(std::move(before), memory_);
  memory_.refused.clear();
  memory_.chosen = -1;
  memory_.P = core::Plan{};
  return core::Status::Fail(failure.reason + "; nor after a regrasp (" +
                            (turns.empty() ? std::string("no turn to try") : why_not) + ")");
}

ControlSubsystem::Outcome ControlSubsystem::PlanningBehaviour() {
  // B_plan: stage 1 the task-oriented selection, stage 2 manipulation planning over G_best
  const core::ObjectSpec& object = *scenario_.FindObject(scenario_.task->object);
  if (memory_.regrasp) {
    // after the placement: the task from where the object now stands, its goal where it was
    RegraspRecord& r = *memory_.regrasp;
    r.X_WO_placed = memory_.environment.Find(object.name)->X_WO;
    const core::Status s = PlanTask(
        object, TaskFromPlacedPose(*scenario_.task, r.X_WO_start, *r.X_WO_placed), true, false);
    if (s.ok) return s;
    return core::Status::Fail("after a regrasp (" + TurnName(r.turn_deg()) + "): " + s.reason);
  }
  const core::Status s = PlanTask(object, *scenario_.task, true, false);
  // a regrasp helps when the plannable grasps ran out, not when the trial budget did (grasps
  // that slip whichever is tried: too heavy, too slippery)
  const bool trials_spent = trials_ && int(memory_.trials.size()) >= config_.max_trials;
  if (s.ok || !config_.regrasp.enabled || trials_spent) return s;
  return PlanRegrasp(object, s);
}

ControlSubsystem::Outcome ControlSubsystem::TaskExecutionBehaviour(double t_now) {
  // B_tkex: dispatch the plan's actions to e_man and e_gr, wait for each to end
  if (!plan_started_) {
    // the carry follows the object as the camera sees it in the hand, not the planned grasp
    const std::string& object = scenario_.task->object;
    const ObjectLocator locate = [this, object]() -> std::optional<SeenObject> {
      const perception::EnvironmentModel seen =
          perception::EstimateEnvironment(scenario_.objects, r_cam_.Sense(), config_.fusion);
      const perception::ObjectEstimate* o = seen.Find(object);
      if (!o || !o->localised()) return std::nullopt;
      return SeenObject{o->X_WO, o->information};
    };
    if (memory_.chosen >= 0)
      executor_.Start(memory_.P, t_now, memory_.G[memory_.chosen].X_OE, locate,
                      memory_.environment.Find(object)->information);
    else
      executor_.Start(memory_.P, t_now);
    plan_started_ = true;
  }
  const ExecutionStatus s = executor_.Step(t_now);
  if (executor_.grasp() && executor_.grasp()->ok && !memory_.alpha) {
    memory_.alpha = executor_.grasp()->psi;
    memory_.alpha_time = executor_.grasp_time();
  }
  if (s.state == ExecutionState::kFailed) return core::Status::Fail(s.reason);
  if (s.state == ExecutionState::kSucceeded) return core::Status::Ok();
  return std::nullopt;
}

VerificationParams ControlSubsystem::ScenarioVerification() const {
  VerificationParams params = config_.verification;
  params.method = scenario_.verify_method == "distance" ? VerificationMethod::kPaperDistance
                                                        : VerificationMethod::kPads;
  params.d_max = scenario_.verify_d_max;
  return params;
}

ControlSubsystem::Outcome ControlSubsystem::GraspVerificationBehaviour() {
  // B_grver: alpha (at the grasp) against beta (at the end of the plan), by the scenario's method
  if (!memory_.alpha)
    return core::Status::Fail("the plan had no Grasp action: no tactile snapshot alpha to compare");
  memory_.beta = e_gr_.reading().tactile;
  const VerificationParams params = ScenarioVerification();
  memory_.verification = VerifyGrasp(*memory_.alpha, *memory_.beta, params);
  memory_.tactile_distance = memory_.verification->distance;
  const std::optional<LoadRecheck>& recheck = executor_.load_recheck();
  // pads that touched nothing cannot tell a slip from a hold; a wrist that feels the load hanging
  // free can, by where its centre of mass is
  memory_.verified_by_wrist = !memory_.verification->held && memory_.verification->blind &&
                              WristJudgesHold(recheck, params.max_load_shift);
  if (!memory_.verification->held && !memory_.verified_by_wrist)
    return core::Status::Fail(memory_.verification->reason);
  return LoadRecheckVerdict(recheck, params.max_load_shift);
}

ControlSubsystem::Outcome ControlSubsystem::RunBehaviour(Behaviour b, double t_now) {
  switch (b) {
    case Behaviour::kEnv:
      return EnvironmentModelBehaviour();
    case Behaviour::kGenGrasps:
      return GraspGenerationBehaviour();
    case Behaviour::kPlan:
      return PlanningBehaviour();
    case Behaviour::kTaskExecution:
      return TaskExecutionBehaviour(t_now);
    case Behaviour::kGraspVerification:
      return GraspVerificationBehaviour();
    default:
      return std::nullopt;
  }
}

void ControlSubsystem::Step(double t_now) {
  if (!started_) {
    started_ = true;
    Enter(Behaviour::kEnv, t_now);
    if (!scenario_.task) {
      End(core::Status::Fail("the scenario has no task"), t_now);
      return;
    }
  }
  if (state_ != Behaviour::kTaskExecution) {
    // the effectors keep their last behaviour (idle: hold) while c_V thinks
    e_man_.Step(t_now);
    e_gr_.Step(t_now);
  }
  // behaviours that take no simulated time follow each other within one control step; B_tkex
  // runs once per step (its effectors move the hardware between steps)
  while (!finished()) {
    const Behaviour current = state_;
    const auto wall0 = std::chrono::steady_clock::now();
    const Outcome outcome = RunBehaviour(current, t_now);
    history_.back().wall_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (outcome) End(*outcome, t_now);
    if (current == Behaviour::kTaskExecution || state_ == Behaviour::kTaskExecution) break;
  }
}

}  // namespace wg::agent
