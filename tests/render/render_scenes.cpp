#include "tests/render/render_scenes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "render/figures.h"

namespace rockfrac::render::test {
namespace {

// Fits camera, plot area and colour bar of a frame without overlay (or with it).
void place(View& view, int width, int height, bool with_overlay, double margin = 0.06) {
  const FrameLayout layout = frame_layout(width, height, with_overlay);
  view.plot_area = layout.plot_area;
  view.color_bar.area = layout.color_bar;
  view.camera =
      fit_camera_to_particles(view.x, view.y, view.splat_radius, margin, view.plot_area);
}

// Grain seeds in a 10 x 20 mm box [m] and their minerals (0 feldspar, 1 quartz, 2 biotite).
struct Seed {
  double x, y;
  int mineral;
};
constexpr std::array<Seed, 14> kSeeds = {{
    {1.5e-3, 2.0e-3, 0}, {6.0e-3, 1.5e-3, 1},  {9.0e-3, 4.5e-3, 0},  {3.5e-3, 5.5e-3, 2},
    {7.5e-3, 7.5e-3, 1}, {1.0e-3, 9.0e-3, 1},  {4.5e-3, 10.0e-3, 0}, {8.5e-3, 11.5e-3, 2},
    {2.5e-3, 13.0e-3, 0}, {6.5e-3, 14.0e-3, 1}, {9.5e-3, 16.5e-3, 0}, {1.5e-3, 17.0e-3, 2},
    {5.0e-3, 18.5e-3, 0}, {8.0e-3, 19.5e-3, 1},
}};

int nearest_seed_mineral(double x, double y) {
  double best = INFINITY;
  int mineral = 0;
  for (const Seed& s : kSeeds) {
    const double d2 = (x - s.x) * (x - s.x) + (y - s.y) * (y - s.y);
    if (d2 < best) {
      best = d2;
      mineral = s.mineral;
    }
  }
  return mineral;
}

}  // namespace

void add_lattice_block(std::vector<double>& x, std::vector<double>& y, int nx, int ny, double x0,
                       double y0, double spacing) {
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      x.push_back(x0 + i * spacing);
      y.push_back(y0 + j * spacing);
    }
  }
}

Scene gap_scene(int width, int height) {
  Scene scene{"gap", width, height, {}, std::nullopt};
  View& v = scene.view;
  // lower block 20 x 10 particles, upper block 20 x 10 starting 2 dx above where it would touch
  add_lattice_block(v.x, v.y, 20, 10, 0.2e-3, 0.2e-3);
  add_lattice_block(v.x, v.y, 20, 10, 0.2e-3, 0.2e-3 + 10 * kSpacing + 2 * kSpacing);
  v.splat_radius = 0.5 * kSpacing;
  for (std::size_t i = 0; i < v.x.size(); ++i) {
    v.scalar.values.push_back(std::clamp((v.x[i] + 0.5 * v.y[i]) / 12e-3, 0.0, 1.0));
  }
  v.scalar.lo = 0.0;
  v.scalar.hi = 1.0;
  v.color_bar.label = "damage D";
  v.platens = {true, 0.2e-3 + 22 * kSpacing - 0.2e-3, 0.0, 0.6e-3, 0.0, 0.0, {84, 104, 138}};
  v.annotations = {"gap of 2 dx"};
  place(v, width, height, false, 0.1);  // the margin (0.88 mm) holds the 0.6 mm platens
  return scene;
}

Scene mineral_scene(int width, int height) {
  Scene scene{"minerals", width, height, {}, std::nullopt};
  View& v = scene.view;
  add_lattice_block(v.x, v.y, 25, 50, 0.2e-3, 0.2e-3);
  v.splat_radius = 0.5 * kSpacing;
  v.kind = FieldKind::category;
  for (std::size_t i = 0; i < v.x.size(); ++i) {
    v.category.categories.push_back(nearest_seed_mineral(v.x[i], v.y[i]));
    // the crack: the line y = 8 mm + 0.4 x; everything above it moves 0.6 mm up
    if (v.y[i] > 8e-3 + 0.4 * v.x[i]) v.y[i] += 0.6e-3;
  }
  v.category.palette = mineral_palette({"feldspar", "quartz", "biotite"});
  v.color_bar.label = "Mineral";
  v.annotations = {"synthetic grains"};
  place(v, width, height, false);
  return scene;
}

Scene stress_scene(int width, int height) {
  Scene scene{"stress", width, height, {}, std::nullopt};
  View& v = scene.view;
  constexpr double kRadius = 8e-3;
  std::vector<double> x, y;
  add_lattice_block(x, y, 40, 40, -7.8e-3, -7.8e-3);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = std::hypot(x[i], y[i]);
    if (r > kRadius) continue;
    v.x.push_back(x[i]);
    v.y.push_back(y[i]);
    v.scalar.values.push_back(50e6 * (r / kRadius) * std::cos(2 * std::atan2(y[i], x[i])));
  }
  v.splat_radius = 0.5 * kSpacing;
  v.scalar.colormap = ColorMap::coolwarm;
  const ValueRange range = data_range(v.scalar.values, true);
  v.scalar.lo = range.lo;
  v.scalar.hi = range.hi;
  v.color_bar.label = "sigma_xx";
  v.color_bar.unit = "Pa";
  v.annotations = {"analytic stress"};
  place(v, width, height, false);
  return scene;
}

Scene overlay_scene(int width, int height) {
  Scene scene = gap_scene(width, height);
  scene.name = "overlay";
  place(scene.view, width, height, true, 0.1);
  Overlay o;
  o.scenario = "uniaxial_rate_1e0";
  o.strain_rate = 1.0;
  o.time = 12.5e-6;
  o.nominal_strain = 1.25e-3;
  o.load = 84.2e6;
  o.curve.title = "Stress vs strain";
  o.curve.x_label = "strain";
  o.curve.y_label = "stress";
  o.curve.y_unit = "Pa";
  for (int k = 0; k <= 40; ++k) {
    const double strain = 4e-5 * k;
    o.curve.x.push_back(strain);
    o.curve.y.push_back(60e9 * strain * (1.0 - strain / 3.2e-3));
  }
  o.curve.marker = 31;
  o.parameters = {{"dx", "0.4 mm [P]"}, {"kernel", "wendland_c2 [DEFAULT]"}, {"damage.m", "9 [P]"}};
  o.message = "reload failed: scenarios/uniaxial.toml line 3: unknown key 'strain_rat'";
  o.message_is_error = true;
  scene.overlay = o;
  return scene;
}

std::vector<Scene> golden_scenes() {
  return {gap_scene(),     mineral_scene(),          stress_scene(),
          overlay_scene(), specimen_mineral_scene(), damage_frame_scene()};
}

Scene scene_by_name(const std::string& name, int width, int height) {
  const bool sized = width > 0 && height > 0;
  if (name == "gap") return sized ? gap_scene(width, height) : gap_scene();
  if (name == "minerals") return sized ? mineral_scene(width, height) : mineral_scene();
  if (name == "stress") return sized ? stress_scene(width, height) : stress_scene();
  if (name == "overlay") return sized ? overlay_scene(width, height) : overlay_scene();
  if (name == "specimen_minerals")
    return sized ? specimen_mineral_scene(width, height) : specimen_mineral_scene();
  if (name == "damage_frame") return sized ? damage_frame_scene(width, height) : damage_frame_scene();
  throw std::invalid_argument("unknown scene '" + name +
                              "' (gap, minerals, stress, overlay, specimen_minerals, damage_frame)");
}

}  // namespace rockfrac::render::test
