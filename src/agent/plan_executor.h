// Executes a plan action by action through the virtual effectors (the transition function of the
// paper's B_tkex): MoveJoint and MoveTask through e_man, MoveGripper and Grasp through e_gr. It
// waits for each action to end; any error status ends the execution with the action's index and
// reason.
// Beyond the paper, Grasp ends with the load-data determination (KUKA's, before carrying an
// unknown load): once the fingers hold, the hand rises `lift` along the carry's first segment
// (a part of the planned and checked path), holds still, averages the wrist wrench estimated from
// the joint torques, estimates the load's mass and centre of mass (agent/load_estimate.h) and
// gives them to the controller as its load data, so the Cartesian impedance carries the object
// without sagging under it. The carry then starts from there with its planned timing.
#pragma once

#include <optional>
#include <string>

#include "agent/gripper_effector.h"
#include "agent/load_estimate.h"
#include "agent/manipulator_effector.h"
#include "core/plan.h"

namespace wg::agent {

enum class ExecutionState { kRunning, kSucceeded, kFailed };

struct ExecutionStatus {
  ExecutionState state = ExecutionState::kRunning;
  int action = -1;     // index of the current (or failing) action
  std::string reason;  // "action 3 (Grasp): finger F2 has no contact ..."
};

struct LoadIdentificationConfig {
  bool enabled = true;
  double lift = 0.02;   // [m] rise off the table along the carry's first segment
  double settle = 0.5;  // [s] held still before sampling (the impedance's oscillation decays)
  double sample = 0.3;  // [s] of wrench samples averaged, one per control step
};

// What the load-data determination did.
struct LoadIdentification {
  bool attempted = false;  // false: skipped, `reason` says why
  std::string reason;
  LoadEstimate estimate;                     // the controller's load data when estimate.ok
  double t_start = 0, t_end = 0;             // the still phase's sampling [s]
  core::Pose X_WE = core::Pose::Identity();  // where the hand held still (measured at the end)
};

class PlanExecutor {
 public:
  PlanExecutor(ManipulatorEffector& manipulator, GripperEffector& gripper,
               LoadIdentificationConfig load = {});

  void Start(const core::Plan& plan, double t_now);
  // One control step: advances the plan, steps both effectors (they command the hardware).
  ExecutionStatus Step(double t_now);
  const ExecutionStatus& status() const { return status_; }
  // The plan being executed and when its current action (status().action) started, simulated [s].
  const core::Plan& plan() const { return plan_; }
  double action_start_time() const { return action_start_time_; }

  // The tactile snapshot alpha taken by the Grasp action, when it ran.
  const std::optional<GraspCheck>& grasp() const { return grasp_; }
  double grasp_time() const { return grasp_time_; }
  // The load-data determination after the Grasp, once it has ended (estimated or skipped).
  const std::optional<LoadIdentification>& load() const { return load_; }

 private:
  enum class GraspPhase { kCheck, kLift, kStill };
  void StartAction(double t_now);
  void Fail(const std::string& why);
  bool GraspStep(double t_now);  // true when the Grasp action is done
  bool StartLoadIdentification(double t_now);
  void FinishLoadIdentification();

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
  std::vector<LoadSample> load_samples_;
};

}  // namespace wg::agent
