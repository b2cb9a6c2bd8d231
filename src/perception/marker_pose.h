// Marker pose from one tag detection, and the frame conversions between libapriltag's conventions
// and the project's (the second half of the virtual receptor r_cam).
//
// Frames (monogram notation, X_AB = pose of B in A):
//   W  world.
//   C  MuJoCo camera frame: x right in the image, y up, the camera looks along -z.
//   K  optical frame (libapriltag's camera frame): x right, y down, z forward out of the lens.
//      X_CK = rotation of 180 deg about x.
//   A  libapriltag's tag frame: origin at the tag centre, x right and y down as the tag is printed,
//      z into the tag (away from a viewer in front of it).
//   M  the project's marker frame (core::MarkerSpec): x right, y up as printed, z out of the face.
//      X_AM = rotation of 180 deg about x.
// So X_WM = X_WC * X_CK * X_KA * X_AM, X_KA from the tag's four corners (OpenCV's IPPE for
// squares).
#pragma once

#include <Eigen/Core>
#include <map>
#include <vector>

#include "core/camera.h"
#include "core/pose.h"
#include "core/scenario.h"
#include "perception/tag_detector.h"

namespace wg::perception {

// X_CK: the optical frame K in the MuJoCo camera frame C.
core::Pose MujocoCameraFromOptical();
// X_AM: the project's marker frame M in libapriltag's tag frame A.
core::Pose AprilTagFromMarker();
// X_WM from the camera pose X_WC (MuJoCo camera frame) and libapriltag's tag pose X_KA.
core::Pose WorldFromAprilTagPose(const core::Pose& X_WC, const core::Pose& X_KA);

// Pixel (x right, y down) of a point p_K given in the optical frame; precondition p_K.z() > 0.
Eigen::Vector2d Project(const core::CameraIntrinsics& k, const Eigen::Vector3d& p_K);
// Pixel of a world point seen by a camera at X_WC (MuJoCo camera frame). The point must lie in
// front of the camera; returns false (and leaves `pixel` alone) when it does not.
bool ProjectWorldPoint(const core::CameraIntrinsics& k, const core::Pose& X_WC,
                       const Eigen::Vector3d& p_W, Eigen::Vector2d* pixel);

// Angle [rad] between the marker's outward normal (z of M) and the direction from the marker's
// origin to the camera at p_WC: 0 = the marker faces the camera squarely, pi/2 = edge-on, more
// than pi/2 = the camera is behind the face.
double ViewingAngle(const core::Pose& X_WM, const Eigen::Vector3d& p_WC);

// One marker seen by the camera: <marker id, X_WM> plus the quality of the estimate.
struct MarkerObservation {
  int id = -1;
  double size = 0;  // black-square edge [m] used for the pose
  core::Pose X_WM = core::Pose::Identity();
  core::Pose X_KA = core::Pose::Identity();  // the tag frame A in K, for diagnostics
  int hamming = 0;
  double decision_margin = 0;
  double viewing_angle = 0;       // [rad], see ViewingAngle, from the estimated X_WM
  double object_space_error = 0;  // libapriltag's measure of the pose's fit [m^2]
  double reprojection_error =
      0;  // RMS distance [px] of the 4 reprojected corners to the detected ones
  TagDetection detection;
  // the camera that saw it, so that fusion can weigh the corners (pose_information.h)
  core::CameraIntrinsics intrinsics;
  core::Pose X_WC = core::Pose::Identity();
};

// Pose of one detected tag with black-square edge `tag_size` [m], intrinsics `k` (optical
// convention) and the camera's pose X_WC (MuJoCo camera frame).
// Throws std::invalid_argument when tag_size <= 0 or k.fx/k.fy <= 0 (caller bugs, not data).
MarkerObservation EstimateMarkerPose(const TagDetection& detection, double tag_size,
                                     const core::CameraIntrinsics& k, const core::Pose& X_WC);

// Black-square edge [m] of every marker id of a scenario's objects.
using TagSizes = std::map<int, double>;
TagSizes TagSizesOf(const std::vector<core::ObjectSpec>& objects);

// All detections of one image: the ones with a known id get a pose, the others (a tag of another
// scenario or a decoding error) are listed in `unknown`.
struct MarkerScan {
  std::vector<MarkerObservation> markers;  // sorted by id
  std::vector<TagDetection> unknown;
};
MarkerScan EstimateMarkerPoses(const std::vector<TagDetection>& detections, const TagSizes& sizes,
                               const core::CameraIntrinsics& k, const core::Pose& X_WC);

}  // namespace wg::perception
