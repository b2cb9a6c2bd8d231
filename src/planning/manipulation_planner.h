// The manipulation task planner of the paper (section IV-C, steps 1-5) for each grasp of G_best,
// and the selection of the plan with the lowest IK cost.
//
// Per grasp <X_OE, q_pre, q_gr, M>:
//   1. grasp IK: every IK solution (free joint swept) for X_WE = X_WO X_OE, ranked by IK cost
//   (ties:
//      nearer to the start configuration); the best ones collision-free with the exact objects and
//      the hand in preshape are the candidates (a finger touching the object is allowed);
//   2. preshape: <MoveGripper, q_pre> at the start configuration (checked);
//   3. <MoveJoint, s_q>: BiRRT (inflated objects, hand in preshape) from the start configuration to
//      a pre-grasp configuration, then <MoveTask> the straight approach to the grasp pose;
//   4. <MoveGripper, q_gr + squeeze> and <Grasp>: from here the object is attached to E;
//   5. <MoveTask, s_r> along T with the object attached (X_WE_k = X_WO_k X_OE), sampled and checked
//      with the IK closest to the previous sample; when the task has user wrenches, a dwell at
//      each task pose while they act (core/task_wrench_schedule.h).
// Addition to the paper (steps 1/3): the paper's BiRRT goes straight to the grasp configuration,
// i.e. it plans a joint-space motion whose last part wraps the open hand around the object, which
// the inflated object model forbids and which, executed, sweeps the fingers sideways into the
// object. Here the RRT ends at a pre-grasp configuration with the hand retreated by
// pregrasp_distance along -z_E (IK closest to the grasp configuration, reached by the sampled
// straight retreat from it), and a MoveTask approach along z_E brings the hand to the grasp pose;
// the approach is checked against the exact objects.
// Verification runs the cheap checks (retreat, task path) before the RRT; if one fails for an IK
// candidate the next candidate (a different arm configuration, at least candidate_separation
// away) is tried, up to max_ik_candidates. A grasp whose candidates all fail is discarded with the
// step and the reason of its best candidate. The plan with the lowest IK cost wins; ties go to the
// higher M.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/finger_closing.h"
#include "core/plan.h"
#include "core/scenario.h"
#include "core/status.h"
#include "planning/collision_world.h"
#include "planning/ik_lwr.h"
#include "planning/joint_planner.h"
#include "planning/task_path.h"
#include "robot/barrett_hand.h"

namespace wg::planning {

// A grasp the planner is asked to plan for: an element of G_best (or a grasp given directly), the
// paper's quintuple without the GWS planes.
struct SelectedGrasp {
  int id = 0;
  core::Pose X_OE = core::Pose::Identity();  // hand frame E in the object frame O
  HandConfig q_pre = HandConfig::Zero();     // preshape: spread, F1, F2, F3 [rad]
  HandConfig q_gr = HandConfig::Zero();      // at contact
  double M = 0;                              // task-oriented quality
};

struct ManipulationProblem {
  int object = -1;                     // index into the world's objects (its pose: the world's)
  std::vector<core::Pose> X_WO_task;   // T: object poses to move through
  std::vector<double> task_durations;  // per pose of T [s]; <= 0 or absent: speed limits decide
  // [s] the carry holds still at each pose of T while the task's user wrenches act on the object
  // (core/task_wrench_schedule.h); 0: no dwell (a task with gravity only)
  double task_pose_dwell = 0;
  core::Vector7 q_start = core::Vector7::Zero();
  HandConfig hand_start = HandConfig::Zero();
  std::vector<SelectedGrasp> grasps;
  // At T's last pose the hand opens to its preshape and backs away along -z_E by
  // pregrasp_distance, leaving the object there (a regrasp's placement, agent/regrasp.h).
  bool release = false;
};

// The problem of a scenario (task object, T relative to the object's pose in `world`, q0, hand_q0).
// Throws core::InputError naming the scenario file when it has no task or the task's object is not
// in the world.
ManipulationProblem ProblemFromScenario(const core::Scenario& scenario, const CollisionWorld& world,
                                        std::vector<SelectedGrasp> grasps);
// The same for `task` (T relative to its object's pose in `world`); q_start and hand_start are left
// at zero for the caller. `source` names the file in errors.
ManipulationProblem ProblemFromTask(const std::string& source, const core::TaskSpec& task,
                                    const CollisionWorld& world, std::vector<SelectedGrasp> grasps);

struct ManipulationOptions {
  double pregrasp_distance = 0.08;  // [m] retreat along -z_E for the RRT's goal
  // Closing on the object (core/finger_closing.h). Its current of 0.8 A stays below the
  // TorqueSwitch breakaway (1 Nm at 1 Nm/A) so the fingers squeeze with their proximal links
  // instead of breaking away.
  core::FingerClosingParams closing;
  double preshape_velocity = 1.0;  // [rad/s]
  double preshape_current = 1.5;   // [A]
  int max_ik_candidates = 4;
  // Grasps are planned in order of the lowest IK cost they could reach (a lower bound: the best
  // cost over their IK solutions, before collision checks), and planning stops once no grasp left
  // can beat the chosen one under the paper's rule (lowest IK cost of the plan, then higher M).
  // This many further grasps are planned after that anyway, for the report; -1 plans all.
  int extra_alternatives = 0;
  double candidate_separation = 0.3;  // [rad] infinity norm between tried candidates
  unsigned seed = 1;                  // RRT seed of grasp k, candidate c: seed + 1000 k + c
  JointPlannerOptions joint;
  TimingOptions timing;
  TaskPathOptions task;
};

enum class PlanStep { kNone, kGraspIk, kPreshape, kRetreat, kJointPath, kGrasp, kTaskPath };
const char* StepName(PlanStep step);  // "none", "grasp_ik", "preshape", "retreat", ...

struct StepTimes {
  double ik = 0;          // [s] IK (sweep at the grasp, closest solutions along task paths)
  double rrt = 0;         // RRTConnect + shortcutting, collision checks inside included
  double rrt_checks = 0;  // of which validity checks
  double checks = 0;      // other collision checks (grasp, retreat, task path, spline)
  double total = 0;
  void Add(const StepTimes& o);
};

struct GraspOutcome {
  int grasp_id = 0;
  bool planned = true;  // false: skipped, a grasp already planned cannot be beaten (see status)
  double M = 0;
  core::Status status;
  PlanStep failed_step = PlanStep::kNone;                    // kNone when status.ok
  double ik_cost = std::numeric_limits<double>::infinity();  // of the configuration used
  int ik_solutions = 0;                                      // at the grasp pose, within limits
  int candidates_tried = 0;  // collision-free IK configurations verified
  core::Vector7 q_grasp = core::Vector7::Zero();
  core::Vector7 q_pregrasp = core::Vector7::Zero();
  std::vector<core::Vector7> q_task;  // configuration at every sample of the task path (step 5)
  core::Plan plan;                    // empty unless status.ok
  StepTimes time;
};

struct ManipulationResult {
  core::Status status;  // fails when no grasp yields a plan (reason: each grasp's failure)
  int best = -1;        // index into outcomes
  core::Plan plan;
  std::vector<GraspOutcome> outcomes;  // in the order of the problem's grasps (skipped included)
  StepTimes time;
};

class ManipulationPlanner {
 public:
  // Keeps references: `world` and `ik` must outlive the planner. Throws std::invalid_argument for
  // non-positive distances, speeds or candidate counts.
  ManipulationPlanner(const CollisionWorld& world, const LwrIk& ik,
                      ManipulationOptions options = {});

