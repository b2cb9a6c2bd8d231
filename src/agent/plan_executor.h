// Executes a plan action by action through the virtual effectors (the transition function of the
// paper's B_tkex): MoveJoint and MoveTask through e_man, MoveGripper and Grasp through e_gr. It
// waits for each action to end; any error status ends the execution with the action's index and
// reason.
// Beyond the paper, Grasp ends with the load-data determination (KUKA's, before carrying an
// unknown load): once the fingers hold, the hand rises `lift` along the carry's first segment
// (a part of the planned and checked path), holds still, averages the wrist wrench estimated from
// the joint torques, estimates the load's mass and centre of mass (agent/load_estimate.h) and
// gives them to the controller as its load data, so the Cartesian impedance carries the object
// without sagging under it. In the same still phase the camera locates the object in the hand:
// closing on a free object moves it, so it sits in the hand other than the planned X_OE, and the
// carry's waypoints are moved by that difference (X_WE_k' = X_WE_k X_OE_planned^-1 X_OE_seen) so
// that the object, not the hand, reaches the task's poses. The carry then starts from there with
// its planned timing. A MoveGripper after the Grasp lets go (a regrasp's placement): the arm's
// load data are cleared, and the back-off after it moves with the carry's correction.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "agent/gripper_effector.h"
#include "agent/load_estimate.h"
#include "agent/manipulator_effector.h"
#include "core/plan.h"
#include "core/status.h"
#include "perception/pose_information.h"

namespace wg::agent {

enum class ExecutionState { kRunning, kSucceeded, kFailed };

struct ExecutionStatus {
  ExecutionState state = ExecutionState::kRunning;
  int action = -1;     // index of the current (or failing) action
  std::string reason;  // "action 3 (Grasp): finger F2 has no contact ..."
};

struct LoadIdentificationConfig {
  bool enabled = true;
  double lift = 0.02;  // [m] rise off the table along the carry's first segment
  // in-hand correction: an object seen (or believed, with the wrist's view) farther than this
  // from the planned X_OE is taken for a perception error and the carry stays as planned
  double max_correction_m = 0.04, max_correction_deg = 15;
  // How far closing may have moved the object in the hand from the planned X_OE (one standard
  // deviation per axis, perception/pose_information.h). Over 30 variant runs
  // whose in-hand view had the object within 1 mm, the camera saw it 2.5 mm (RMS; up to 7.2 mm)
  // and 0.43 deg from the planned X_OE: 1.4 mm and 0.25 deg per axis, taken twice and four times
  // as wide for the tail. The seen pose corrects the planned one where its corners pin it down
  // better (across a lone tag's line of sight), and leaves it where they do not (along it).
  double in_hand_prior_position_m = 0.003, in_hand_prior_rotation_deg = 1.0;
  // The load's centre of mass (the object's frame, agent/load_estimate.h) across gravity is a
  // second in-hand measurement, which sees what the camera misses when the fingers cover the
  // tags. Its error over the same runs: 0.1-0.2 mm; one standard deviation taken as 0.5 mm.
  double in_hand_wrist_com_sigma_m = 0.0005;
  double settle = 0.5;  // [s] held still before sampling (the impedance's oscillation decays)
  double sample = 0.3;  // [s] of wrench samples averaged, one per control step
  // A load hanging free pulls with its weight only. When the wrench also holds what a weight
  // cannot (force across gravity or moment residual of the fit, per newton of the weight, above
  // this), something else still touches the object: the table, when the impedance, not yet
  // carrying the load, sags under it by m g / K (15 mm for 0.8 kg at 500 N/m, most of the lift).
  // The still phase is then repeated with the estimate as load data, which lifts the hand to the
  // commanded pose, up to `passes` times in all.
  double max_residual_per_newton = 0.01;  // [N/N] and [Nm/N]
  int passes = 3;
};

// What the load-data determination did.
struct LoadIdentification {
  bool attempted = false;  // false: skipped, `reason` says why
  std::string reason;
  LoadEstimate estimate;                     // the controller's load data when estimate.ok
  double t_start = 0, t_end = 0;             // the last still phase's sampling [s]
  core::Pose X_WE = core::Pose::Identity();  // where the hand held still (measured at the end)
  int passes = 0;                            // still phases sampled
  bool hanging_free = false;  // the last pass's wrench was a weight only (the residual bound)
};

// The load seen again once the carry has ended, held still at the task's last pose: how far its
// centre of mass has moved in the hand since the grasp (SeenComShift).
struct LoadRecheck {
  LoadEstimate estimate;      // without a prior
  bool hanging_free = false;  // HangsFree: else the wrist cannot judge where the load is
  double com_shift_m = 0;
  double t_start = 0, t_end = 0;
  core::Pose X_WE = core::Pose::Identity();
};

// The wrist's part of B_grver: fails when the recheck (if it ran) felt no load any more, or saw
// the centre of mass of a load hanging free moved more than max_load_shift [m] in the hand since
// the grasp.
core::Status LoadRecheckVerdict(const std::optional<LoadRecheck>& recheck, double max_load_shift);
// Whether the wrist alone can tell held from lost: the recheck felt the load hanging free and
// compares where it is (a finite max_load_shift). B_grver lets it decide when no pad touched.
bool WristJudgesHold(const std::optional<LoadRecheck>& recheck, double max_load_shift);

// Where the camera saw the object in the hand, and what the carry made of it.
struct InHandLocalisation {
  bool located = false;     // the camera located the object
  bool corrected = false;   // the carry was moved by the correction
  bool wrist_used = false;  // the load's centre of mass took part (PlanExecutor::CorrectCarry)
  std::string reason;       // why the camera's view was not used
  // the planned X_OE fused with the camera's and the wrist's (LoadIdentificationConfig's
  // uncertainties), with the measured X_WE: what the carry follows
  core::Pose X_OE_seen = core::Pose::Identity();
  core::Pose X_OE_camera = core::Pose::Identity();  // from the camera alone
  core::PoseError correction;                       // X_OE_seen against the planned X_OE
};

// The object as the camera sees it: its pose in the world and what the corners say about it.
struct SeenObject {
  core::Pose X_WO = core::Pose::Identity();
  perception::PoseInformation information = perception::PoseInformation::Zero();
};
// The object as the camera sees it now; nothing when it cannot be located.
using ObjectLocator = std::function<std::optional<SeenObject>()>;

class PlanExecutor {
 public:
  PlanExecutor(ManipulatorEffector& manipulator, GripperEffector& gripper,
               LoadIdentificationConfig load = {});

