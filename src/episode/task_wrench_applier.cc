#include "episode/task_wrench_applier.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wg::episode {

TaskWrenchApplier::TaskWrenchApplier(sim::Simulation& sim, const core::TaskSpec& task)
    : sim_(sim),
      task_(task),
      scheduled_(int(task.poses.size() * core::UserWrenchIndices(task).size())) {}

void TaskWrenchApplier::Schedule(const agent::PlanExecutor& executor, int carry) {
  const auto& move = std::get<core::MoveTaskAction>(executor.plan().actions[carry]);
  std::vector<double> t_reached;
  const core::Status layout = core::CarryArrivalTimes(move, task_, &t_reached);
  if (!layout.ok)
    throw std::logic_error("the plan's carry (action " + std::to_string(carry) +
                           ") has no room for the task's wrenches: " + layout.reason);
  // the effector starts the carry's interpolation at the action's start time
  for (double& t : t_reached) t += executor.action_start_time();
  for (const core::WrenchWindow& w : core::WrenchWindows(task_, t_reached)) {
    AppliedWrench a;
    a.window = w;
    a.w = task_.wrenches[w.wrench].wrench;
    a.frame = task_.wrenches[w.wrench].frame;
    applied_.push_back(a);
  }
  scheduled_from_plan_ = true;
}

core::Wrench TaskWrenchApplier::InWorld(const AppliedWrench& a, const core::Pose& X_WO) const {
  if (a.frame != "object") return a.w;
  // an object-frame wrench turns with the object: re-expressed from its current orientation
  const Eigen::Matrix3d& R_WO = X_WO.linear();
  core::Wrench w_W;
  w_W << R_WO * a.w.head<3>(), R_WO * a.w.tail<3>();
  return w_W;
}

void TaskWrenchApplier::Step(const agent::PlanExecutor& executor) {
  if (scheduled_ == 0) return;
  const double t = sim_.time();
  const int carry = core::CarryActionIndex(executor.plan());
  const bool carrying = carry >= 0 && executor.status().action == carry &&
                        executor.status().state == agent::ExecutionState::kRunning;
  if (!scheduled_from_plan_ && carrying) Schedule(executor, carry);
  const core::Pose X_WO = sim_.ObjectPose(task_.object);
  const core::Pose X_EO = sim_.arm_state().X_WE.inverse() * X_WO;
  core::Wrench total = core::Wrench::Zero();
  std::vector<AppliedWrench*> acting;
  for (AppliedWrench& a : applied_) {
    if (t < a.window.t_start || a.completed) continue;
    if (!a.started) {
      // a window the carry did not reach (it failed or stopped before) is never applied
      if (!carrying || t >= a.window.t_end) continue;
      a.started = true;
      a.X_EO_before = X_EO;
    }
    const core::PoseError e = core::ComparePoses(a.X_EO_before, X_EO);
    a.drift_m = std::max(a.drift_m, e.position);
    a.drift_deg = std::max(a.drift_deg, e.rotation * 180 / M_PI);
    if (t >= a.window.t_end) {
      a.completed = true;
      continue;
    }
    if (!a.t_released && sim_.HandPartsTouching(task_.object).empty()) a.t_released = t;
    if (a.t_released) continue;
    total += core::WrenchProfile(t - a.window.t_start) * InWorld(a, X_WO);
    acting.push_back(&a);
  }
  sim_.SetObjectExternalWrench(task_.object, total);
  // what the physics will integrate, as the simulator holds it
  const core::Wrench held = sim_.ObjectExternalWrench(task_.object);
  for (AppliedWrench* a : acting) {
    a->peak_force = std::max(a->peak_force, held.head<3>().norm());
    a->peak_torque = std::max(a->peak_torque, held.tail<3>().norm());
  }
}

bool TaskWrenchApplier::active() const {
  return std::any_of(applied_.begin(), applied_.end(),
                     [](const AppliedWrench& a) { return a.started && !a.completed; });
}

}  // namespace wg::episode
