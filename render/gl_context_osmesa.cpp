// GlContext on OSMesa (Mesa 22.3 llvmpipe on Debian 12; tooling.md section 2).
#include "render/gl.h"
// gl.h first: GL/osmesa.h includes GL/gl.h, which must see GL_GLEXT_PROTOTYPES.
#include <GL/osmesa.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl_context.h"

namespace rockfrac::render {
namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(int width, int height)
      : width_(width), height_(height),
        buffer_(static_cast<std::size_t>(width) * height * 4, 0) {
    // 3.3 core gives the highest core version Mesa has (4.5); 4.6 would fail.
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                              OSMESA_DEPTH_BITS, 24,
                              OSMESA_STENCIL_BITS, 8,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error("OSMesaCreateContextAttribs failed (OpenGL 3.3 core requested)");
    }
    make_current();
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width_) + " x " +
                               std::to_string(height_) + " buffer");
    }
  }
  int width() const override { return width_; }
  int height() const override { return height_; }

 private:
  int width_, height_;
  std::vector<std::uint8_t> buffer_;  // the colour buffer, RGBA8, rows bottom-up
  OSMesaContext context_ = nullptr;
};

std::string gl_string(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text != nullptr ? text : "(null)";
}

}  // namespace

std::unique_ptr<GlContext> create_offscreen_context(int width, int height) {
  if (width <= 0 || height <= 0) {
    throw std::runtime_error("create_offscreen_context: bad size " + std::to_string(width) +
                             " x " + std::to_string(height));
  }
  return std::make_unique<OsmesaContext>(width, height);
}

GlInfo current_gl_info() {
  return {gl_string(GL_RENDERER), gl_string(GL_VERSION), gl_string(GL_VENDOR)};
}

}  // namespace rockfrac::render
