// Renders a named camera of a MuJoCo model offscreen into a core::Image (RGB, top row first).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "core/camera.h"
#include "core/image.h"
#include "render/gl_context.h"

namespace wg::render {

struct RenderOptions {
  bool shadows = false;
  bool show_sites = false;
  // MuJoCo's arrows for contact forces and for applied external forces (xfrc_applied), scaled by
  // the model's vis.map.force and vis.scale.forcewidth
  bool contact_forces = false, applied_forces = false;
  std::string overlay;  // text drawn at the top left (behaviour, time), empty for none
};

// Where the textures' mipmaps are made: on the CPU (render/textures.h; 0.2 s less start-up on
// llvmpipe) or by MuJoCo's own upload with glGenerateMipmap, to compare the pictures.
enum class Mipmaps { kCpu, kGl };

class SceneRenderer {
 public:
  // `m` must outlive the renderer; width/height at most the model's offscreen buffer
  // (<visual><global offwidth/offheight>). Throws std::runtime_error otherwise.
  SceneRenderer(const mjModel* m, int width, int height, Mipmaps mipmaps = Mipmaps::kCpu);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Renders camera `camera` (a name in the model; throws std::runtime_error when unknown).
  core::Image Render(const mjData* d, const std::string& camera, const RenderOptions& options = {});
  // Intrinsics of a model camera at this renderer's image size (fovy, centred principal point).
  core::CameraIntrinsics Intrinsics(const std::string& camera) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  const mjModel* m_;
  int width_, height_;
  GlContext gl_;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvPerturb perturb_;
};

}  // namespace wg::render
