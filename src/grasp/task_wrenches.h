// Task wrench sets W: the external wrenches a grasp must resist during a task, in the object
// frame O (at the centre of mass), as columns [f; tau] about the com.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/pose.h"
#include "core/scenario.h"
#include "core/wrench.h"
#include "grasp/contact_model.h"

namespace wg::grasp {

enum class WrenchFrame { kWorld, kObject };

// A user wrench: in world axes (re-expressed at every object pose of the task) or in the object
// frame (pose independent). Torques are about the object's centre of mass in both cases.
struct UserWrench {
  core::Wrench w = core::Wrench::Zero();
  WrenchFrame frame = WrenchFrame::kWorld;
};

struct TaskWrenchSpec {
  double mass = 0;  // object mass [kg]; 0 leaves gravity out
  Eigen::Vector3d gravity_W{0, 0, -9.81};
  std::vector<core::Pose> poses_WO;  // the object poses of the task T, X_WO
  std::vector<UserWrench> user;
};

// w_O = blockdiag(R_WO^T, R_WO^T) w_W: a wrench about the com in world axes seen in O.
core::Wrench WorldToObject(const core::Pose& X_WO, const core::Wrench& w_W);

// The gravity wrench [m g; 0] (about the com) at each pose, in O.
WrenchMatrix GravityWrenches(double mass, const Eigen::Vector3d& gravity_W,
                             const std::vector<core::Pose>& poses_WO);

// The task wrench set: gravity at each pose, then each world-frame user wrench at each pose,
// then each object-frame user wrench once. Without poses, world-frame wrenches use the identity
// pose and gravity is left out.
WrenchMatrix TaskWrenchSet(const TaskWrenchSpec& spec);

// The task wrench set of a scenario's task for an object of mass `mass` at X_WO (the perceived or
// the true initial pose): gravity at each pose of T when the task lists it, plus its user wrenches.
WrenchMatrix ScenarioTaskWrenches(const core::TaskSpec& task, double mass, const core::Pose& X_WO);

}  // namespace wg::grasp
