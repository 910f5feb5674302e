// The Dear ImGui part of a frame: text and labels of a View on the background draw list, and
// the overlay panels as fixed windows. Call between ImGui::NewFrame() and ImGui::Render().
#pragma once

#include "render/overlay.h"
#include "render/view.h"

namespace rockfrac::render::detail {

// Annotations, colour-bar frame, ticks and labels, legend frames and names.
void draw_view_labels(const View& view);

// Run summary, live curve, parameters and the message line, placed by layout (whose
// overlay_panel and message_line must not be empty). Windows have fixed positions and sizes
// (an auto-sized window draws nothing on its first frame; tooling.md section 3).
void draw_overlay(const Overlay& overlay, const FrameLayout& layout);

}  // namespace rockfrac::render::detail
