// The physics verdict of a run, from the simulator's truth: whether the hand held the object
// where the task wanted it.
#pragma once

#include <optional>

#include "core/pose.h"

namespace wg::episode {

struct PhysicsVerdict {
  // grasped, never more than 1 cm / 10 deg off its place in the hand, and where the task wanted
  // it at the end (within 3 cm: the impedance sag of a lift is ~1 cm)
  bool held = false;
  bool grasped = false;  // the agent took its tactile snapshot alpha (the Grasp action ended)
  double drift_m = 0, drift_deg = 0;  // worst object-to-hand drift since the grasp
  core::PoseError final_pose_error;   // final object pose against the task's goal
  core::Pose X_WO_final = core::Pose::Identity();
  double lifted_m = 0;  // final minus initial height of the object
};

// Follows the object's pose in the hand E from the grasp on.
class HandDriftMonitor {
 public:
  // `grasped`: the grasp has been made (the first call with true fixes the reference X_EO).
  void Update(bool grasped, const core::Pose& X_WE, const core::Pose& X_WO);
  bool grasped() const { return X_EO_grasp_.has_value(); }
  double worst_m() const { return worst_m_; }
  double worst_deg() const { return worst_deg_; }

 private:
  std::optional<core::Pose> X_EO_grasp_;
  double worst_m_ = 0, worst_deg_ = 0;
};

// X_WO_initial and X_WO_final: the object's true poses at the start and the end; X_WO_goal: the
// last pose of the task.
PhysicsVerdict JudgePhysics(const HandDriftMonitor& drift, const core::Pose& X_WO_initial,
                            const core::Pose& X_WO_final, const core::Pose& X_WO_goal);

}  // namespace wg::episode
