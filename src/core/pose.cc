#include "core/pose.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wg::core {

Pose MakePose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Pose X = Pose::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R_from, const Eigen::Matrix3d& R_to) {
  const Eigen::AngleAxisd turn(Eigen::Matrix3d(R_to * R_from.transpose()));
  return turn.angle() * turn.axis();
}

Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d RpyFromRotation(const Eigen::Matrix3d& R) {
  // inverse of Rz(y) Ry(p) Rx(r); pitch in [-pi/2, pi/2]
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

Vector7 Vector7FromPose(const Pose& X) {
  Eigen::Quaterniond q(X.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;  // canonical hemisphere, so round trips compare equal
  Vector7 v;
  v << X.translation(), q.w(), q.x(), q.y(), q.z();
  return v;
}

Pose PoseFromVector7(const Vector7& v) {
  const Eigen::Quaterniond q(v(3), v(4), v(5), v(6));
  if (!(q.norm() > 1e-9)) throw std::invalid_argument("quaternion has zero norm");
  return MakePose(v.head<3>(), q);
}

double RotationDistance(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  // acos of the trace loses precision near 0: use the axis-angle of the relative rotation
  const Eigen::Quaterniond q(R_a.transpose() * R_b);
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

PoseError ComparePoses(const Pose& X_a, const Pose& X_b) {
  return {(X_a.translation() - X_b.translation()).norm(),
          RotationDistance(X_a.linear(), X_b.linear())};
}

}  // namespace wg::core
