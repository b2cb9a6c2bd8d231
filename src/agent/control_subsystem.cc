#include "agent/control_subsystem.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "grasp/quality.h"
#include "grasp/selection.h"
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
                                   ControlConfig config)
    : scenario_(scenario),
      r_cam_(r_cam),
      grasps_(grasps),
      planner_(planner),
      e_man_(e_man),
      e_gr_(e_gr),
      executor_(e_man, e_gr),
      config_(config) {}

const BehaviourRecord* ControlSubsystem::failure() const {
  for (const auto& r : history_)
    if (r.status == "error") return &r;
  return nullptr;
}

void ControlSubsystem::Enter(Behaviour b, double t_now) {
  if (!history_.empty() && history_.back().t_end < 0) {
    history_.back().t_end = t_now;
    if (history_.back().status.empty()) history_.back().status = "ok";
  }
  state_ = b;
  if (b != Behaviour::kSuccess && b != Behaviour::kFailure)
    history_.push_back({b, t_now, -1, 0, "", ""});
}

void ControlSubsystem::Fail(const std::string& reason, double t_now) {
  history_.back().status = "error";
  history_.back().reason = reason;
  history_.back().t_end = t_now;
  state_ = Behaviour::kFailure;
}

bool ControlSubsystem::EnvironmentModelBehaviour() {
  // B_env: object poses from the markers in r_cam's output buffer; static bodies are the workcell's
  memory_.environment =
      perception::EstimateEnvironment(scenario_.objects, r_cam_.Sense(), config_.fusion);
  const perception::ObjectEstimate* target = memory_.environment.Find(scenario_.task->object);
  if (!target || !target->localised()) {
    pending_error_ =
        "task object '" + scenario_.task->object + "' " +
        (target ? target->status.reason : std::string("is not in the environment model"));
    return false;
  }
  return true;
}

bool ControlSubsystem::GraspGenerationBehaviour() {
  // B_gengr: the grasp set G of the task object from the database (generated when missing)
  const core::ObjectSpec& object = *scenario_.FindObject(scenario_.task->object);
  GraspSet set = grasps_.Load(
      object, progress_ ? progress_ : [](int, int) {});
  if (!set.status.ok) {
    pending_error_ = "no grasp set for '" + object.name + "': " + set.status.reason;
    return false;
  }
  if (set.grasps.empty()) {
    pending_error_ = "the grasp set of '" + object.name + "' is empty";
    return false;
  }
  memory_.G = std::move(set.grasps);
  memory_.grasps_generated = set.generated;
  return true;
}

bool ControlSubsystem::PlanningBehaviour() {
  // B_plan, stage 1: G_ev = EW(G, W), M = min over W of WQ; G_best = {M >= gamma M_best}
  const core::ObjectSpec& object = *scenario_.FindObject(scenario_.task->object);
  const core::Pose X_WO = memory_.environment.Find(object.name)->X_WO;
  memory_.W = grasp::ScenarioTaskWrenches(*scenario_.task, object.mass, X_WO);
  std::vector<grasp::WrenchSpace> spaces;
  for (const auto& g : memory_.G) spaces.push_back(g.gws);
  const Eigen::VectorXd M = grasp::GwsBatch(spaces).MinQuality(memory_.W);
  memory_.M.assign(M.data(), M.data() + M.size());
  // grasps whose hand would be inside the static workcell (a palm under the object, in the table)
  // cannot be executed whatever the arm does; they keep their M in G_ev but take no part in the
  // selection, so that they cannot set M_best (an extension of the paper, whose planner discards
  // them only after the selection, at step 1)
  std::vector<planning::GraspCandidate> all;
  for (size_t i = 0; i < memory_.G.size(); ++i) {
    const grasp::GraspRecord& g = memory_.G[i];
    all.push_back({int(g.id), g.X_OE, g.q_pre, g.q_gr, memory_.M[i]});
  }
  memory_.feasible = planner_.CheckGrasps(memory_.environment, object.name, all);
  std::vector<double> M_selectable = memory_.M;
  for (size_t i = 0; i < M_selectable.size(); ++i)
    if (!memory_.feasible[i].ok) M_selectable[i] = 0;
  const grasp::Selection selection = grasp::SelectGrasps(M_selectable, scenario_.planner.gamma);
  memory_.M_best = selection.m_best;
  int n_feasible = 0;
  std::string first_reason;
  for (const auto& f : memory_.feasible) {
    n_feasible += f.ok;
    if (!f.ok && first_reason.empty()) first_reason = f.reason;
  }
  if (n_feasible == 0) {
    pending_error_ = "none of the " + std::to_string(memory_.G.size()) +
                     " grasps can be executed here (e.g. " + first_reason + ")";
    return false;
  }
  if (!selection.status.ok) {
    pending_error_ = "task-oriented selection: " + selection.status.reason;
    return false;
  }
  memory_.G_best = selection.indices;
  // stage 2: the manipulation plan for each grasp of G_best; the lowest IK cost wins
  std::vector<planning::GraspCandidate> candidates;
  for (int i : memory_.G_best) candidates.push_back(all[i]);
  memory_.planning =
      planner_.Plan(memory_.environment, candidates, e_man_.reading().q, e_gr_.reading().q);
  if (!memory_.planning.status.ok || memory_.planning.best < 0) {
    pending_error_ = "no plan for any of the " + std::to_string(candidates.size()) +
                     " grasps of G_best: " + memory_.planning.status.reason;
    return false;
  }
  memory_.P = memory_.planning.plan;
  memory_.chosen = memory_.G_best[memory_.planning.best];
  return true;
}

