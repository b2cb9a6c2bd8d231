#include "render/video_recorder.h"

#include "core/error.h"

namespace wg::render {
namespace {
mjModel* RequireCamera(mjModel* m, const std::string& camera) {
  if (mj_name2id(m, mjOBJ_CAMERA, camera.c_str()) < 0)
    throw core::InputError("--video-camera", "", "the model has no camera named " + camera);
  return m;
}

// MuJoCo draws a force f as an arrow f * vis.map.force / stat.meanmass long and
// vis.scale.forcewidth * stat.meansize wide (contact forces and xfrc_applied alike).
mjModel* ScaleForceArrows(mjModel* m) {
  if (m->stat.meanmass > 0) m->vis.map.force = float(kArrowMetresPerNewton * m->stat.meanmass);
  if (m->stat.meansize > 0) m->vis.scale.forcewidth = float(kArrowWidth / m->stat.meansize);
  return m;
}
}  // namespace

VideoRecorder::VideoRecorder(mjModel* m, const std::string& path, const std::string& camera,
                             int width, int height, double fps, VideoStyle style)
    : path_(path),
      camera_(camera),
      fps_(fps),
      style_(style),
      renderer_(
          style.forces ? ScaleForceArrows(RequireCamera(m, camera)) : RequireCamera(m, camera),
          width, height),
      writer_(path, width, height, fps) {}

bool VideoRecorder::Record(const mjData* d, double t, const std::string& overlay,
                           const TactilePressures* tactile) {
  if (!Due(t)) return false;
  RenderOptions ro;
  ro.shadows = style_.shadows;
  ro.contact_forces = ro.applied_forces = style_.forces;
  ro.overlay = overlay;
  last_frame_ = renderer_.Render(d, camera_, ro);
  if (tactile) DrawTactileInset(last_frame_, *tactile);
  writer_.Write(last_frame_);
  ++next_frame_;
  return true;
}

}  // namespace wg::render
