// The regrasp, beyond the paper: when no grasp of G can carry out the task from where the object
// stands, the agent sets the object down turned about world z, lets go, perceives it again and
// plans the task from there.
//
// Why a turn helps although the goal stays where it was: the hand's pose at the goal, X_WO_goal
// X_OE, depends only on the grasp, so the grasps that can end the task are the same from any
// start. What the start decides is whether such a grasp can be reached on the table. For a turn
// about world y that tips the top towards the arm, the grasps that end the task on a reachable
// wrist are those on the face that ends away from the arm; from a box yawed 23-60 deg, that face
// starts on the far side of the box, beyond the LWR. Turned until a face is aligned with world y,
// the box offers it to the arm.
//
// The placement is a task of the object itself (PlacementTask): lift, turn about world z through
// the centre, lower to just above the table. The task from the placed pose (TaskFromPlacedPose)
// keeps the task's last pose in the world, so the physics judges the same goal.
#pragma once

#include <string>
#include <vector>

#include "core/pose.h"
#include "core/scenario.h"

namespace wg::agent {

struct RegraspParams {
  bool enabled = true;
  double lift = 0.03;       // [m] the placement rises this far before it turns (the load
                            // determination's rise of 0.02 m is part of it)
  double set_down = 0.002;  // [m] the placement's last pose is this far above the start, so the
                            // hand lets go of a box that rests on the table without pressing it
  double min_turn_deg = 5;  // a turn smaller than this is not worth a regrasp
};

// The turns about world z (deg, in (-180, 180]) that bring a face of the object at X_WO square to
// the world axes, smallest first, without those below min_turn_deg. The faces are those of the
// object axis that lies most nearly horizontal.
std::vector<double> PlacementTurns(const core::Pose& X_WO, double min_turn_deg);

// X_WO turned by turn_deg about world z through the object's centre.
core::Pose TurnedAboutZ(const core::Pose& X_WO, double turn_deg);

// The placement of `object`: up by params.lift, turned by turn_deg about world z at that height,
// then down to params.set_down above where it stood; gravity is its only wrench.
core::TaskSpec PlacementTask(const std::string& object, double turn_deg,
                             const RegraspParams& params);

// `task`, stated for the object at X_WO0, as a task from X_WO_now: every pose keeps its position in
// the world (the centre at X_WO0's plus the pose's translation); the last pose keeps its
// orientation in the world too (it is the goal), the others keep their turn relative to the start.
// Timings and wrenches are the task's.
core::TaskSpec TaskFromPlacedPose(const core::TaskSpec& task, const core::Pose& X_WO0,
                                  const core::Pose& X_WO_now);

}  // namespace wg::agent
