// CPU splatting of a View into a per-pixel field texture that shaders/field.frag colours.
//
// Why on the CPU: llvmpipe's cost is per primitive (tooling.md section 2: 10k GL_POINTS about
// 15 ms at 1080p), whereas splatting 12k particles of a few pixels each costs well under a
// millisecond; docs/performance.md "## Rendering" has the measurement at 12,281 particles.
// It also fixes the coverage rule exactly: where splats overlap, the particle whose centre is
// nearest the pixel centre wins (ties: the lower index), so frames do not depend on draw order.
#pragma once

#include <array>
#include <vector>

#include "render/colormap.h"
#include "render/view.h"

namespace rockfrac::render {

// What a texel holds (its second component); the first is the scalar value or a palette slot.
inline constexpr float kTexelBackground = 0.0f;
inline constexpr float kTexelMapped = 1.0f;   // value -> colour map over [lo, hi]
inline constexpr float kTexelPalette = 2.0f;  // value = palette slot

// Palette slots: the categories first, then fixed slots for the other colours of the field.
inline constexpr int kMaxCategories = 48;
inline constexpr int kInvalidSlot = 48;
inline constexpr int kBackgroundSlot = 49;
inline constexpr int kPaletteSlots = 64;

// The one colour texture the field shader reads: the 256-entry colour table, then the
// palette slots (so palette slot s is texel kColorTableSize + s).
inline constexpr int kColourTexels = kColorTableSize + kPaletteSlots;
using ColourTexture = std::array<Rgb8, kColourTexels>;

struct FieldBuffer {
  int width = 0, height = 0;
  std::vector<float> texels;     // (value, kind) per pixel, rows bottom-up (the GL order)
  std::vector<float> nearest;    // squared distance to the winning centre [pixels^2]
  std::vector<PixelRect> shaded; // where the field shader must run (top-down rectangles)

  void reset(int frame_width, int frame_height);
  float value(int column, int row_from_top) const;
  float kind(int column, int row_from_top) const;
};

// Fills the buffer (already reset to the frame size) with the particles and, for a scalar
// view, the colour-bar strip; lists their bounding rectangles in buffer.shaded.
void splat_view(const View& view, FieldBuffer& buffer);

// Flat-colour rectangles drawn over the field, in order: the platens (clipped to the plot
// area) and the legend swatches of a category view.
struct FlatRect {
  PixelRect rect;
  Rgb8 color;
};
std::vector<FlatRect> flat_rects(const View& view);

// The colour texture of view: its colour table (custom_table when given), then its
// categories, invalid and background colours.
ColourTexture colour_texture(const View& view);

}  // namespace rockfrac::render
