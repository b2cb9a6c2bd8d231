// Executes a plan action by action through the virtual effectors (the transition function of the
// paper's B_tkex): MoveJoint and MoveTask through e_man, MoveGripper and Grasp through e_gr. It
// waits for each action to end; any error status ends the execution with the action's index and
// reason.
#pragma once

#include <optional>
#include <string>

#include "agent/gripper_effector.h"
#include "agent/manipulator_effector.h"
#include "core/plan.h"

namespace wg::agent {

enum class ExecutionState { kRunning, kSucceeded, kFailed };

struct ExecutionStatus {
  ExecutionState state = ExecutionState::kRunning;
  int action = -1;     // index of the current (or failing) action
  std::string reason;  // "action 3 (Grasp): finger F2 has no contact ..."
};

class PlanExecutor {
 public:
  PlanExecutor(ManipulatorEffector& manipulator, GripperEffector& gripper);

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

 private:
  void StartAction(double t_now);
  void Fail(const std::string& why);

  ManipulatorEffector& manipulator_;
  GripperEffector& gripper_;
  core::Plan plan_;
  ExecutionStatus status_;
  std::optional<GraspCheck> grasp_;
  double grasp_time_ = -1;
  double action_start_time_ = -1;
  bool action_started_ = false;
};

}  // namespace wg::agent
