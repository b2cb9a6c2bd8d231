// Wrenches w_O = [f; tau] (force first), expressed in frame O about O's origin, SI units.
#pragma once

#include <Eigen/Core>

#include "core/pose.h"

namespace wg::core {

using Wrench = Eigen::Matrix<double, 6, 1>;

// Re-expresses a wrench given in frame A (about A's origin) in frame B (about B's origin),
// where X_AB is the pose of B in A.
inline Wrench ReexpressWrench(const Pose& X_AB, const Wrench& w_A) {
  const Eigen::Matrix3d R_BA = X_AB.linear().transpose();
  const Eigen::Vector3d p_AB = X_AB.translation();
  const Eigen::Vector3d f_A = w_A.head<3>();
  // moment about B's origin: tau_B = tau_A - p_AB x f_A, then rotate into B
  const Eigen::Vector3d tau_about_B = w_A.tail<3>() - p_AB.cross(f_A);
  Wrench w_B;
  w_B << R_BA * f_A, R_BA * tau_about_B;
  return w_B;
}

}  // namespace wg::core
