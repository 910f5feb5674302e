#include "render/view.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/splat.h"

namespace rockfrac::render {
namespace {

constexpr int kGap = 8;  // spacing between layout boxes [pixels]

bool inside_frame(const PixelRect& r, int width, int height) {
  return r.x >= 0 && r.y >= 0 && r.width >= 0 && r.height >= 0 && r.x + r.width <= width &&
         r.y + r.height <= height;
}

void require(bool condition, const std::string& what) {
  if (!condition) throw std::invalid_argument("render::View: " + what);
}

}  // namespace

FrameLayout frame_layout(int width, int height, bool with_overlay) {
  FrameLayout layout;
  const int bar_width = std::clamp(width / 8, 90, 160);
  int left = 0;
  int bottom = height;
  if (with_overlay) {
    const int panel_width = std::clamp(width / 4, 220, 360);
    const int message_height = 24;
    layout.message_line = {0, height - message_height, width, message_height};
    layout.overlay_panel = {0, 0, panel_width, height - message_height};
    left = panel_width;
    bottom = height - message_height;
  }
  layout.color_bar = {width - bar_width, kGap, bar_width - kGap, bottom - 2 * kGap};
  layout.plot_area = {left + kGap, kGap, width - bar_width - left - 2 * kGap, bottom - 2 * kGap};
  return layout;
}

Camera fit_camera(double x_min, double x_max, double y_min, double y_max, double margin_fraction,
                  const PixelRect& plot_area) {
  const double margin = margin_fraction * std::max(x_max - x_min, y_max - y_min);
  const double span_x = x_max - x_min + 2 * margin;
  const double span_y = y_max - y_min + 2 * margin;
  Camera camera;
  camera.centre_x = 0.5 * (x_min + x_max);
  camera.centre_y = 0.5 * (y_min + y_max);
  camera.metres_per_pixel = std::max(span_x / std::max(plot_area.width, 1),
                                     span_y / std::max(plot_area.height, 1));
  if (!(camera.metres_per_pixel > 0.0)) camera.metres_per_pixel = 1e-4;
  return camera;
}

Camera fit_camera_to_particles(const std::vector<double>& x, const std::vector<double>& y,
                               double radius, double margin_fraction, const PixelRect& plot_area) {
  if (x.empty()) return fit_camera(0, 0, 0, 0, margin_fraction, plot_area);
  const auto [x_lo, x_hi] = std::minmax_element(x.begin(), x.end());
  const auto [y_lo, y_hi] = std::minmax_element(y.begin(), y.end());
  return fit_camera(*x_lo - radius, *x_hi + radius, *y_lo - radius, *y_hi + radius,
                    margin_fraction, plot_area);
}

PixelPoint world_to_pixel(const Camera& camera, const PixelRect& plot_area, double x, double y) {
  return {plot_area.x + 0.5 * plot_area.width + (x - camera.centre_x) / camera.metres_per_pixel,
          plot_area.y + 0.5 * plot_area.height - (y - camera.centre_y) / camera.metres_per_pixel};
}

PixelRect color_bar_strip(const PixelRect& area) {
  // room above for the label and below for the last tick label
  const int top = area.y + 28;
  const int height = std::max(0, area.height * 7 / 10 - 28);
  return {area.x + 6, top, std::min(18, std::max(0, area.width - 12)), height};
}

PixelRect legend_swatch(const PixelRect& area, int row) {
  return {area.x + 6, area.y + 28 + row * 22, 14, 14};
}

void validate_view(const View& view, int frame_width, int frame_height) {
  const std::size_t n = view.x.size();
  require(view.y.size() == n, "x has " + std::to_string(n) + " entries but y has " +
                                  std::to_string(view.y.size()));
  require(view.splat_radius > 0.0 || n == 0, "splat_radius must be positive");
  require(view.camera.metres_per_pixel > 0.0, "camera.metres_per_pixel must be positive");
  require(inside_frame(view.plot_area, frame_width, frame_height),
          "plot_area lies outside the frame");
  require(!view.color_bar.shown || inside_frame(view.color_bar.area, frame_width, frame_height),
          "color_bar.area lies outside the frame");
  if (view.kind == FieldKind::scalar) {
    require(view.scalar.values.size() == n,
            "scalar.values has " + std::to_string(view.scalar.values.size()) +
                " entries for " + std::to_string(n) + " particles");
    require(view.scalar.hi > view.scalar.lo, "scalar range needs hi > lo");
    require(view.scalar.custom_table.empty() || view.scalar.custom_table.size() == 256,
            "scalar.custom_table needs 256 entries");
  } else {
    require(view.category.categories.size() == n,
            "category.categories has " + std::to_string(view.category.categories.size()) +
                " entries for " + std::to_string(n) + " particles");
    require(view.category.palette.size() <= static_cast<std::size_t>(kMaxCategories),
            "category.palette has more than " + std::to_string(kMaxCategories) + " entries");
  }
}

}  // namespace rockfrac::render
