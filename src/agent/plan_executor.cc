#include "agent/plan_executor.h"

namespace wg::agent {

PlanExecutor::PlanExecutor(ManipulatorEffector& manipulator, GripperEffector& gripper)
    : manipulator_(manipulator), gripper_(gripper) {}

void PlanExecutor::Start(const core::Plan& plan, double t_now) {
  plan_ = plan;
  grasp_.reset();
  grasp_time_ = -1;
  action_start_time_ = -1;
  manipulator_.SetGrasping(false);
  status_ = {ExecutionState::kRunning, 0, ""};
  action_started_ = false;
  if (plan_.actions.empty())
    status_ = {ExecutionState::kSucceeded, -1, ""};
  else
    StartAction(t_now);
}

void PlanExecutor::Fail(const std::string& why) {
  status_.state = ExecutionState::kFailed;
  status_.reason = "action " + std::to_string(status_.action) + " (" +
                   core::ActionName(plan_.actions[status_.action]) + "): " + why;
}

void PlanExecutor::StartAction(double t_now) {
  const core::PlanAction& a = plan_.actions[status_.action];
  action_started_ = true;
  action_start_time_ = t_now;
  if (const auto* mj = std::get_if<core::MoveJointAction>(&a))
    manipulator_.StartJoint(*mj, t_now);
  else if (const auto* mt = std::get_if<core::MoveTaskAction>(&a))
    manipulator_.StartTask(*mt, t_now);
  else if (const auto* mg = std::get_if<core::MoveGripperAction>(&a))
    gripper_.StartMove(*mg, t_now);
}

ExecutionStatus PlanExecutor::Step(double t_now) {
  const EffectorStatus man = manipulator_.Step(t_now);
  const EffectorStatus gr = gripper_.Step(t_now);
  if (status_.state != ExecutionState::kRunning) return status_;
  const core::PlanAction& a = plan_.actions[status_.action];
  bool done = false;
  if (man.state == EffectorState::kError) {
    Fail(man.reason);
    return status_;
  }
  if (std::holds_alternative<core::MoveJointAction>(a) ||
      std::holds_alternative<core::MoveTaskAction>(a)) {
    done = man.state == EffectorState::kDone;
  } else if (std::holds_alternative<core::MoveGripperAction>(a)) {
    done = gr.state == EffectorState::kDone;
  } else {
    // Grasp: read psi, store it (alpha), verify every finger has contact
    grasp_ = gripper_.Grasp();
    grasp_time_ = t_now;
    if (!grasp_->ok) {
      Fail(grasp_->reason);
      return status_;
    }
    manipulator_.SetGrasping(true);
    done = true;
  }
  if (done) {
    if (++status_.action >= int(plan_.actions.size())) {
      status_.state = ExecutionState::kSucceeded;
      status_.action = int(plan_.actions.size()) - 1;
    } else {
      StartAction(t_now);
    }
  }
  return status_;
}

}  // namespace wg::agent
