// An offscreen OpenGL 3.3+ core context with its own framebuffer. The OSMesa implementation
// (gl_context_osmesa.cpp) is the only file that includes GL/osmesa.h, so an EGL surfaceless
// one (tooling.md section 2) can replace it without touching the renderer.
#pragma once

#include <memory>
#include <string>

namespace rockfrac::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on this thread with its width x height RGBA8 colour buffer
  // (and a 24-bit depth buffer) bound as the draw and read framebuffer.
  virtual void make_current() = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
};

// Throws std::runtime_error when no context can be created. Thread count of llvmpipe is read
// from LP_NUM_THREADS when the first context of the process is created.
std::unique_ptr<GlContext> create_offscreen_context(int width, int height);

// GL_RENDERER, GL_VERSION and GL_VENDOR of the current context.
struct GlInfo {
  std::string renderer, version, vendor;
};
GlInfo current_gl_info();

}  // namespace rockfrac::render
