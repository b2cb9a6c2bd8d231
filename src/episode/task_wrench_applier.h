// The task's user wrenches acting on the carried object in the physics (the schedule of
// core/task_wrench_schedule.h): once the carry has brought the object to a task pose, each user
// wrench of W is applied in turn through the simulator's external wrench on the object, in its
// stated frame, and the object's drift in the hand during its window is measured. Windows are
// anchored on the executed plan: the carry's start time from the executor and its waypoint
// durations, not on a guess of when the arm gets there.
#pragma once

#include <string>
#include <vector>

#include "agent/plan_executor.h"
#include "core/pose.h"
#include "core/scenario.h"
#include "core/task_wrench_schedule.h"
#include "core/wrench.h"
#include "episode/physics_verdict.h"
#include "sim/simulation.h"

namespace wg::episode {

class TaskWrenchApplier {
 public:
  // `sim` must outlive the applier.
  TaskWrenchApplier(sim::Simulation& sim, const core::TaskSpec& task);

  // One control step at sim.time(), after the agent's step and before the physics step: sets the
  // object's external wrench for the coming step. Throws std::logic_error when the executed
  // plan's carry does not have the layout the schedule gives it (the planner makes it).
  void Step(const agent::PlanExecutor& executor);

  // A window has begun and not yet ended: the run must not stop before it has.
  bool active() const;
  // How many windows the task has: one per task pose and user wrench.
  int scheduled() const { return scheduled_; }
  // Every window of the schedule once the carry has started (empty before).
  const std::vector<AppliedWrench>& applied() const { return applied_; }

 private:
  void Schedule(const agent::PlanExecutor& executor, int carry);
  core::Wrench InWorld(const AppliedWrench& a, const core::Pose& X_WO) const;

  sim::Simulation& sim_;
  const core::TaskSpec& task_;
  int scheduled_ = 0;
  bool scheduled_from_plan_ = false;
  std::vector<AppliedWrench> applied_;
};

}  // namespace wg::episode
