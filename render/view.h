// render::View: the plain description of one frame (style-anchors.md R10). The app fills it
// from the engine's state; render/ never sees engine types.
//
// Coordinates: world positions in metres with y up; pixel rectangles with the origin at the
// top-left corner of the frame (the PNG and ImGui convention), pixel (c, r) covering
// [c, c + 1) x [r, r + 1).
#pragma once

#include <string>
#include <vector>

#include "render/colormap.h"

namespace rockfrac::render {

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// World point (centre_x, centre_y) sits at the centre of the plot area; pixels are square.
struct Camera {
  double centre_x = 0.0;           // [m]
  double centre_y = 0.0;           // [m]
  double metres_per_pixel = 1e-4;  // [m/pixel]
};

enum class FieldKind { scalar, category };

// Square splats of half-width dx/2 tile the square particle lattice exactly, so intact
// material is continuous and any separation shows as background; discs of radius dx/2 leave
// 1 - pi/4 = 21 % of a lattice cell uncovered.
enum class SplatShape { square, disc };

struct ScalarField {
  std::vector<double> values;        // one per particle, in `unit`
  double lo = 0.0, hi = 1.0;         // the colour map spans [lo, hi]; values outside clamp
  ColorMap colormap = ColorMap::viridis;
  std::vector<Rgb8> custom_table;    // when not empty (256 entries) it replaces colormap
};

struct CategoryField {
  std::vector<int> categories;        // one per particle: index into palette
  std::vector<PaletteEntry> palette;  // at most kMaxCategories entries (splat.h)
};

// Two horizontal bars: the top one from top_y up, the bottom one from bottom_y down.
struct Platens {
  bool shown = false;
  double top_y = 0.0, bottom_y = 0.0;  // loading surfaces [m]
  double thickness = 0.0;              // drawn bar height [m]
  double x_min = 0.0, x_max = 0.0;     // drawn extent [m]; x_min >= x_max: the plot width
  Rgb8 color{84, 104, 138};
};

// A colour bar (scalar views) or a legend (category views) inside `area`.
struct ColorBar {
  bool shown = true;
  std::string label;  // e.g. "sigma_yy"
  std::string unit;   // SI unit of the values, e.g. "Pa" (shown with an SI prefix); "" if none
  PixelRect area;
};

struct View {
  std::vector<double> x, y;    // particle centres [m]
  double splat_radius = 0.0;   // dx/2 [m]
  SplatShape shape = SplatShape::square;
  FieldKind kind = FieldKind::scalar;
  ScalarField scalar;          // used when kind == scalar
  CategoryField category;      // used when kind == category
  Camera camera;
  PixelRect plot_area;         // particles and platens are clipped to it
  Platens platens;
  std::vector<std::string> annotations;  // text lines at the top-left of the plot area
  ColorBar color_bar;
  Rgb8 background{255, 255, 255};
  Rgb8 text_color{24, 24, 24};
  Rgb8 invalid_color{255, 0, 255};  // non-finite values and categories outside the palette
};

// Where things go in a width x height frame. With the overlay, its panels take a column on
// the left and a message line along the bottom.
struct FrameLayout {
  PixelRect plot_area;
  PixelRect color_bar;
  PixelRect overlay_panel;  // empty without overlay
  PixelRect message_line;   // empty without overlay
};
FrameLayout frame_layout(int width, int height, bool with_overlay);

// The camera that shows [x_min, x_max] x [y_min, y_max], widened by margin_fraction of the
// larger extent on every side, as large as fits in plot_area.
Camera fit_camera(double x_min, double x_max, double y_min, double y_max, double margin_fraction,
                  const PixelRect& plot_area);
// fit_camera on the bounding box of the particles grown by radius.
Camera fit_camera_to_particles(const std::vector<double>& x, const std::vector<double>& y,
                               double radius, double margin_fraction, const PixelRect& plot_area);

// Fractional pixel coordinates (column to the right, row down) of a world point.
struct PixelPoint {
  double column = 0.0, row = 0.0;
};
PixelPoint world_to_pixel(const Camera& camera, const PixelRect& plot_area, double x, double y);

// The colour strip of a scalar colour bar, and the swatch of legend row i, inside the area.
PixelRect color_bar_strip(const PixelRect& area);
PixelRect legend_swatch(const PixelRect& area, int row);

// Throws std::invalid_argument naming the first inconsistency (array sizes, an empty range,
// a rectangle outside the frame, too many categories).
void validate_view(const View& view, int frame_width, int frame_height);

}  // namespace rockfrac::render
