#include "perception/pose_information.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "perception/marker_pose.h"

namespace wg::perception {
PoseInformation MarkerCornerInformation(const core::Pose& X_WM, double size,
                                        const Eigen::Vector3d& p_WO,
                                        const core::CameraIntrinsics& k, const core::Pose& X_WC,
                                        double corner_sigma_px) {
  const core::Pose X_KW = (X_WC * MujocoCameraFromOptical()).inverse();
  const double h = 0.5 * size;
  PoseInformation info = PoseInformation::Zero();
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(-h, -h), Eigen::Vector2d(h, -h),
                                   Eigen::Vector2d(h, h), Eigen::Vector2d(-h, h)}) {
    const Eigen::Vector3d p_W = X_WM * Eigen::Vector3d(c.x(), c.y(), 0);
    const Eigen::Vector3d p_K = X_KW * p_W;
    if (p_K.z() <= 1e-9) continue;
    Eigen::Matrix<double, 2, 3> d_pixel_d_pK;
    d_pixel_d_pK << k.fx / p_K.z(), 0, -k.fx * p_K.x() / (p_K.z() * p_K.z()), 0, k.fy / p_K.z(),
        -k.fy * p_K.y() / (p_K.z() * p_K.z());
    // d p_W / d [omega; v] = [-skew(p_W - p_WO), I]
    Eigen::Matrix<double, 3, 6> d_pW;
    d_pW << -core::Skew(p_W - p_WO), Eigen::Matrix3d::Identity();
    const Eigen::Matrix<double, 2, 6> J = d_pixel_d_pK * X_KW.linear() * d_pW;
    info += J.transpose() * J;
  }
  return info / (corner_sigma_px * corner_sigma_px);
}

PoseInformation IsotropicPoseInformation(double sigma_rotation, double sigma_position) {
  PoseTangent d;
  d << Eigen::Vector3d::Constant(1 / (sigma_rotation * sigma_rotation)),
      Eigen::Vector3d::Constant(1 / (sigma_position * sigma_position));
  return d.asDiagonal();
}

PoseTangent PoseDifference(const core::Pose& X_a, const core::Pose& X_b) {
  PoseTangent d;
  d << core::RotationVector(X_a.linear(), X_b.linear()), X_b.translation() - X_a.translation();
  return d;
}

core::Pose RetractPose(const core::Pose& X, const PoseTangent& delta) {
  core::Pose out = X;
  const Eigen::Vector3d w = delta.head<3>();
  const double angle = w.norm();
  if (angle > 0) out.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() * X.linear();
  out.translation() += delta.tail<3>();
  return out;
}

core::Pose FusePoses(const core::Pose& X_prior, const PoseInformation& I_prior,
                     const core::Pose& X_meas, const PoseInformation& I_meas) {
  const PoseTangent delta = PoseDifference(X_prior, X_meas);
  const PoseTangent step = (I_prior + I_meas).ldlt().solve(I_meas * delta);
  return RetractPose(X_prior, step);
}

}  // namespace wg::perception
