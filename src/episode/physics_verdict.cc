#include "episode/physics_verdict.h"

#include <algorithm>
#include <cmath>

#include "core/hold_criterion.h"

namespace wg::episode {

void HandDriftMonitor::Update(bool grasped, const core::Pose& X_WE, const core::Pose& X_WO) {
  if (grasped && !X_EO_grasp_) X_EO_grasp_ = X_WE.inverse() * X_WO;
  if (!X_EO_grasp_) return;
  const core::PoseError e = core::ComparePoses(*X_EO_grasp_, X_WE.inverse() * X_WO);
  worst_m_ = std::max(worst_m_, e.position);
  worst_deg_ = std::max(worst_deg_, e.rotation * 180 / M_PI);
}

PhysicsVerdict JudgePhysics(const HandDriftMonitor& drift, const core::Pose& X_WO_initial,
                            const core::Pose& X_WO_final, const core::Pose& X_WO_goal,
                            const std::vector<AppliedWrench>& wrenches, int scheduled) {
  PhysicsVerdict v;
  v.grasped = drift.grasped();
  v.drift_m = drift.worst_m();
  v.drift_deg = drift.worst_deg();
  v.final_pose_error = core::ComparePoses(X_WO_final, X_WO_goal);
  v.X_WO_final = X_WO_final;
  v.lifted_m = X_WO_final.translation().z() - X_WO_initial.translation().z();
  v.wrenches_scheduled = scheduled;
  v.wrenches = wrenches;
  // a grasp is judged under the task's wrenches only when every one of them has acted in full
  const bool all_applied = int(wrenches.size()) == scheduled &&
                           std::all_of(wrenches.begin(), wrenches.end(),
                                       [](const AppliedWrench& a) { return a.completed; });
  v.held = v.grasped && core::WithinHold(v.drift_m, v.drift_deg) &&
           v.final_pose_error.position < 0.03 && all_applied;
  return v;
}

}  // namespace wg::episode
