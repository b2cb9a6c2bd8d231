#include "perception/marker_pose.h"

#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/common/matd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace wg::perception {
namespace {

// Layout of libapriltag's matd_t (two unsigned ints, then a flexible array of doubles) with fixed
// storage for a 3x3 matrix, so that a homography can be handed back to libapriltag without
// matd_create (Debian's libapriltag.so does not export the matd_* functions).
struct Matd3x3 {
  unsigned int nrows = 3, ncols = 3;
  double data[9];
};

// Releases a matrix libapriltag allocated: matd_create makes one calloc block and matd_destroy
// is free(), but matd_destroy is not exported by Debian's library.
void FreeMatd(matd_t* m) { std::free(m); }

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

  // rebuild the libapriltag detection the estimator reads (corners and homography)
  Matd3x3 H;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) H.data[r * 3 + c] = detection.H(r, c);
  apriltag_detection_t det{};
  det.id = detection.id;
  det.hamming = detection.hamming;
  det.decision_margin = float(detection.decision_margin);
  det.H = reinterpret_cast<matd_t*>(&H);
  det.c[0] = detection.center.x();
  det.c[1] = detection.center.y();
  for (int i = 0; i < 4; ++i) {
    det.p[i][0] = detection.corners[i].x();
    det.p[i][1] = detection.corners[i].y();
  }
  apriltag_detection_info_t info{&det, tag_size, k.fx, k.fy, k.cx, k.cy};
  apriltag_pose_t pose{nullptr, nullptr};
  MarkerObservation obs;
  obs.object_space_error = estimate_tag_pose(&info, &pose);
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = MATD_EL(pose.R, r, c);
    t(r) = MATD_EL(pose.t, r, 0);
  }
  FreeMatd(pose.R);
  FreeMatd(pose.t);

  // orthogonal iteration returns a rotation up to rounding; re-orthonormalise so that the pose
  // algebra downstream (inverse = transpose) stays exact
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0) R = -R;  // cannot happen for a valid estimate; keep R proper anyway

  obs.id = detection.id;
  obs.size = tag_size;
  obs.X_KA.linear() = R;
  obs.X_KA.translation() = t;
  obs.X_WM = WorldFromAprilTagPose(X_WC, obs.X_KA);
  obs.hamming = detection.hamming;
  obs.decision_margin = detection.decision_margin;
  obs.viewing_angle = ViewingAngle(obs.X_WM, X_WC.translation());
  // the object points of libapriltag's corners in frame A, in detection order
  const double s = 0.5 * tag_size;
  const Eigen::Vector3d corners_A[4] = {{-s, s, 0}, {s, s, 0}, {s, -s, 0}, {-s, -s, 0}};
  double sum2 = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p_K = obs.X_KA * corners_A[i];
    sum2 += p_K.z() > 1e-9 ? (Project(k, p_K) - detection.corners[i]).squaredNorm() : 1e6;
  }
  obs.reprojection_error = std::sqrt(sum2 / 4);
  obs.detection = detection;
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
