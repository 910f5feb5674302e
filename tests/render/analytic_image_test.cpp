// Analytic images (style-anchors.md R13): scenes whose every tested pixel is known from the
// camera arithmetic, checked exactly against the colour tables. They check the splat, the
// field shader, the texture path and the row flip without golden data.
#include <gtest/gtest.h>

#include <cmath>

#include "render/colormap.h"
#include "render/renderer.h"
#include "render/splat.h"
#include "tests/render/render_scenes.h"

namespace rockfrac::render {
namespace {

constexpr Rgb8 kWhite{255, 255, 255};

// 64 x 64 frame, 0.1 mm per pixel, world origin at the frame centre: the point
// (x, y) = ((c - 31.5), (31.5 - r)) x 0.1 mm is the centre of pixel (c, r).
View frame64() {
  View v;
  v.plot_area = {0, 0, 64, 64};
  v.camera = {0.0, 0.0, 1e-4};
  v.splat_radius = 1.5e-4;  // 1.5 px: a 3 x 3 square
  v.color_bar.shown = false;
  return v;
}

void add_particle_at_pixel(View& v, int column, int row) {
  v.x.push_back((column - 31.5) * 1e-4);
  v.y.push_back((31.5 - row) * 1e-4);
}

class AnalyticImage : public ::testing::Test {
 protected:
  Renderer renderer_{64, 64};
};

// One particle: the colour-map entry at its centre pixel, the background just outside its
// radius (1.5 px: the square covers pixel centres within 1.5 px, columns 31..33).
TEST_F(AnalyticImage, SingleParticleGivesTheColourMapValueAndBackgroundOutside) {
  View v = frame64();
  add_particle_at_pixel(v, 32, 20);  // upper half: checks the bottom-up -> top-down flip
  v.scalar.values = {0.5};
  const Image image = renderer_.render(v);
  const ColorTable& viridis = colormap_table(ColorMap::viridis);
  EXPECT_EQ(image.pixel(32, 20), viridis[128]);  // floor(255 * 0.5 + 0.5) = 128
  EXPECT_EQ(image.pixel(31, 19), viridis[128]);  // corner of the 3 x 3 square
  EXPECT_EQ(image.pixel(33, 21), viridis[128]);
  for (auto [c, r] : {std::pair{30, 20}, {34, 20}, {32, 18}, {32, 22}, {32, 43}}) {
    EXPECT_EQ(image.pixel(c, r), kWhite) << "pixel " << c << "," << r;
  }
}

// Values over a range [-2, 3] land on the table entries 0, 37, 100, 200, 255 exactly
// (t * 255 is within 1e-4 of an integer, far from the rounding boundary).
TEST_F(AnalyticImage, ScalarValuesMapToExactTableEntries) {
  for (ColorMap map : {ColorMap::viridis, ColorMap::coolwarm}) {
    View v = frame64();
    const int entries[] = {0, 37, 100, 200, 255};
    for (int k = 0; k < 5; ++k) {
      add_particle_at_pixel(v, 8 + 12 * k, 32);
      v.scalar.values.push_back(-2.0 + 5.0 * entries[k] / 255.0);
    }
    v.scalar.lo = -2.0;
    v.scalar.hi = 3.0;
    v.scalar.colormap = map;
    const Image image = renderer_.render(v);
    for (int k = 0; k < 5; ++k) {
      EXPECT_EQ(image.pixel(8 + 12 * k, 32),
                colormap_table(map)[static_cast<std::size_t>(entries[k])])
          << colormap_name(map) << " entry " << entries[k];
    }
  }
}

// Categories come out in their exact palette colours; an index outside the palette shows
// the invalid colour, so a bad mineral index cannot pass unnoticed.
TEST_F(AnalyticImage, CategoricalColoursAreExact) {
  View v = frame64();
  v.kind = FieldKind::category;
  v.category.palette = mineral_palette({"feldspar", "quartz", "biotite"});
  for (int k = 0; k < 4; ++k) add_particle_at_pixel(v, 10 + 14 * k, 40);
  v.category.categories = {0, 1, 2, 7};
  const Image image = renderer_.render(v);
  EXPECT_EQ(image.pixel(10, 40), (Rgb8{150, 150, 150}));
  EXPECT_EQ(image.pixel(24, 40), (Rgb8{222, 222, 214}));
  EXPECT_EQ(image.pixel(38, 40), (Rgb8{38, 36, 34}));
  EXPECT_EQ(image.pixel(52, 40), v.invalid_color);
  EXPECT_EQ(image.pixel(10, 44), kWhite);
}

// Platens in their colour over the full plot width: top bar y in [1, 1.5] mm is rows 17..21.
TEST_F(AnalyticImage, PlatensAreDrawnInTheirColour) {
  View v = frame64();
  v.platens = {true, 1e-3, -1e-3, 0.5e-3, 0.0, 0.0, {84, 104, 138}};
  const Image image = renderer_.render(v);
  EXPECT_EQ(image.pixel(0, 17), v.platens.color);
  EXPECT_EQ(image.pixel(63, 21), v.platens.color);
  EXPECT_EQ(image.pixel(30, 22), kWhite);
  EXPECT_EQ(image.pixel(30, 42), v.platens.color);
  EXPECT_EQ(image.pixel(30, 47), kWhite);
}

// The colour-bar strip shows the table from hi (top) to lo (bottom). The GPU computes
// t in float32 and the reference in double, so a row whose t*255 lies within float rounding
// of a .5 boundary may take the neighbouring entry: accept index +-1 there, and require
// that at least 90 % of rows are exact.
TEST_F(AnalyticImage, ColourBarStripFollowsTheTable) {
  Renderer renderer(96, 200);
  View v;
  v.plot_area = {0, 0, 40, 200};
  v.color_bar = {true, "", "", {40, 0, 56, 200}};
  v.scalar.lo = 0.0;
  v.scalar.hi = 10.0;
  const Image image = renderer.render(v);
  const PixelRect strip = color_bar_strip(v.color_bar.area);
  const ColorTable& table = colormap_table(ColorMap::viridis);
  int exact = 0;
  for (int r = 0; r < strip.height; ++r) {
    const double value = 10.0 - 10.0 * (r + 0.5) / strip.height;
    const int index = colormap_index(value, 0.0, 10.0);
    const Rgb8 got = image.pixel(strip.x + strip.width / 2, strip.y + r);
    const bool near = got == table[static_cast<std::size_t>(index)] ||
                      (index > 0 && got == table[static_cast<std::size_t>(index - 1)]) ||
                      (index < 255 && got == table[static_cast<std::size_t>(index + 1)]);
    EXPECT_TRUE(near) << "row " << r << " index " << index;
    exact += got == table[static_cast<std::size_t>(index)] ? 1 : 0;
  }
  EXPECT_GE(exact, strip.height * 9 / 10);
}

// The gap scene: the two lattice blocks are continuous (no background pixel inside either)
// and the 2 dx = 0.8 mm separation is a band of background as wide as 0.8 mm in pixels
// (to within one pixel of rounding at each edge).
TEST_F(AnalyticImage, SeparationBetweenBlocksIsAVisibleGap) {
  const test::Scene scene = test::gap_scene();
  Renderer renderer(scene.width, scene.height);
  const Image image = renderer.render(scene.view);
  const View& v = scene.view;
  const auto pixel_of = [&](double x, double y) {
    const PixelPoint p = world_to_pixel(v.camera, v.plot_area, x, y);
    return std::pair{static_cast<int>(std::floor(p.column)), static_cast<int>(std::floor(p.row))};
  };
  const double dx = test::kSpacing;
  const double lower_top = 0.2e-3 + 9.5 * dx, upper_bottom = lower_top + 2 * dx;
  const auto [column, gap_top_row] = pixel_of(4e-3, upper_bottom);
  const auto [unused, gap_bottom_row] = pixel_of(4e-3, lower_top);
  int background = 0;
  for (int r = gap_top_row; r <= gap_bottom_row; ++r) background += image.pixel(column, r) == kWhite;
  const double gap_pixels = 2 * dx / v.camera.metres_per_pixel;
  EXPECT_GE(background, static_cast<int>(gap_pixels) - 1) << "gap of " << gap_pixels << " px";
  EXPECT_LE(background, static_cast<int>(gap_pixels) + 2);
  // inside each block, from just inside its edges: no background pixel
  for (double y0 : {0.2e-3 - 0.5 * dx, upper_bottom}) {
    const auto [c0, r_top] = pixel_of(0.0, y0 + 10 * dx);
    const auto [c1, r_bottom] = pixel_of(20 * dx, y0);
    for (int r = r_top + 1; r < r_bottom; ++r) {
      for (int c = c0 + 1; c < c1; ++c) {
        ASSERT_NE(image.pixel(c, r), kWhite) << "hole at " << c << "," << r;
      }
    }
  }
}

}  // namespace
}  // namespace rockfrac::render
