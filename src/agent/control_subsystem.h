// The control subsystem c_V of the agent a_V (paper IV, Fig. 1-3): its internal memory, its buffers
// to the virtual effectors e_man, e_gr and the virtual receptor r_cam, and the FSM of behaviours
//   B_env -> B_gengr -> B_plan -> B_tkex -> B_grver -> success,
// any error status -> failure (recording the behaviour, the reason and the simulated time).
// Beyond the paper, when no grasp of G can carry out the task from where the object stands, B_plan
// plans a regrasp (agent/regrasp.h): B_tkex sets the object down turned about world z, and the FSM
// goes round once more, B_env -> B_gengr (G kept) -> B_plan (the task from the placed pose, its
// goal unchanged) -> B_tkex -> B_grver.
// A behaviour is a transition function plus a terminal condition tested after each step (the
// paper's "+" subscript). Time runs in lockstep with the physics: Step() is called once per 1 ms
// control step; computation inside a behaviour (perception, grasp evaluation, planning) takes no
// simulated time.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agent/gripper_effector.h"
#include "agent/manipulator_effector.h"
#include "agent/plan_executor.h"
#include "agent/regrasp.h"
#include "agent/services.h"
#include "agent/tactile_verification.h"
#include "core/scenario.h"
#include "core/status.h"
#include "grasp/wrench_space.h"

namespace wg::agent {

enum class Behaviour {
  kEnv,
  kGenGrasps,
  kPlan,
  kTaskExecution,
  kGraspVerification,
  kSuccess,
  kFailure
};
// "B_env", "B_gengr", "B_plan", "B_tkex", "B_grver", "success", "failure"
const char* BehaviourName(Behaviour b);

struct BehaviourRecord {
  Behaviour behaviour;
  double t_start = 0, t_end = 0;       // simulated [s]; t_end < 0 while it runs
  double wall_seconds = 0;             // wall clock spent in its transition functions
  std::optional<core::Status> status;  // how it ended; none while it runs
  // "running", "ok" or "error"
  const char* StatusName() const;
  // Why it failed; empty while it runs or when it ended ok.
  const std::string& reason() const;
};

// A regrasp (agent/regrasp.h): the placement B_plan chose when no grasp could carry out the task
// from where the object stood, and what came of it.
struct RegraspRecord {
  std::string why;                                 // B_plan's failure that called for it
  std::vector<double> turns_tried;                 // in order; the last is the placement's
  core::Pose X_WO_start = core::Pose::Identity();  // perceived before the placement
  std::optional<core::Pose> X_WO_placed;           // perceived after it
  int grasp = -1;                                  // index into G of the placement's grasp
  core::Plan plan;                                 // the placement's plan
  bool placed = false;                             // the placement's B_tkex has ended

  // the placement's turn about world z [deg]
  double turn_deg() const { return turns_tried.back(); }
  // where the placement sets the object down
  core::Pose X_WO_target() const { return TurnedAboutZ(X_WO_start, turn_deg()); }
};

// The internal memory c_c_V.
struct Memory {
  perception::EnvironmentModel environment;
  std::vector<grasp::GraspRecord> G;  // the grasp set
  bool grasps_generated = false;
  grasp::WrenchMatrix W;               // task wrench set, object frame
  std::vector<double> M;               // G_ev: M of every grasp of G
  std::vector<core::Status> feasible;  // hand clear of the static workcell at the grasp
  std::vector<int> G_best;             // indices into G, best first
  double M_best = 0;
  // per-grasp outcomes of the manipulation planner, of the last batch planned (G_best, or the
  // fallback batch that yielded the plan or was tried last)
  planning::ManipulationResult planning;
  std::vector<int> fallback_tried;  // indices into G planned after G_best had no plan, in order
  // hand-only task trials of the grasps the planner chose, in order (index into G, verdict)
  std::vector<std::pair<int, TrialVerdict>> trials;
  // indices into G that failed their trial before a regrasp: not planned again after it
  std::vector<int> refused;
  // every grasp outcome of every batch planned, in the order planned
  std::vector<planning::GraspOutcome> planning_outcomes;
  core::Plan P;
  int chosen = -1;                     // index into G of the executed grasp
  std::optional<TactileVector> alpha;  // tactile snapshot taken by Grasp
  double alpha_time = -1;
  std::optional<TactileVector> beta;               // at the end of the plan
  double tactile_distance = -1;                    // ||alpha - beta||
  std::optional<VerificationResult> verification;  // B_grver's pad-by-pad comparison
  // no pad touched at the grasp, so the wrist's recheck alone judged the hold (WristJudgesHold)
  bool verified_by_wrist = false;
  // the task B_plan planned last, relative to the object's perceived pose: the scenario's, a
  // regrasp's placement, or the scenario's from the placed pose
  std::optional<core::TaskSpec> task;
  std::optional<RegraspRecord> regrasp;
};

struct ControlConfig {
  perception::FusionConfig fusion;
  // The method and D_max come from the scenario's verify: block; the pad thresholds from here.
  VerificationParams verification;
  // When no grasp of G_best yields a plan, up to fallback_budget further grasps of G are planned,
  // fallback_batch at a time, best M first (the paper stops at G_best). On 100 rotate-y variants a
  // budget of 40 left 4 plannable tasks unplanned; every grasp of G with M > 0 (500-790) found no
  // more than 200 did (the plannable grasp came at 52-80) and cost 30-65 s a failing run, as a
  // grasp whose hand puts the wrist in the table costs ~85 ms of collision checks over its
  // ~1150 IK solutions. When the whole of G was tried, the report says no grasp of the set can
  // carry out the task.
  int fallback_budget = 200;
  int fallback_batch = 10;
  // At most this many hand-only task trials (each ~0.2 s of wall time) before the agent commits.
  int max_trials = 6;
  // When no grasp of G yields a plan that passes its trial, and the trial budget is not spent
  // (the grasps ran out, not the trials), set the object down turned and plan again.
  RegraspParams regrasp;
  // The turns a regrasp considers, smallest first (PlacementTurns): each costs a full B_plan
  // from the turned pose when it fails (up to a minute for a set whose grasps all fail), and on
  // rotate-y variants the smallest turn was plannable whenever any was.
  int regrasp_turns = 2;
};

class ControlSubsystem {
 public:
  // References must outlive the subsystem.
  ControlSubsystem(const core::Scenario& scenario, MarkerReceptor& r_cam, GraspSource& grasps,
                   TaskPlanner& planner, ManipulatorEffector& e_man, GripperEffector& e_gr,
                   ControlConfig config = {}, GraspTrialRunner* trials = nullptr);