  // Precondition: problem.object indexes world.objects(), else std::out_of_range.
  ManipulationResult Plan(const ManipulationProblem& problem) const;
  GraspOutcome PlanGrasp(const ManipulationProblem& problem, const SelectedGrasp& grasp,
                         unsigned seed) const;

  const ManipulationOptions& options() const { return options_; }

 private:
  // The lowest IK cost any plan of `grasp` can have: the best over its IK solutions at the grasp
  // pose (infinite when there are none).
  double LowestIkCost(const ManipulationProblem& problem, const SelectedGrasp& grasp) const;
  const CollisionWorld& world_;
  const LwrIk& ik_;
  ManipulationOptions options_;
};

// The default grasp when none is given: a top grasp of an object. z_E points down along the object
// axis that is most nearly world up, the fingers (which close along y_E) oppose across the
// narrower horizontal side, and E sits above the top face so that the palm surface (palm_surface
// along z_E) is `gap` above it. q_pre = (0, preshape, preshape, preshape); q_gr: each finger's
// angle at which the hand model first touches the exact object when the finger closes from the
// preshape in 0.01 rad steps (the kinematic version of the grasp generator's closing), or the
// proximal limit when it never does.
struct TopGraspOptions {
  double palm_surface = robot::barrett::kPalmSurface;  // [m] palm pad surface above E
  double gap = 0.015;                                  // [m] palm to top face
  double preshape = 0.3;                               // [rad] fingers
  int id = 0;
};
SelectedGrasp TopGrasp(const CollisionWorld& world, int object,
                       const TopGraspOptions& options = {});

// Whether a grasp can be executed at all with the object at X_WO, whatever the arm does: the wrist
// centre within the LWR's shoulder-wrist reach, and the hand (in preshape and at contact) clear of
// the static workcell (a palm under the object, in the table, is not).
core::Status CheckGraspInWorkcell(const CollisionWorld& world, const LwrIk& ik,
                                  const core::Pose& X_WO, const SelectedGrasp& grasp);

// The fingers' contact configuration for a hand pose X_OE on an object: each finger (F1..F3)
// closes alone from q_pre in 0.01 rad steps until the hand first touches the exact object, or stops
// at the proximal limit; spread stays at q_pre's.
// Precondition: 0 <= object < world.objects().size(), else std::out_of_range.
HandConfig ClosingContact(const CollisionWorld& world, int object, const core::Pose& X_OE,
                          const HandConfig& q_pre);

}  // namespace wg::planning
