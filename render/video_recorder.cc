#include "render/video_recorder.h"

#include "core/error.h"

namespace wg::render {
namespace {
const mjModel* RequireCamera(const mjModel* m, const std::string& camera) {
  if (mj_name2id(m, mjOBJ_CAMERA, camera.c_str()) < 0)
    throw core::InputError("--video-camera", "", "the model has no camera named " + camera);
  return m;
}
}  // namespace

VideoRecorder::VideoRecorder(const mjModel* m, const std::string& path, const std::string& camera,
                             int width, int height, double fps, bool shadows)
    : path_(path),
      camera_(camera),
      fps_(fps),
      shadows_(shadows),
      renderer_(RequireCamera(m, camera), width, height),
      writer_(path, width, height, fps) {}

bool VideoRecorder::Record(const mjData* d, double t, const std::string& overlay) {
  if (t + 1e-9 < next_frame_ / fps_) return false;
  RenderOptions ro;
  ro.shadows = shadows_;
  ro.overlay = overlay;
  writer_.Write(renderer_.Render(d, camera_, ro));
  ++next_frame_;
  return true;
}

}  // namespace wg::render