bool ControlSubsystem::TaskExecutionBehaviour(double t_now) {
  // B_tkex: dispatch the plan's actions to e_man and e_gr, wait for each to end
  if (!plan_started_) {
    executor_.Start(memory_.P, t_now);
    plan_started_ = true;
  }
  const ExecutionStatus s = executor_.Step(t_now);
  if (executor_.grasp() && executor_.grasp()->ok && !memory_.alpha) {
    memory_.alpha = executor_.grasp()->psi;
    memory_.alpha_time = executor_.grasp_time();
  }
  if (s.state == ExecutionState::kFailed) pending_error_ = s.reason;
  return s.state == ExecutionState::kSucceeded;
}

bool ControlSubsystem::GraspVerificationBehaviour() {
  // B_grver: ||alpha - beta|| < D_max, beta read at the end of the plan
  if (!memory_.alpha) {
    pending_error_ = "the plan had no Grasp action: no tactile snapshot alpha to compare";
    return false;
  }
  memory_.beta = e_gr_.reading().tactile;
  memory_.tactile_distance = (*memory_.alpha - *memory_.beta).norm();
  if (!(memory_.tactile_distance < scenario_.verify_d_max)) {
    char msg[200];
    std::snprintf(msg, sizeof(msg),
                  "tactile readings changed: ||alpha - beta|| = %.3f N/cm^2 >= D_max = %.3f",
                  memory_.tactile_distance, scenario_.verify_d_max);
    pending_error_ = msg;
    return false;
  }
  return true;
}

void ControlSubsystem::Step(double t_now) {
  if (!started_) {
    started_ = true;
    Enter(Behaviour::kEnv, t_now);
    if (!scenario_.task) {
      Fail("the scenario has no task", t_now);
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
    pending_error_.clear();
    const Behaviour current = state_;
    const auto wall0 = std::chrono::steady_clock::now();
    bool terminal = false;
    Behaviour next = state_;
    switch (state_) {
      case Behaviour::kEnv:
        terminal = EnvironmentModelBehaviour(), next = Behaviour::kGenGrasps;
        break;
      case Behaviour::kGenGrasps:
        terminal = GraspGenerationBehaviour(), next = Behaviour::kPlan;
        break;
      case Behaviour::kPlan:
        terminal = PlanningBehaviour(), next = Behaviour::kTaskExecution;
        break;
      case Behaviour::kTaskExecution:
        terminal = TaskExecutionBehaviour(t_now), next = Behaviour::kGraspVerification;
        break;
      case Behaviour::kGraspVerification:
        terminal = GraspVerificationBehaviour(), next = Behaviour::kSuccess;
        break;
      default:
        break;
    }
    history_.back().wall_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (!pending_error_.empty()) {
      Fail(pending_error_, t_now);
    } else if (terminal) {
      Enter(next, t_now);
    }
    if (current == Behaviour::kTaskExecution || state_ == Behaviour::kTaskExecution) break;
  }
}

}  // namespace wg::agent
