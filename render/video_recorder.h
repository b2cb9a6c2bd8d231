// A video of a running simulation: renders a model camera at `fps` frames per simulated second
// into an MP4, with a text overlay and, when given the pressures, the tactile pads as an inset.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "render/scene_renderer.h"
#include "render/tactile_inset.h"
#include "render/video_writer.h"

namespace wg::render {

struct VideoStyle {
  bool shadows = false;
  // Contact forces and applied external forces (xfrc_applied) as MuJoCo's arrows
  // (mjVIS_CONTACTFORCE, mjVIS_PERTFORCE), kArrowMetresPerNewton long and kArrowWidth wide.
  bool forces = false;
};

constexpr double kArrowMetresPerNewton = 0.01;  // a 10 N push: 10 cm; a 30 N contact: 30 cm
constexpr double kArrowWidth = 0.008;           // [m]

class VideoRecorder {
 public:
  // Throws core::InputError("--video-camera") when the model has no such camera, and
  // std::runtime_error when no encoder can write `path`. With style.forces it sets the model's
  // visual force map (vis.map.force, vis.scale.forcewidth: drawing only, the physics ignores
  // them) so that arrows have the stated scale.
  VideoRecorder(mjModel* m, const std::string& path, const std::string& camera, int width,
                int height, double fps, VideoStyle style = {});
  // Whether simulated time t has reached the next frame's time.
  bool Due(double t) const { return t + 1e-9 >= next_frame_ / fps_; }
  // Renders a frame when Due(t); returns whether it did. `tactile`: the pads' pressures for the
  // inset, or none.
  bool Record(const mjData* d, double t, const std::string& overlay,
              const TactilePressures* tactile = nullptr);
  void Close() { writer_.Close(); }
  int frames() const { return writer_.frames(); }
  const std::string& path() const { return path_; }
  // The frame written last (empty before the first).
  const core::Image& last_frame() const { return last_frame_; }

 private:
  std::string path_, camera_;
  double fps_;
  VideoStyle style_;
  SceneRenderer renderer_;
  VideoWriter writer_;
  long next_frame_ = 0;
  core::Image last_frame_;
};

}  // namespace wg::render
