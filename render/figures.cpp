#include "render/figures.h"

#include <algorithm>
#include <cmath>

#include "render/png_io.h"
#include "render/renderer.h"

namespace rockfrac::render {
namespace {

View particle_view(const Particles& particles, const FigureFrame& frame,
                   const std::string& title) {
  const FrameLayout layout = frame_layout(frame.width, frame.height, frame.with_overlay);
  View view;
  view.x = particles.x;
  view.y = particles.y;
  view.splat_radius =
      particles.splat_half_width > 0.0 ? particles.splat_half_width : 0.5 * particles.spacing;
  view.plot_area = layout.plot_area;
  // The title sits at the top-left of the plot area: fit the specimen below it.
  const int title_band = title.empty() ? 0 : 22;  // one ProggyClean line with padding [px]
  PixelRect below_title = layout.plot_area;
  below_title.height = std::max(1, below_title.height - title_band);
  view.camera = fit_camera_to_particles(view.x, view.y, view.splat_radius,
                                        frame.margin_fraction, below_title);
  // The camera centres the specimen in the whole plot area; move the view up by half the
  // band so the specimen sits centred in the part below the title.
  view.camera.centre_y += 0.5 * title_band * view.camera.metres_per_pixel;
  view.color_bar.area = layout.color_bar;
  if (!title.empty()) view.annotations.push_back(title);
  return view;
}

}  // namespace

View mineral_map_view(const Particles& particles, const std::vector<int>& mineral,
                      const std::vector<std::string>& mineral_names, const FigureFrame& frame,
                      const std::string& title) {
  View view = particle_view(particles, frame, title);
  view.kind = FieldKind::category;
  view.category.categories = mineral;
  view.category.palette = mineral_palette(mineral_names);
  view.color_bar.label = "Mineral";
  return view;
}

View damage_view(const Particles& particles, const std::vector<double>& damage,
                 const FigureFrame& frame, const std::string& title) {
  return scalar_field_view(particles, damage, {"damage D", "", ColorMap::viridis, 0.0, 1.0}, frame,
                           title);
}

View scalar_field_view(const Particles& particles, const std::vector<double>& values,
                       const ScalarStyle& style, const FigureFrame& frame,
                       const std::string& title) {
  View view = particle_view(particles, frame, title);
  view.kind = FieldKind::scalar;
  view.scalar.values = values;
  view.scalar.colormap = style.colormap;
  const ValueRange range = style.hi > style.lo
                               ? ValueRange{style.lo, style.hi}
                               : data_range(values, style.colormap == ColorMap::coolwarm);
  view.scalar.lo = range.lo;
  view.scalar.hi = range.hi;
  view.color_bar.label = style.label;
  view.color_bar.unit = style.unit;
  return view;
}

ValueRange data_range(const std::vector<double>& values, bool symmetric) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(hi >= lo)) return symmetric ? ValueRange{-1.0, 1.0} : ValueRange{0.0, 1.0};
  if (symmetric) {
    const double m = std::max(std::fabs(lo), std::fabs(hi));
    return m > 0.0 ? ValueRange{-m, m} : ValueRange{-1.0, 1.0};
  }
  return hi > lo ? ValueRange{lo, hi} : ValueRange{lo - 0.5, lo + 0.5};
}

void write_figure(const View& view, int width, int height, const std::string& png_path) {
  Renderer renderer(width, height);
  write_png(png_path, renderer.render(view));
}

}  // namespace rockfrac::render
