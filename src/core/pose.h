// Rigid poses in Drake-style monogram notation: X_AB is the pose of frame B in frame A.
#pragma once

#include <Eigen/Geometry>

namespace wg::core {

using Pose = Eigen::Isometry3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Vector7 = Eigen::Matrix<double, 7, 1>;

// Builds a pose from a translation and a (not necessarily normalised) quaternion.
Pose MakePose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q);

// Fixed-axis roll-pitch-yaw (URDF convention): R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw);
Eigen::Vector3d RpyFromRotation(const Eigen::Matrix3d& R);

// The 7-vector pose format of plans and the command line: [x y z qw qx qy qz].
// PoseFromVector7 throws std::invalid_argument when the quaternion has (near) zero norm.
Vector7 Vector7FromPose(const Pose& X);
Pose PoseFromVector7(const Vector7& v);

// The cross-product matrix: Skew(a) b = a x b.
Eigen::Matrix3d Skew(const Eigen::Vector3d& a);

// The rotation vector (axis times angle, in the frame both are given in) of the turn that takes
// R_from to R_to: log(R_to R_from^T).
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R_from, const Eigen::Matrix3d& R_to);

// Angle [rad] of the rotation R_a^T R_b, in [0, pi].
double RotationDistance(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

// Position distance [m] and rotation distance [rad] between two poses.
struct PoseError {
  double position = 0;
  double rotation = 0;
};
PoseError ComparePoses(const Pose& X_a, const Pose& X_b);

}  // namespace wg::core
