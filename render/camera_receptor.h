// The virtual receptor r_cam: renders the scenario's fixed camera offscreen, detects the tag36h11
// markers and outputs <marker id, X_WM> with their detection quality. It lives in render/ because
// it reads MuJoCo's camera pose and renders; the algorithms are in perception/ (no MuJoCo there).
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>

#include "core/camera.h"
#include "core/image.h"
#include "core/pose.h"
#include "core/scenario.h"
#include "perception/marker_pose.h"
#include "perception/tag_detector.h"
#include "render/scene_renderer.h"

namespace wg::render {

struct CameraReceptorConfig {
  perception::DetectorConfig detector;
  // Gaussian pixel noise [grey levels] added to each rendered frame before detection; 0 = none.
  double noise_sigma = 0;
  // Frame k of this receptor draws its noise with seed + k: a run is reproducible from the seed.
  std::uint64_t seed = 1;
  // Principal point = (w/2, h/2) + this shift [px] in both axes. libapriltag's corners use
  // pixel-edge coordinates (pixel u covers [u, u + 1)), and OpenGL puts the optical axis on the
  // edge between the two middle pixels, at w/2 in those coordinates: 0 (pinned against -0.5 by
  // perception_render_test, and libapriltag's convention by perception_test).
  double principal_point_shift = 0.0;
};

// One sensed frame.
struct CameraFrame {
  core::Image image;                         // RGB, top row first, with the noise added
  core::CameraIntrinsics intrinsics;         // optical convention
  core::Pose X_WC = core::Pose::Identity();  // MuJoCo camera frame (x right, y up, looks along -z)
  perception::MarkerScan scan;  // markers with a known id and their poses, unknown tags
  double render_ms = 0;         // offscreen render and read-back
  double detect_ms = 0;         // gray conversion, detection and pose estimation
};

// Pose of MuJoCo camera `camera_id` in the world from mjData (cam_xpos, cam_xmat); the kinematics
// in `d` must be current (mj_forward or mj_kinematics after the last change of qpos).
core::Pose CameraPose(const mjModel* m, const mjData* d, int camera_id);

// Intrinsics of MuJoCo camera `camera_id` at width x height (square pixels from fovy).
core::CameraIntrinsics MujocoCameraIntrinsics(const mjModel* m, int camera_id, int width,
                                              int height, double principal_point_shift);

class CameraReceptor {
 public:
  // Renders scenario.camera.name at scenario.camera.width x height; the tag sizes come from the
  // scenario's marker sets. `m` must outlive the receptor. Throws core::InputError (naming the
  // scenario file and "camera") when the model has no such camera or the image exceeds the model's
  // offscreen buffer; std::invalid_argument for a bad detector config.
  CameraReceptor(const mjModel* m, const core::Scenario& scenario,
                 const CameraReceptorConfig& config = {});

  // Renders the current state of `d` and detects markers. Deterministic for a given config, state
  // and frame index.
  CameraFrame Sense(const mjData* d);

  const core::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  core::Pose CameraPose(const mjData* d) const { return render::CameraPose(m_, d, camera_id_); }
  const std::string& camera() const { return camera_; }

 private:
  const mjModel* m_;
  std::string camera_;
  int camera_id_ = -1;
  CameraReceptorConfig config_;
  perception::TagSizes sizes_;
  core::CameraIntrinsics intrinsics_;
  std::unique_ptr<SceneRenderer> renderer_;
  perception::TagDetector detector_;
  std::uint64_t frame_ = 0;
};

}  // namespace wg::render
