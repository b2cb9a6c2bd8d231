#include "core/task_wrench_schedule.h"

#include <algorithm>
#include <stdexcept>

namespace wg::core {

double WrenchProfile(double s) {
  if (s <= 0 || s >= kWrenchWindow) return 0.0;
  if (s < kWrenchRampOn) return s / kWrenchRampOn;
  if (s <= kWrenchRampOn + kWrenchHold) return 1.0;
  return (kWrenchWindow - s) / kWrenchRampOff;
}

std::vector<int> UserWrenchIndices(const TaskSpec& task) {
  std::vector<int> out;
  for (size_t i = 0; i < task.wrenches.size(); ++i)
    if (!task.wrenches[i].gravity) out.push_back(int(i));
  return out;
}

double TaskPoseDwell(const TaskSpec& task) {
  return double(UserWrenchIndices(task).size()) * kWrenchWindow;
}

std::vector<WrenchWindow> WrenchWindows(const TaskSpec& task,
                                        const std::vector<double>& t_reached) {
  if (t_reached.size() != task.poses.size())
    throw std::invalid_argument("WrenchWindows: one arrival time per task pose");
  const std::vector<int> user = UserWrenchIndices(task);
  std::vector<WrenchWindow> out;
  for (size_t k = 0; k < t_reached.size(); ++k)
    for (size_t j = 0; j < user.size(); ++j) {
      const double t0 = t_reached[k] + double(j) * kWrenchWindow;
      out.push_back({int(k), user[j], t0, t0 + kWrenchWindow});
    }
  return out;
}

std::vector<TaskWaypoint> WithTaskPoseDwells(const std::vector<TaskWaypoint>& s_r, double dwell) {
  if (!(dwell > 0)) return s_r;
  std::vector<TaskWaypoint> out;
  for (const TaskWaypoint& w : s_r) {
    out.push_back(w);
    out.push_back({w.X_WE, dwell, w.q});
  }
  return out;
}

int CarryActionIndex(const Plan& plan) {
  bool grasped = false;
  for (size_t i = 0; i < plan.actions.size(); ++i) {
    if (std::holds_alternative<GraspAction>(plan.actions[i])) grasped = true;
    if (grasped && std::holds_alternative<MoveTaskAction>(plan.actions[i])) return int(i);
  }
  return -1;
}

Status CarryArrivalTimes(const MoveTaskAction& carry, const TaskSpec& task,
                         std::vector<double>* t_reached) {
  const double dwell = TaskPoseDwell(task);
  const size_t per_pose = dwell > 0 ? 2 : 1;
  const size_t n = task.poses.size();
  if (carry.s_r.size() != per_pose * n)
    return Status::Fail("the carry has " + std::to_string(carry.s_r.size()) +
                        " waypoints, the task's " + std::to_string(n) + " pose(s) need " +
                        std::to_string(per_pose * n));
  t_reached->clear();
  double t = 0;
  for (size_t k = 0; k < n; ++k) {
    const TaskWaypoint& at_pose = carry.s_r[per_pose * k];
    t += at_pose.t;
    t_reached->push_back(t);
    if (per_pose == 1) continue;
    const TaskWaypoint& hold = carry.s_r[per_pose * k + 1];
    const PoseError e = ComparePoses(hold.X_WE, at_pose.X_WE);
    if (e.position > 1e-9 || e.rotation > 1e-9 || std::abs(hold.t - dwell) > 1e-9)
      return Status::Fail("carry waypoint " + std::to_string(per_pose * k + 1) +
                          " is not a dwell of " + std::to_string(dwell) + " s at task pose " +
                          std::to_string(k));
    t += hold.t;
  }
  return Status::Ok();
}

}  // namespace wg::core