  // One control step at simulated time t_now (before the physics step).
  void Step(double t_now);
  bool finished() const { return state_ == Behaviour::kSuccess || state_ == Behaviour::kFailure; }
  bool succeeded() const { return state_ == Behaviour::kSuccess; }
  Behaviour state() const { return state_; }
  const Memory& memory() const { return memory_; }
  // B_tkex runs (or ran) the task's own plan, not a regrasp's placement: what the physics judges.
  bool executing_task() const { return plan_started_ && !placing(); }
  // A regrasp's placement is planned or under way.
  bool placing() const { return memory_.regrasp && !memory_.regrasp->placed; }
  // Hands the memory over once the run is over (G alone is tens of MB: a copy cost a tenth of a
  // second); the subsystem must not be stepped afterwards.
  Memory TakeMemory() { return std::move(memory_); }
  const std::vector<BehaviourRecord>& history() const { return history_; }
  // The behaviour that failed and why (when state() == kFailure).
  const BehaviourRecord* failure() const;
  const PlanExecutor& executor() const { return executor_; }

 private:
  // A behaviour's transition function returns its status once its terminal condition holds (ok:
  // on to the next behaviour; a failure: to the failure state), nothing while it goes on.
  using Outcome = std::optional<core::Status>;
  Outcome EnvironmentModelBehaviour();
  Outcome GraspGenerationBehaviour();
  Outcome PlanningBehaviour();
  core::Status SelectGraspsForTask(const core::ObjectSpec& object);
  // Plans memory_.task over G_best, then the fallback; with_trials: the hand-only trial checks
  // the planner's choice (held with the safety factor, the drift within the task's tolerance);
  // release: the plan lets go at the end (a placement).
  core::Status PlanBestGrasps(bool with_trials, bool release);
  core::Status PlanTask(const core::ObjectSpec& object, const core::TaskSpec& task,
                        bool with_trials, bool release);
  // B_plan's regrasp after `failure` (no grasp of G yields a plan that passes its trial): the first
  // turn from which the task can be planned, without the grasps that slipped in their trial, and
  // whose placement can be planned too.
  core::Status PlanRegrasp(const core::ObjectSpec& object, const core::Status& failure);
  planning::ManipulationResult PlanGrasps(const std::vector<int>& indices, bool release);
  std::vector<int> NextCandidates(const std::vector<int>& order, std::size_t* next);
  core::Wrench WeakestWrench(int grasp) const;
  std::optional<TrialVerdict> TrialOf(int grasp);
  // the pad thresholds of config_.verification with the scenario's method and D_max
  VerificationParams ScenarioVerification() const;
  Outcome TaskExecutionBehaviour(double t_now);
  Outcome GraspVerificationBehaviour();
  Outcome RunBehaviour(Behaviour b, double t_now);
  Behaviour NextBehaviour(Behaviour b);
  void Enter(Behaviour b, double t_now);
  void End(const core::Status& status, double t_now);

  const core::Scenario& scenario_;
  MarkerReceptor& r_cam_;
  GraspSource& grasps_;
  TaskPlanner& planner_;
  ManipulatorEffector& e_man_;
  GripperEffector& e_gr_;
  GraspTrialRunner* trials_;  // none: the paper's choice, without a physics check
  PlanExecutor executor_;
  ControlConfig config_;
  Memory memory_;
  Behaviour state_ = Behaviour::kEnv;
  std::vector<BehaviourRecord> history_;
  bool started_ = false, plan_started_ = false;
};

}  // namespace wg::agent
