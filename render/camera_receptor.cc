#include "render/camera_receptor.h"

#include <chrono>

#include "core/error.h"
#include "perception/image_noise.h"

namespace wg::render {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

core::Pose CameraPose(const mjModel* m, const mjData* d, int camera_id) {
  (void)m;
  core::Pose X_WC = core::Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    X_WC.translation()(r) = d->cam_xpos[3 * camera_id + r];
    // cam_xmat is row-major; its columns are the camera's axes in the world
    for (int c = 0; c < 3; ++c) X_WC.linear()(r, c) = d->cam_xmat[9 * camera_id + 3 * r + c];
  }
  return X_WC;
}

core::CameraIntrinsics MujocoCameraIntrinsics(const mjModel* m, int camera_id, int width,
                                              int height, double principal_point_shift) {
  core::CameraIntrinsics k =
      core::CameraIntrinsics::FromFovy(width, height, m->cam_fovy[camera_id]);
  k.cx += principal_point_shift;
  k.cy += principal_point_shift;
  return k;
}

CameraReceptor::CameraReceptor(const mjModel* m, const core::Scenario& scenario,
                               const CameraReceptorConfig& config)
    : m_(m),
      camera_(scenario.camera.name),
      config_(config),
      sizes_(perception::TagSizesOf(scenario.objects)),
      detector_(config.detector) {
  camera_id_ = mj_name2id(m, mjOBJ_CAMERA, camera_.c_str());
  if (camera_id_ < 0)
    throw core::InputError(scenario.file, "camera.name",
                           "the model has no camera named " + camera_);
  const int w = scenario.camera.width, h = scenario.camera.height;
  if (w <= 0 || h <= 0 || w > m->vis.global.offwidth || h > m->vis.global.offheight)
    throw core::InputError(scenario.file, "camera",
                           "image size " + std::to_string(w) + "x" + std::to_string(h) +
                               " outside the model's offscreen buffer " +
                               std::to_string(m->vis.global.offwidth) + "x" +
                               std::to_string(m->vis.global.offheight));
  intrinsics_ = MujocoCameraIntrinsics(m, camera_id_, w, h, config.principal_point_shift);
  renderer_ = std::make_unique<SceneRenderer>(m, w, h);
}

CameraFrame CameraReceptor::Sense(const mjData* d) {
  CameraFrame frame;
  auto t0 = std::chrono::steady_clock::now();
  frame.image = renderer_->Render(d, camera_);
  frame.render_ms = MsSince(t0);
  perception::AddGaussianNoise(frame.image, config_.noise_sigma, config_.seed + frame_);
  ++frame_;
  frame.intrinsics = intrinsics_;
  frame.X_WC = CameraPose(d);
  t0 = std::chrono::steady_clock::now();
  const auto detections = detector_.Detect(frame.image);
  frame.scan = perception::EstimateMarkerPoses(detections, sizes_, intrinsics_, frame.X_WC);
  frame.detect_ms = MsSince(t0);
  return frame;
}

}  // namespace wg::render
