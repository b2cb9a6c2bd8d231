#include "render/scene_renderer.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "render/textures.h"

namespace wg::render {

SceneRenderer::SceneRenderer(const mjModel* m, int width, int height, Mipmaps mipmaps)
    : m_(m), width_(width), height_(height), gl_(width, height) {
  if (width > m->vis.global.offwidth || height > m->vis.global.offheight)
    throw std::runtime_error(
        "image larger than the model's offscreen buffer (visual/global offwidth)");
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_defaultOption(&option_);
  mjv_defaultPerturb(&perturb_);
  mjv_makeScene(m, &scene_, 4000);
  if (mipmaps == Mipmaps::kGl) {
    mjr_makeContext(m, &context_, mjFONTSCALE_150);
  } else {
    // the textures are uploaded apart, their mipmaps made on the CPU (render/textures.h says why)
    mjModel without_textures = *m;
    without_textures.ntex = 0;
    // and with MuJoCo's offscreen framebuffer of the image's size: this renderer draws into
    // OSMesa's window buffer (below), and the model's 1280 x 960 cost mjr_makeContext ~8 ms
    without_textures.vis.global.offwidth = width;
    without_textures.vis.global.offheight = height;
    mjr_makeContext(&without_textures, &context_, mjFONTSCALE_150);
    UploadTextures(m, &context_);
  }
  // MuJoCo's offscreen framebuffer is the model's offwidth x offheight (1280 x 960 in the
  // workcell), and llvmpipe clears and bins all of it every frame; OSMesa's own buffer, the GL
  // window, is the image's size (default 640 x 480 camera, single-threaded llvmpipe: 9.7-11.6 ->
  // 8.5-9.9 ms a frame, four interleaved rounds).
  mjr_setBuffer(mjFB_WINDOW, &context_);
  if (context_.currentBuffer != mjFB_WINDOW)
    throw std::runtime_error("OSMesa's framebuffer unavailable as MuJoCo's window");
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

core::CameraIntrinsics SceneRenderer::Intrinsics(const std::string& camera) const {
  const int id = mj_name2id(m_, mjOBJ_CAMERA, camera.c_str());
  if (id < 0) throw std::runtime_error("model has no camera named " + camera);
  return core::CameraIntrinsics::FromFovy(width_, height_, m_->cam_fovy[id]);
}

namespace {

// MuJoCo draws the opaque geoms in the scene's order, the model's. The floor, listed first, would
// have every one of its textured fragments shaded and then painted over by the table and the
// robot; drawn after them, the depth test drops the covered fragments before they are shaded
// (llvmpipe, default 640 x 480 camera: 8.2 -> 5.3 ms). The picture stays the same, bit for bit
// on the shipped cameras: opaque geoms under a depth test do not depend on their order, except
// where two surfaces share a depth. (A full front-to-back sort was no faster and changed pixels
// where surfaces meet.)
void DrawPlanesLast(mjvScene& scene) {
  std::stable_partition(scene.geoms, scene.geoms + scene.ngeom,
                        [](const mjvGeom& g) { return g.type != mjGEOM_PLANE; });
}

}  // namespace

core::Image SceneRenderer::Render(const mjData* d, const std::string& camera,
                                  const RenderOptions& options) {
  const int id = mj_name2id(m_, mjOBJ_CAMERA, camera.c_str());
  if (id < 0) throw std::runtime_error("model has no camera named " + camera);
  gl_.MakeCurrent();
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = id;
  option_.sitegroup[4] = options.show_sites ? 1 : 0;
  for (int g = 0; g < 4; ++g) option_.sitegroup[g] = options.show_sites ? 1 : 0;
  option_.flags[mjVIS_CONTACTFORCE] = options.contact_forces ? 1 : 0;
  option_.flags[mjVIS_PERTFORCE] = options.applied_forces ? 1 : 0;
  mjv_updateScene(m_, const_cast<mjData*>(d), &option_, &perturb_, &cam, mjCAT_ALL, &scene_);
  DrawPlanesLast(scene_);
  scene_.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  if (!options.overlay.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, options.overlay.c_str(), nullptr,
                &context_);
  // The window's RGBA pixels as they are, instead of glReadPixels into RGB: Mesa's
  // per-pixel RGBA -> RGB repacking was a fifth of the main thread's time per frame.
  const cv::Mat rgba(height_, width_, CV_8UC4, const_cast<unsigned char*>(gl_.Finish()));
  core::Image image(width_, height_, 3);
  cv::Mat rgb(height_, width_, CV_8UC3, image.data.data());
  cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
  return image;
}

}  // namespace wg::render
