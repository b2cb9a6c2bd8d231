#include "grasp/task_wrenches.h"

namespace wg::grasp {

core::Wrench WorldToObject(const core::Pose& X_WO, const core::Wrench& w_W) {
  const Eigen::Matrix3d R_OW = X_WO.linear().transpose();
  core::Wrench w_O;
  w_O << R_OW * w_W.head<3>(), R_OW * w_W.tail<3>();
  return w_O;
}

WrenchMatrix GravityWrenches(double mass, const Eigen::Vector3d& gravity_W,
                             const std::vector<core::Pose>& poses_WO) {
  core::Wrench w_W;
  w_W << mass * gravity_W, Eigen::Vector3d::Zero();
  WrenchMatrix W(6, poses_WO.size());
  for (size_t k = 0; k < poses_WO.size(); ++k) W.col(k) = WorldToObject(poses_WO[k], w_W);
  return W;
}

WrenchMatrix TaskWrenchSet(const TaskWrenchSpec& spec) {
  std::vector<core::Wrench> out;
  if (spec.mass != 0) {
    const WrenchMatrix g = GravityWrenches(spec.mass, spec.gravity_W, spec.poses_WO);
    for (int k = 0; k < g.cols(); ++k) out.push_back(g.col(k));
  }
  const std::vector<core::Pose> identity{core::Pose::Identity()};
  const std::vector<core::Pose>& poses = spec.poses_WO.empty() ? identity : spec.poses_WO;
  for (const UserWrench& u : spec.user) {
    if (u.frame != WrenchFrame::kWorld) continue;
    for (const core::Pose& X_WO : poses) out.push_back(WorldToObject(X_WO, u.w));
  }
  for (const UserWrench& u : spec.user) {
    if (u.frame == WrenchFrame::kObject) out.push_back(u.w);
  }
  WrenchMatrix W(6, out.size());
  for (size_t k = 0; k < out.size(); ++k) W.col(k) = out[k];
  return W;
}

WrenchMatrix ScenarioTaskWrenches(const core::TaskSpec& task, double mass, const core::Pose& X_WO) {
  TaskWrenchSpec spec;
  spec.poses_WO = core::TaskObjectPoses(X_WO, task);
  for (const core::TaskWrenchSpec& w : task.wrenches) {
    if (w.gravity) {
      spec.mass = mass;
      continue;
    }
    spec.user.push_back(
        {w.wrench, w.frame == "object" ? WrenchFrame::kObject : WrenchFrame::kWorld});
  }
  return TaskWrenchSet(spec);
}

}  // namespace wg::grasp
