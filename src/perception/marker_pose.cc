#include "perception/marker_pose.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <stdexcept>
#include <vector>

namespace wg::perception {
namespace {

// The tag's corners in frame A (libapriltag's tag frame), in libapriltag's detection order,
// which is the order OpenCV's IPPE for squares expects.
std::vector<cv::Point3d> CornersInA(double tag_size) {
  const double h = 0.5 * tag_size;
  return {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
}

// How well a pose X_KA fits the detected corners, each corner posed in K once: libapriltag's
// object-space error (the summed squared distance of the posed corners from the lines of sight
// through their pixels [m^2]) and the RMS reprojection error [px].
void FitErrors(const core::Pose& X_KA, const std::vector<cv::Point3d>& corners_A,
               const TagDetection& d, const core::CameraIntrinsics& k, MarkerObservation& obs) {
  double object_space = 0, pixels2 = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p_K = X_KA * Eigen::Vector3d(corners_A[i].x, corners_A[i].y, 0);
    const Eigen::Vector3d ray((d.corners[i].x() - k.cx) / k.fx, (d.corners[i].y() - k.cy) / k.fy,
                              1);
    object_space += (p_K - ray * ray.dot(p_K) / ray.squaredNorm()).squaredNorm();
    pixels2 += p_K.z() > 1e-9 ? (Project(k, p_K) - d.corners[i]).squaredNorm() : 1e6;
  }
  obs.object_space_error = object_space;
  obs.reprojection_error = std::sqrt(pixels2 / 4);
}

Eigen::Matrix3d Rx180() { return Eigen::Vector3d(1, -1, -1).asDiagonal(); }

}  // namespace

core::Pose MujocoCameraFromOptical() {
  core::Pose X_CK = core::Pose::Identity();
  X_CK.linear() = Rx180();
  return X_CK;
}

core::Pose AprilTagFromMarker() {
  core::Pose X_AM = core::Pose::Identity();
  X_AM.linear() = Rx180();
  return X_AM;
}

core::Pose WorldFromAprilTagPose(const core::Pose& X_WC, const core::Pose& X_KA) {
  return X_WC * MujocoCameraFromOptical() * X_KA * AprilTagFromMarker();
}

Eigen::Vector2d Project(const core::CameraIntrinsics& k, const Eigen::Vector3d& p_K) {
  return {k.fx * p_K.x() / p_K.z() + k.cx, k.fy * p_K.y() / p_K.z() + k.cy};
}

bool ProjectWorldPoint(const core::CameraIntrinsics& k, const core::Pose& X_WC,
                       const Eigen::Vector3d& p_W, Eigen::Vector2d* pixel) {
  const Eigen::Vector3d p_K = (X_WC * MujocoCameraFromOptical()).inverse() * p_W;
  if (p_K.z() <= 1e-6) return false;
  *pixel = Project(k, p_K);
  return true;
}

double ViewingAngle(const core::Pose& X_WM, const Eigen::Vector3d& p_WC) {
  const Eigen::Vector3d to_camera = p_WC - X_WM.translation();
  const double n = to_camera.norm();
  if (n < 1e-12) return M_PI / 2;
  const double c = X_WM.linear().col(2).dot(to_camera) / n;
  return std::acos(std::clamp(c, -1.0, 1.0));
}

MarkerObservation EstimateMarkerPose(const TagDetection& detection, double tag_size,
                                     const core::CameraIntrinsics& k, const core::Pose& X_WC) {
  if (!(tag_size > 0)) throw std::invalid_argument("EstimateMarkerPose: tag_size must be > 0");
  if (!(k.fx > 0) || !(k.fy > 0)) throw std::invalid_argument("EstimateMarkerPose: bad intrinsics");

  // IPPE for squares (OpenCV): the analytic pose of a planar square from its four corners, the
  // better of its two solutions by reprojection error. libapriltag's estimate_tag_pose (50 steps
  // of orthogonal iteration from each of two starts) took 0.7-1.1 ms a tag, IPPE tens of
  // microseconds, with the same accuracy over the localisation sweep (perception_bench: mean
  // 0.756 against 0.754 mm and 0.096 deg for both, worst 2.01 mm both, 0.238 against 0.231 deg).
  const std::vector<cv::Point3d> corners_A = CornersInA(tag_size);
  std::vector<cv::Point2d> pixels(4);
  for (int i = 0; i < 4; ++i) pixels[i] = {detection.corners[i].x(), detection.corners[i].y()};
  const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  cv::Vec3d rvec, tvec;
  cv::solvePnP(corners_A, pixels, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE);
  cv::Matx33d R_cv;
  cv::Rodrigues(rvec, R_cv);
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = R_cv(r, c);
    t(r) = tvec[r];
  }
  // the rotation is orthonormal up to rounding; re-orthonormalise so that the pose algebra
  // downstream (inverse = transpose) stays exact
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0) R = -R;  // cannot happen for a valid estimate; keep R proper anyway

  MarkerObservation obs;
  obs.id = detection.id;
  obs.size = tag_size;
  obs.X_KA.linear() = R;
  obs.X_KA.translation() = t;
  obs.X_WM = WorldFromAprilTagPose(X_WC, obs.X_KA);
  obs.hamming = detection.hamming;
  obs.decision_margin = detection.decision_margin;
  obs.viewing_angle = ViewingAngle(obs.X_WM, X_WC.translation());
  FitErrors(obs.X_KA, corners_A, detection, k, obs);
  obs.detection = detection;
  obs.intrinsics = k;
  obs.X_WC = X_WC;
  return obs;
}

TagSizes TagSizesOf(const std::vector<core::ObjectSpec>& objects) {
  TagSizes sizes;
  for (const auto& o : objects)
    for (const auto& m : o.markers) sizes[m.id] = m.size;
  return sizes;
}

MarkerScan EstimateMarkerPoses(const std::vector<TagDetection>& detections, const TagSizes& sizes,
                               const core::CameraIntrinsics& k, const core::Pose& X_WC) {
  MarkerScan scan;
  for (const auto& d : detections) {
    const auto it = sizes.find(d.id);
    if (it == sizes.end()) {
      scan.unknown.push_back(d);
      continue;
    }
    scan.markers.push_back(EstimateMarkerPose(d, it->second, k, X_WC));
  }
  std::stable_sort(
      scan.markers.begin(), scan.markers.end(),
      [](const MarkerObservation& a, const MarkerObservation& b) { return a.id < b.id; });
  return scan;
}

}  // namespace wg::perception
