// Ready-made views from plain arrays: the paper's mineral map, a damage map, and any scalar
// field. The app feeds them the specimen's and the state's arrays; render/ knows no engine type.
#pragma once

#include <string>
#include <vector>

#include "render/view.h"

namespace rockfrac::render {

// Particle centres and the lattice spacing dx; the splats' half-width is splat_half_width, or
// dx/2 (the square lattice's) where that is 0.
struct Particles {
  std::vector<double> x, y;        // [m]
  double spacing = 0.0;            // dx [m]
  double splat_half_width = 0.0;   // [m] (engine/specimen/lattice.h splat_half_width)
};

// Where the figure goes: the frame size, and whether the overlay panels take space.
struct FigureFrame {
  int width = 1280, height = 720;
  bool with_overlay = false;
  double margin_fraction = 0.04;  // camera margin, of the larger specimen extent [DEFAULT]
};

// Minerals as categories, coloured by mineral_palette(mineral_names), with a legend.
View mineral_map_view(const Particles& particles, const std::vector<int>& mineral,
                      const std::vector<std::string>& mineral_names, const FigureFrame& frame,
                      const std::string& title = "Minerals");

// Damage D in [0, 1] with viridis [DEFAULT] and a colour bar "damage D".
View damage_view(const Particles& particles, const std::vector<double>& damage,
                 const FigureFrame& frame, const std::string& title = "Damage");

// How a scalar field is shown.
struct ScalarStyle {
  std::string label;  // e.g. "sigma_yy"
  std::string unit;   // SI, e.g. "Pa"; "" when dimensionless
  ColorMap colormap = ColorMap::viridis;
  double lo = 0.0, hi = 0.0;  // hi <= lo: from the data (symmetric about 0 for coolwarm)
};
View scalar_field_view(const Particles& particles, const std::vector<double>& values,
                       const ScalarStyle& style, const FigureFrame& frame,
                       const std::string& title);

// [min, max] of the finite values; for a diverging map [-m, m] with m = max |value|.
// A constant or empty field gets a unit-wide range so the colour map stays defined.
struct ValueRange {
  double lo = 0.0, hi = 1.0;
};
ValueRange data_range(const std::vector<double>& values, bool symmetric);

// Renders the view (a renderer of the frame size is made for the call) and writes a PNG.
void write_figure(const View& view, int width, int height, const std::string& png_path);

}  // namespace rockfrac::render
