// A video of a running simulation: renders a model camera at `fps` frames per simulated second
// into an MP4, with a text overlay.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "render/scene_renderer.h"
#include "render/video_writer.h"

namespace wg::render {

class VideoRecorder {
 public:
  // Throws core::InputError("--video-camera") when the model has no such camera, and
  // std::runtime_error when no encoder can write `path`.
  VideoRecorder(const mjModel* m, const std::string& path, const std::string& camera, int width,
                int height, double fps, bool shadows = false);
  // Renders a frame when simulated time t has reached the next frame's time; returns whether it
  // did.
  bool Record(const mjData* d, double t, const std::string& overlay);
  void Close() { writer_.Close(); }
  int frames() const { return writer_.frames(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_, camera_;
  double fps_;
  bool shadows_;
  SceneRenderer renderer_;
  VideoWriter writer_;
  long next_frame_ = 0;
};

}  // namespace wg::render
