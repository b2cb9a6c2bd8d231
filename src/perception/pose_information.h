// How well an image pins an object's pose down, and the fusion of two pose estimates by it.
//
// A single square tag fixes its pose across the line of sight far better than along it: its
// depth comes from its apparent size alone. On the workcell's renders, one 40 mm tag 0.98 m away
// at 45 deg gave an object pose 4.6 mm off along the line of sight and 0.65 mm across it. A pose
// estimate therefore carries its Fisher information from the corners' pixels, so that whoever
// fuses it with other knowledge (the in-hand correction, agent/plan_executor.h) takes from it the
// directions it measures well and keeps the rest.
//
// Tangent of a pose X = (R, t): delta = [omega; v] in world axes, X' = (Exp(omega) R, t + v), i.e.
// the rotation turns about the pose's own origin (the object's centre).
#pragma once

#include <Eigen/Core>

#include "core/camera.h"
#include "core/pose.h"

namespace wg::perception {

using PoseInformation = Eigen::Matrix<double, 6, 6>;
using PoseTangent = Eigen::Matrix<double, 6, 1>;

// The information about the pose of a body with origin p_WO from the four corners of a square
// marker of black-square edge `size` at X_WM (corners at (+-size/2, +-size/2, 0) in M), seen by a
// camera at X_WC (MuJoCo camera frame) with intrinsics k, each corner's pixel with independent
// isotropic noise of corner_sigma_px: sum over the corners of J^T J / sigma^2, J the 2 x 6
// derivative of the corner's pixel by the tangent. Zero for a corner behind the camera.
PoseInformation MarkerCornerInformation(const core::Pose& X_WM, double size,
                                        const Eigen::Vector3d& p_WO,
                                        const core::CameraIntrinsics& k, const core::Pose& X_WC,
                                        double corner_sigma_px);

// Isotropic information of a pose known to sigma_rotation [rad] about every axis and
// sigma_position [m] along every axis (both > 0).
PoseInformation IsotropicPoseInformation(double sigma_rotation, double sigma_position);

// The tangent from X_a to X_b: [log(R_b R_a^T); t_b - t_a].
PoseTangent PoseDifference(const core::Pose& X_a, const core::Pose& X_b);
// X moved along the tangent delta.
core::Pose RetractPose(const core::Pose& X, const PoseTangent& delta);

// The most probable pose given a prior (X_prior, I_prior) and a measurement (X_meas, I_meas),
// both Gaussian on the tangent at X_prior: X_prior moved by (I_prior + I_meas)^-1 I_meas
// delta_meas. I_prior must be positive definite; I_meas positive semi-definite (zero gives the
// prior back, an information far larger than the prior's gives the measurement).
core::Pose FusePoses(const core::Pose& X_prior, const PoseInformation& I_prior,
                     const core::Pose& X_meas, const PoseInformation& I_meas);

}  // namespace wg::perception
