// Renders a View (and optionally an Overlay) into an RGB image with offscreen OpenGL.
//
// A frame is: CPU splat of the particles into a field texture (render/splat.h); a clear to
// the background and shaders/field.frag, scissored to the specimen and the colour-bar strip,
// which colour-maps it; platens and legend swatches as scissored clears; then Dear ImGui
// (text, colour-bar labels, legend, overlay panels) in the same framebuffer; glReadPixels.
#pragma once

#include <memory>

#include "render/gl_context.h"
#include "render/image.h"
#include "render/overlay.h"
#include "render/view.h"

namespace rockfrac::render {

// Wall time of the stages of the last render() [s].
struct RenderTimings {
  double splat = 0, upload = 0, field_pass = 0, imgui = 0, readback = 0, total = 0;
};

class Renderer {
 public:
  // Creates its own offscreen context and Dear ImGui context (fixed style, built-in font,
  // no imgui.ini, DeltaTime 1/30 s), so two renderers can live in one process.
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Throws std::invalid_argument when the view is inconsistent (validate_view). The overlay
  // panels take the overlay_panel and message_line of frame_layout(width, height, true), so
  // a view drawn with an overlay should use that layout's plot_area and color_bar.
  Image render(const View& view, const Overlay* overlay = nullptr);

  int width() const;
  int height() const;
  const GlInfo& gl_info() const;
  const RenderTimings& last_timings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rockfrac::render
