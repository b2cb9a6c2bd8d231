#include "render/gl_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace wg::render {
namespace {

// libOSMesa is opened on the first context, not linked: it pulls in libLLVM (llvmpipe), about
// 40 MiB of pages and tens of milliseconds of relocations that every command would pay at
// start-up, rendering or not. RTLD_GLOBAL: MuJoCo's GL loader finds the gl* functions (and
// OSMesaGetProcAddress) in the process, as it did when OSMesa was linked.
constexpr const char* kOsmesaLibrary = "libOSMesa.so.8";

struct Osmesa {
  void* library = nullptr;
  decltype(&::OSMesaCreateContextExt) create_context_ext = nullptr;
  decltype(&::OSMesaMakeCurrent) make_current = nullptr;
  decltype(&::OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&::OSMesaPixelStore) pixel_store = nullptr;
  decltype(&::glFinish) finish = nullptr;
};

template <typename F>
void Bind(void* library, const char* name, F* f) {
  *f = reinterpret_cast<F>(::dlsym(library, name));
  if (!*f) throw std::runtime_error(std::string("OSMesa: ") + kOsmesaLibrary + " has no " + name);
}

// Opened once per process (thread-safe static) and never closed: MuJoCo keeps its pointers.
const Osmesa& LoadOsmesa() {
  static const Osmesa osmesa = [] {
    void* library = ::dlopen(kOsmesaLibrary, RTLD_NOW | RTLD_GLOBAL);
    if (!library)
      throw std::runtime_error(std::string("OSMesa: cannot load ") + kOsmesaLibrary + " (" +
                               ::dlerror() + "); install Debian's libosmesa6 (scripts/setup.sh)");
    Osmesa o;
    o.library = library;
    Bind(library, "OSMesaCreateContextExt", &o.create_context_ext);
    Bind(library, "OSMesaMakeCurrent", &o.make_current);
    Bind(library, "OSMesaDestroyContext", &o.destroy_context);
    Bind(library, "OSMesaPixelStore", &o.pixel_store);
    Bind(library, "glFinish", &o.finish);
    return o;
  }();
  return osmesa;
}

}  // namespace

void PreloadGl() noexcept {
  try {
    LoadOsmesa();
  } catch (...) {
    // a throwing initialiser leaves LoadOsmesa's static unset: the first context tries again
  }
}

void* GlFunction(const char* name) {
  void* f = nullptr;
  Bind(LoadOsmesa().library, name, &f);
  return f;
}

struct GlContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
  int width = 0, height = 0;
};

GlContext::GlContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  impl_->ctx = LoadOsmesa().create_context_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesa: cannot create an offscreen GL context");
  impl_->width = width;
  impl_->height = height;
  impl_->buffer.resize(size_t(width) * height * 4);
  MakeCurrent();
  // the backing buffer's rows top first, as core::Image's (OSMesa flips them as it copies)
  LoadOsmesa().pixel_store(OSMESA_Y_UP, 0);
}

GlContext::~GlContext() {
  if (impl_->ctx) LoadOsmesa().destroy_context(impl_->ctx);
}

void GlContext::MakeCurrent() {
  if (!LoadOsmesa().make_current(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width,
                                 impl_->height))
    throw std::runtime_error("OSMesa: cannot make the GL context current");
}

const unsigned char* GlContext::Finish() {
  LoadOsmesa().finish();
  return impl_->buffer.data();
}

}  // namespace wg::render
