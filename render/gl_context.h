// An offscreen OpenGL context (OSMesa, software rendering: no GPU or display needed).
// One object per thread that renders; it is made current on construction.
#pragma once

#include <memory>
#include <vector>

namespace wg::render {

// A GL entry point (e.g. "glTexImage2D") from OSMesa, which this module opens at run time instead
// of linking. Throws std::runtime_error when OSMesa has no such function.
void* GlFunction(const char* name);

// Opens OSMesa (and libLLVM under it, ~35 ms of loading and relocations) now, so that a caller
// can do it on another thread while it prepares what it will render; the first GlContext then
// finds it open. Never throws: a library that cannot be opened is reported by the first GlContext.
void PreloadGl() noexcept;

class GlContext {
 public:
  // Creates an RGBA context with a depth buffer and a backing buffer of width x height.
  // Throws std::runtime_error when OSMesa cannot create or bind it.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  void MakeCurrent();
  // Waits for the context's rendering to the window framebuffer to end and returns that
  // framebuffer: width x height RGBA pixels, top row first (OSMesa copies it into its backing
  // buffer on glFinish). Valid until the next draw.
  const unsigned char* Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wg::render
