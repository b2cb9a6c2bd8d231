// The physics verdict of a run, from the simulator's truth: whether the hand held the object
// where the task wanted it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/pose.h"
#include "core/task_wrench_schedule.h"
#include "core/wrench.h"

namespace wg::episode {

// One window of the schedule and what happened in it.
struct AppliedWrench {
  core::WrenchWindow window;  // task pose, index into task.wrenches, t_start / t_end (simulated)
  core::Wrench w = core::Wrench::Zero();  // as stated: [f; tau] about the centre of mass
  std::string frame;                      // "world" or "object"
  // started: the carry was still running when the window began (a window, once begun, runs to
  // its end whatever the agent does: the push is external); completed: its end was reached
  bool started = false, completed = false;
  // when the object had left the hand (no part of the hand touched it): the wrench stops acting
  // then, as a push ends once what it pushes gives way; left alone, a task's 100 N on a free
  // 0.5 kg object would fling it at tens of m/s into the walls. An object turned or slid in the
  // hand but still touching it is pushed on to the window's end.
  std::optional<double> t_released;
  // worst object-to-hand drift during the window against the object's pose in the hand just
  // before it
  double drift_m = 0, drift_deg = 0;
  // largest applied force [N] and torque [Nm], read back from the simulator's external wrench
  double peak_force = 0, peak_torque = 0;
  core::Pose X_EO_before = core::Pose::Identity();  // the drift's reference
};

struct PhysicsVerdict {
  // grasped, never more than 1 cm / 10 deg off its place in the hand (the task's wrench windows
  // included), every scheduled wrench applied to its end, and where the task wanted it at the end
  // (within 3 cm: the impedance sag of a lift is ~1 cm)
  bool held = false;
  bool grasped = false;  // the agent took its tactile snapshot alpha (the Grasp action ended)
  double drift_m = 0, drift_deg = 0;  // worst object-to-hand drift since the grasp
  core::PoseError final_pose_error;   // final object pose against the task's goal
  core::Pose X_WO_final = core::Pose::Identity();
  double lifted_m = 0;                  // final minus initial height of the object
  int wrenches_scheduled = 0;           // task poses x user wrenches
  std::vector<AppliedWrench> wrenches;  // the task's user wrenches as applied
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
// last pose of the task; `wrenches` the windows of the task's user wrenches, of `scheduled`.
PhysicsVerdict JudgePhysics(const HandDriftMonitor& drift, const core::Pose& X_WO_initial,
                            const core::Pose& X_WO_final, const core::Pose& X_WO_goal,
                            const std::vector<AppliedWrench>& wrenches = {}, int scheduled = 0);

}  // namespace wg::episode
