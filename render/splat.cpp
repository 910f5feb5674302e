#include "render/splat.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rockfrac::render {
namespace {

// Splats reach past their nominal edge by kReachFraction of their half-width plus kEdgeSlack
// pixels, so that a gap between two neighbours shows only where they moved apart by more than
// 2 kReachFraction of the splat's half-width: 2 % of dx on the square lattice, four times
// granite's strain at failure (~5e-3), so only opened cracks show. With kEdgeSlack alone the
// dx/2 squares tiled the square lattice so exactly that any motion of one column against the
// next, even the Poisson expansion of a block at strain 2.5e-5 (1e-4 pixels), left white pixels
// wherever a shared edge sat on a pixel centre: white dashes that looked like particles leaving
// their sites (docs/rendering.md, docs/discretisation.md). kEdgeSlack [pixels] keeps an edge
// that falls exactly on a pixel centre from leaving that pixel empty through rounding. The
// nearest-centre rule settles the overlap, so only pixels within the reach of an edge change.
constexpr double kReachFraction = 0.02;
constexpr double kEdgeSlack = 1e-6;

struct Span {
  int first = 0, last = -1;  // inclusive; empty when last < first
};

// Pixels whose centre (i + 0.5) lies within [centre - reach, centre + reach], clipped.
Span covered(double centre, double reach, int clip_first, int clip_last) {
  const double lo = centre - reach - 0.5;
  const double hi = centre + reach - 0.5;
  return {std::max(clip_first, static_cast<int>(std::ceil(lo))),
          std::min(clip_last, static_cast<int>(std::floor(hi)))};
}

// The bounding box of inclusive pixel ranges.
class Box {
 public:
  void add(const Span& columns, const Span& rows) {
    if (columns.last < columns.first || rows.last < rows.first) return;
    c0_ = std::min(c0_, columns.first);
    c1_ = std::max(c1_, columns.last);
    r0_ = std::min(r0_, rows.first);
    r1_ = std::max(r1_, rows.last);
  }
  bool empty() const { return c1_ < c0_; }
  PixelRect rect() const { return {c0_, r0_, c1_ - c0_ + 1, r1_ - r0_ + 1}; }

 private:
  int c0_ = std::numeric_limits<int>::max(), c1_ = std::numeric_limits<int>::min();
  int r0_ = std::numeric_limits<int>::max(), r1_ = std::numeric_limits<int>::min();
};

std::size_t texel_index(const FieldBuffer& b, int column, int row_from_top) {
  return static_cast<std::size_t>(b.height - 1 - row_from_top) * b.width + column;
}

// (value, kind) of particle i: its scalar, its category slot, or the invalid slot.
std::pair<float, float> particle_texel(const View& view, std::size_t i) {
  const auto invalid = std::pair{static_cast<float>(kInvalidSlot), kTexelPalette};
  if (view.kind == FieldKind::scalar) {
    const double v = view.scalar.values[i];
    return std::isfinite(v) ? std::pair{static_cast<float>(v), kTexelMapped} : invalid;
  }
  const int c = view.category.categories[i];
  const bool known = c >= 0 && static_cast<std::size_t>(c) < view.category.palette.size();
  return known ? std::pair{static_cast<float>(c), kTexelPalette} : invalid;
}

// Each pixel takes the particle whose centre is nearest (strict <: ties keep the lower index).
void splat_particles(const View& view, FieldBuffer& b) {
  const PixelRect& plot = view.plot_area;
  const double half = view.splat_radius / view.camera.metres_per_pixel;
  const double reach = half * (1.0 + kReachFraction) + kEdgeSlack;  // [pixels]
  const double reach2 = reach * reach;
  Box box;
  for (std::size_t i = 0; i < view.x.size(); ++i) {
    const PixelPoint p = world_to_pixel(view.camera, plot, view.x[i], view.y[i]);
    const Span columns = covered(p.column, reach, plot.x, plot.x + plot.width - 1);
    const Span rows = covered(p.row, reach, plot.y, plot.y + plot.height - 1);
    box.add(columns, rows);
    const auto [value, kind] = particle_texel(view, i);
    for (int row = rows.first; row <= rows.last; ++row) {
      const double dy = row + 0.5 - p.row;
      for (int column = columns.first; column <= columns.last; ++column) {
        const double dx = column + 0.5 - p.column;
        const double d2 = dx * dx + dy * dy;
        if (view.shape == SplatShape::disc && d2 > reach2) continue;
        const std::size_t t = texel_index(b, column, row);
        if (static_cast<float>(d2) < b.nearest[t]) {
          b.nearest[t] = static_cast<float>(d2);
          b.texels[2 * t] = value;
          b.texels[2 * t + 1] = kind;
        }
      }
    }
  }
  if (!box.empty()) b.shaded.push_back(box.rect());
}

// The strip's value increases upwards: row centre r + 0.5 maps linearly from hi to lo.
void splat_color_bar(const View& view, FieldBuffer& b) {
  if (!view.color_bar.shown || view.kind != FieldKind::scalar) return;
  const PixelRect strip = color_bar_strip(view.color_bar.area);
  const double lo = view.scalar.lo, hi = view.scalar.hi;
  for (int r = 0; r < strip.height; ++r) {
    const auto value = static_cast<float>(hi - (hi - lo) * (r + 0.5) / strip.height);
    for (int c = strip.x; c < strip.x + strip.width; ++c) {
      const std::size_t t = texel_index(b, c, strip.y + r);
      b.texels[2 * t] = value;
      b.texels[2 * t + 1] = kTexelMapped;
    }
  }
  if (strip.width > 0 && strip.height > 0) b.shaded.push_back(strip);
}

// The pixels whose centres lie in the world rectangle [x0, x1] x [y0, y1], clipped to the plot.
PixelRect world_rect_pixels(const View& view, double x0, double x1, double y0, double y1) {
  const PixelRect& plot = view.plot_area;
  const PixelPoint a = world_to_pixel(view.camera, plot, x0, y1);  // top-left
  const PixelPoint b = world_to_pixel(view.camera, plot, x1, y0);  // bottom-right
  const double half_columns = 0.5 * (b.column - a.column) + kEdgeSlack;
  const double half_rows = 0.5 * (b.row - a.row) + kEdgeSlack;
  const Span columns =
      covered(0.5 * (a.column + b.column), half_columns, plot.x, plot.x + plot.width - 1);
  const Span rows = covered(0.5 * (a.row + b.row), half_rows, plot.y, plot.y + plot.height - 1);
  return {columns.first, rows.first, std::max(0, columns.last - columns.first + 1),
          std::max(0, rows.last - rows.first + 1)};
}

}  // namespace

