// The model's textures uploaded as MuJoCo's mjr_makeContext uploads them, with one difference:
// the mipmaps of 2d textures are made here, on the CPU, instead of by glGenerateMipmap. On
// llvmpipe, glGenerateMipmap blits each level with a fragment shader that LLVM compiles on the
// first call, 0.17-0.31 s of every renderer's start-up (the default scene: a 256 x 256 floor and
// a 120 x 120 texture per tag id); halving them here takes about a millisecond.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <vector>

namespace wg::render {

struct RgbLevel {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width x height RGB, rows packed (no padding)
};

// The next mipmap level of an RGB image, max(1, width / 2) x max(1, height / 2), as a GL_LINEAR
// blit makes it (what Mesa's glGenerateMipmap does): each pixel samples the image bilinearly at
// its centre's place in the image, the edges clamped. For even sizes that is the mean of 2 x 2
// pixels. Values are rounded to the nearest level.
RgbLevel HalveRgb(const std::uint8_t* rgb, int width, int height);

// Levels 1.. of the mipmap chain of a width x height RGB image, down to 1 x 1.
std::vector<RgbLevel> MipmapChain(const std::uint8_t* rgb, int width, int height);

// Fills con->texture, textureType and ntexture for every texture of `m` with the GL state of
// mjr_uploadTexture (repeat, linear magnification, trilinear minification, object-linear
// coordinates). Cube and skybox textures go through mjr_uploadTexture itself. Call with the
// renderer's GL context current, after mjr_makeContext of `m` without its textures (ntex 0).
void UploadTextures(const mjModel* m, mjrContext* con);

}  // namespace wg::render
