#include "render/textures.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/gl_context.h"

namespace wg::render {
namespace {

// The GL 1.x functions the upload needs, from OSMesa (render/gl_context.h says why not linked).
struct GlTextureApi {
  decltype(&::glActiveTexture) active_texture;
  decltype(&::glBindTexture) bind_texture;
  decltype(&::glEnable) enable;
  decltype(&::glDisable) disable;
  decltype(&::glGenTextures) gen_textures;
  decltype(&::glPixelStorei) pixel_store;
  decltype(&::glTexGenfv) tex_gen_fv;
  decltype(&::glTexGeni) tex_gen_i;
  decltype(&::glTexImage2D) tex_image_2d;
  decltype(&::glTexParameteri) tex_parameter_i;
};

template <typename F>
F Gl(const char* name) {
  return reinterpret_cast<F>(GlFunction(name));
}

const GlTextureApi& Api() {
  static const GlTextureApi api{Gl<decltype(&::glActiveTexture)>("glActiveTexture"),
                                Gl<decltype(&::glBindTexture)>("glBindTexture"),
                                Gl<decltype(&::glEnable)>("glEnable"),
                                Gl<decltype(&::glDisable)>("glDisable"),
                                Gl<decltype(&::glGenTextures)>("glGenTextures"),
                                Gl<decltype(&::glPixelStorei)>("glPixelStorei"),
                                Gl<decltype(&::glTexGenfv)>("glTexGenfv"),
                                Gl<decltype(&::glTexGeni)>("glTexGeni"),
                                Gl<decltype(&::glTexImage2D)>("glTexImage2D"),
                                Gl<decltype(&::glTexParameteri)>("glTexParameteri")};
  return api;
}

// Where a destination pixel's centre falls in the source, as the lower of the two texels a
// bilinear sample blends and the weight of the upper one (edges clamped).
struct Tap {
  int lo, hi;
  double w;
};

std::vector<Tap> Taps(int source, int destination) {
  std::vector<Tap> taps(static_cast<size_t>(destination));
  const double scale = double(source) / destination;
  for (int i = 0; i < destination; ++i) {
    const double u = (i + 0.5) * scale - 0.5;
    const int lo = int(std::floor(u));
    const double w = u - lo;
    taps[size_t(i)] = {std::clamp(lo, 0, source - 1), std::clamp(lo + 1, 0, source - 1), w};
  }
  return taps;
}

void UploadTexture2D(const GlTextureApi& gl, const mjModel* m, unsigned int texture, int id) {
  const int w = m->tex_width[id], h = m->tex_height[id];
  const std::uint8_t* rgb = m->tex_rgb + m->tex_adr[id];
  gl.active_texture(GL_TEXTURE0);
  gl.enable(GL_TEXTURE_2D);
  gl.bind_texture(GL_TEXTURE_2D, texture);
  gl.tex_parameter_i(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.tex_parameter_i(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  gl.tex_parameter_i(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.tex_parameter_i(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl.tex_gen_i(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  gl.tex_gen_i(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  const float plane_s[4] = {1, 0, 0, 0}, plane_t[4] = {0, 1, 0, 0};
  gl.tex_gen_fv(GL_S, GL_OBJECT_PLANE, plane_s);
  gl.tex_gen_fv(GL_T, GL_OBJECT_PLANE, plane_t);
  gl.pixel_store(GL_UNPACK_ALIGNMENT, 1);  // levels of odd width have unpadded rows
  gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  const std::vector<RgbLevel> levels = MipmapChain(rgb, w, h);
  for (size_t i = 0; i < levels.size(); ++i)
    gl.tex_image_2d(GL_TEXTURE_2D, GLint(i + 1), GL_RGB, levels[i].width, levels[i].height, 0,
                    GL_RGB, GL_UNSIGNED_BYTE, levels[i].rgb.data());
  gl.disable(GL_TEXTURE_2D);
}

}  // namespace

RgbLevel HalveRgb(const std::uint8_t* rgb, int width, int height) {
  if (width < 1 || height < 1) throw std::invalid_argument("HalveRgb: empty image");
  RgbLevel out;
  out.width = std::max(1, width / 2);
  out.height = std::max(1, height / 2);
  out.rgb.resize(size_t(out.width) * out.height * 3);
  const std::vector<Tap> xs = Taps(width, out.width), ys = Taps(height, out.height);
  auto at = [&](int x, int y, int c) { return double(rgb[(size_t(y) * width + x) * 3 + c]); };
  for (int y = 0; y < out.height; ++y) {
    const Tap& ty = ys[size_t(y)];
    for (int x = 0; x < out.width; ++x) {
      const Tap& tx = xs[size_t(x)];
      for (int c = 0; c < 3; ++c) {
        const double top = at(tx.lo, ty.lo, c) * (1 - tx.w) + at(tx.hi, ty.lo, c) * tx.w;
        const double bottom = at(tx.lo, ty.hi, c) * (1 - tx.w) + at(tx.hi, ty.hi, c) * tx.w;
        const double v = top * (1 - ty.w) + bottom * ty.w;
        out.rgb[(size_t(y) * out.width + x) * 3 + c] = std::uint8_t(std::lround(v));
      }
    }
  }
  return out;
}

std::vector<RgbLevel> MipmapChain(const std::uint8_t* rgb, int width, int height) {
  std::vector<RgbLevel> levels;
  while (width > 1 || height > 1) {
    levels.push_back(HalveRgb(levels.empty() ? rgb : levels.back().rgb.data(), width, height));
    width = levels.back().width;
    height = levels.back().height;
  }
  return levels;
}

void UploadTextures(const mjModel* m, mjrContext* con) {
  if (m->ntex > mjMAXTEXTURE)
    throw std::runtime_error("the model has " + std::to_string(m->ntex) +
                             " textures, more than MuJoCo's " + std::to_string(mjMAXTEXTURE));
  con->ntexture = m->ntex;
  if (m->ntex == 0) return;
  const GlTextureApi& gl = Api();
  gl.gen_textures(m->ntex, con->texture);
  for (int i = 0; i < m->ntex; ++i) {
    con->textureType[i] = m->tex_type[i];
    if (m->tex_type[i] == mjTEXTURE_2D)
      UploadTexture2D(gl, m, con->texture[i], i);
    else
      mjr_uploadTexture(m, con, i);
  }
}

}  // namespace wg::render