void FieldBuffer::reset(int frame_width, int frame_height) {
  width = frame_width;
  height = frame_height;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  texels.assign(2 * pixels, 0.0f);
  nearest.assign(pixels, std::numeric_limits<float>::infinity());
  shaded.clear();
}

float FieldBuffer::value(int column, int row_from_top) const {
  return texels[2 * texel_index(*this, column, row_from_top)];
}

float FieldBuffer::kind(int column, int row_from_top) const {
  return texels[2 * texel_index(*this, column, row_from_top) + 1];
}

void splat_view(const View& view, FieldBuffer& buffer) {
  splat_particles(view, buffer);
  splat_color_bar(view, buffer);
}

std::vector<FlatRect> flat_rects(const View& view) {
  std::vector<FlatRect> rects;
  const Platens& p = view.platens;
  if (p.shown) {
    double x0 = p.x_min, x1 = p.x_max;
    if (!(x0 < x1)) {  // the full plot width
      const double half_width = 0.5 * view.plot_area.width * view.camera.metres_per_pixel;
      x0 = view.camera.centre_x - half_width;
      x1 = view.camera.centre_x + half_width;
    }
    rects.push_back({world_rect_pixels(view, x0, x1, p.top_y, p.top_y + p.thickness), p.color});
    rects.push_back(
        {world_rect_pixels(view, x0, x1, p.bottom_y - p.thickness, p.bottom_y), p.color});
  }
  if (view.color_bar.shown && view.kind == FieldKind::category) {
    for (std::size_t i = 0; i < view.category.palette.size(); ++i) {
      rects.push_back({legend_swatch(view.color_bar.area, static_cast<int>(i)),
                       view.category.palette[i].color});
    }
  }
  return rects;
}

ColourTexture colour_texture(const View& view) {
  ColourTexture texture{};
  const bool custom = view.scalar.custom_table.size() == kColorTableSize;
  const ColorTable& table = colormap_table(view.scalar.colormap);
  for (int i = 0; i < kColorTableSize; ++i) {
    const auto k = static_cast<std::size_t>(i);
    texture[k] = custom ? view.scalar.custom_table[k] : table[k];
  }
  for (std::size_t i = 0; i < view.category.palette.size() && i < kMaxCategories; ++i) {
    texture[kColorTableSize + i] = view.category.palette[i].color;
  }
  texture[kColorTableSize + kInvalidSlot] = view.invalid_color;
  texture[kColorTableSize + kBackgroundSlot] = view.background;
  return texture;
}

}  // namespace rockfrac::render