  void Start(const core::Plan& plan, double t_now);
  // Start with the in-hand correction: the carry was planned with the hand at X_OE_planned in the
  // object, from an object pose known with `planned_from` (B_env's information; zero: exactly),
  // and `locate` sees the carried object during the still phase.
  void Start(const core::Plan& plan, double t_now, const core::Pose& X_OE_planned,
             ObjectLocator locate,
             const perception::PoseInformation& planned_from = perception::PoseInformation::Zero());
  // One control step: advances the plan, steps both effectors (they command the hardware).
  ExecutionStatus Step(double t_now);
  const ExecutionStatus& status() const { return status_; }
  // The plan as executed (its carry moved by the in-hand correction) and when its current action
  // (status().action) started, simulated [s].
  const core::Plan& plan() const { return plan_; }
  double action_start_time() const { return action_start_time_; }

  // The tactile snapshot alpha taken by the Grasp action, when it ran.
  const std::optional<GraspCheck>& grasp() const { return grasp_; }
  double grasp_time() const { return grasp_time_; }
  // The load-data determination after the Grasp, once it has ended (estimated or skipped).
  const std::optional<LoadIdentification>& load() const { return load_; }
  // The recheck after the carry, once it ran (it runs when the load was estimated).
  const std::optional<LoadRecheck>& load_recheck() const { return load_recheck_; }
  // The in-hand localisation of the still phase, once it ran.
  const std::optional<InHandLocalisation>& in_hand() const { return in_hand_; }

 private:
  enum class GraspPhase { kCheck, kLift, kStill };
  void StartAction(double t_now);
  void Fail(const std::string& why);
  bool GraspStep(double t_now);  // true when the Grasp action is done
  bool StartLoadIdentification(double t_now);
  // Estimates the load from the still phase's samples; false when the still phase is sampled
  // again (the load did not hang free, passes are left).
  bool FinishLoadIdentification(double t_now);
  void HoldStillAndSample(double t_now, double rise_time);
  // The carry follows the object where the planned grasp, the camera and the wrist's load
  // estimate together put it, each weighed by its information (perception/pose_information.h).
  void CorrectCarry();
  // The object's position as the load's centre of mass shows it (rotation as in X_WO_now, not
  // measured); nothing when the load was not estimated hanging free.
  std::optional<SeenObject> WristSeesObject(const core::Pose& X_WO_now) const;
  // Why an in-hand pose `e` off the planned grasp is taken for a perception error (beyond
  // max_correction_m / _deg); empty when it is not.
  std::string TooFarOff(const char* how, const core::PoseError& e) const;
  bool RecheckStep(double t_now);  // true when the recheck after the carry is done
  // The wrist wrench now, with the controller's load data added back (the arm's torque model
  // excludes it), for either still phase.
  LoadSample SampleWrist() const;

  ManipulatorEffector& manipulator_;
  GripperEffector& gripper_;
  core::Plan plan_;
  ExecutionStatus status_;
  std::optional<GraspCheck> grasp_;
  double grasp_time_ = -1;
  double action_start_time_ = -1;
  bool action_started_ = false;
  LoadIdentificationConfig load_config_;
  std::optional<LoadIdentification> load_;
  LoadIdentification pending_load_;  // while it runs
  GraspPhase grasp_phase_ = GraspPhase::kCheck;
  double t_sample_start_ = 0, t_sample_end_ = 0;
  core::Pose X_lift_ = core::Pose::Identity();  // where the still phase holds the hand
  std::vector<LoadSample> load_samples_;
  std::optional<core::Pose> X_OE_planned_;
  perception::PoseInformation planned_from_ = perception::PoseInformation::Zero();
  ObjectLocator locate_;
  std::optional<InHandLocalisation> in_hand_;
  std::optional<LoadRecheck> load_recheck_;
  double t_recheck_start_ = 0;
};

}  // namespace wg::agent
