// The arm's workspace as a quick test before IK and collision checks: the wrist centre W (where
// axes 5-7 meet) of a hand pose can be at most upper arm + forearm (d_se + d_ew) from the
// shoulder S, with the lengths the IK read from the arm's URDF.
#pragma once

#include "core/pose.h"
#include "core/status.h"
#include "planning/ik_lwr.h"

namespace wg::planning {

// Distance [m] of the wrist centre of hand pose X_BE (E in the arm base B) from the shoulder.
double WristDistanceFromShoulder(const LwrIk& ik, const core::Pose& X_BE);

// Ok when the wrist centre of X_BE is within reach; fails with the distance otherwise. Within
// reach does not mean that IK has a solution (joint limits, orientation).
core::Status WithinReach(const LwrIk& ik, const core::Pose& X_BE);

}  // namespace wg::planning
