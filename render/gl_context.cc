#include "render/gl_context.h"

#include <GL/osmesa.h>

#include <stdexcept>

namespace wg::render {

struct GlContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
  int width = 0, height = 0;
};

GlContext::GlContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesa: cannot create an offscreen GL context");
  impl_->width = width;
  impl_->height = height;
  impl_->buffer.resize(size_t(width) * height * 4);
  MakeCurrent();
}

GlContext::~GlContext() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void GlContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width,
                         impl_->height))
    throw std::runtime_error("OSMesa: cannot make the GL context current");
}

}  // namespace wg::render
