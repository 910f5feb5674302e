#include "render/splat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rockfrac::render {
namespace {

// A 64 x 64 frame showing 6.4 x 6.4 mm: 0.1 mm per pixel, world origin at the frame centre,
// so pixel column c spans x in [(c - 32), (c - 31)) x 0.1 mm.
View empty_view() {
  View v;
  v.plot_area = {0, 0, 64, 64};
  v.camera = {0.0, 0.0, 1e-4};
  v.splat_radius = 2.5e-4;  // 2.5 pixels
  v.color_bar.shown = false;
  return v;
}

FieldBuffer splat(const View& v) {
  FieldBuffer buffer;
  buffer.reset(64, 64);
  validate_view(v, 64, 64);
  splat_view(v, buffer);
  return buffer;
}

int count_kind(const FieldBuffer& b, float kind) {
  int n = 0;
  for (int r = 0; r < b.height; ++r) {
    for (int c = 0; c < b.width; ++c) n += b.kind(c, r) == kind ? 1 : 0;
  }
  return n;
}

// Centre (0.05, -0.05) mm lies at pixel (32.5, 32.5): the centre of pixel (32, 32). A square
// of half-width 2.5 px covers the pixel centres 30.5 ... 34.5: columns and rows 30..34.
TEST(Splat, SingleSquareCoversExactlyTheExpectedPixels) {
  View v = empty_view();
  v.x = {0.5e-4};
  v.y = {-0.5e-4};
  v.scalar.values = {0.7};
  const FieldBuffer b = splat(v);
  EXPECT_EQ(count_kind(b, kTexelMapped), 25);
  for (int r = 30; r <= 34; ++r) {
    for (int c = 30; c <= 34; ++c) {
      EXPECT_EQ(b.kind(c, r), kTexelMapped) << c << "," << r;
      EXPECT_FLOAT_EQ(b.value(c, r), 0.7f);
    }
  }
  EXPECT_EQ(b.kind(29, 32), kTexelBackground);
  EXPECT_EQ(b.kind(35, 32), kTexelBackground);
}

// A disc of radius 2.5 px drops the four corner pixels of that square (distance 2 sqrt 2 =
// 2.83 px > 2.5 px) and keeps the edge midpoints (distance 2 px): 25 - 4 = 21 pixels.
TEST(Splat, DiscDropsTheCorners) {
  View v = empty_view();
  v.shape = SplatShape::disc;
  v.x = {0.5e-4};
  v.y = {-0.5e-4};
  v.scalar.values = {0.7};
  const FieldBuffer b = splat(v);
  EXPECT_EQ(count_kind(b, kTexelMapped), 21);
  EXPECT_EQ(b.kind(30, 30), kTexelBackground);
  EXPECT_EQ(b.kind(30, 32), kTexelMapped);
}

// Square splats of half-width dx/2 tile a lattice of spacing dx without holes, for a spacing
// that is not a whole number of pixels (4.37 px) and for one whose edges fall exactly on
// pixel centres (4 px, where rounding could leave a line empty).
TEST(Splat, LatticeBlockHasNoHoles) {
  for (double spacing_px : {4.37, 4.0}) {
    View v = empty_view();
    const double dx = spacing_px * 1e-4;
    v.splat_radius = 0.5 * dx;
    for (int j = 0; j < 10; ++j) {
      for (int i = 0; i < 10; ++i) {
        v.x.push_back((i - 4.5) * dx);
        v.y.push_back((j - 4.5) * dx);
        v.scalar.values.push_back(i + 10 * j);
      }
    }
    const FieldBuffer b = splat(v);
    // the block spans 10 dx around the centre; check every pixel whose centre is inside it
    const double half = 5.0 * spacing_px;
    for (int r = 0; r < 64; ++r) {
      for (int c = 0; c < 64; ++c) {
        const bool inside = std::fabs(c + 0.5 - 32) < half && std::fabs(r + 0.5 - 32) < half;
        EXPECT_EQ(b.kind(c, r), inside ? kTexelMapped : kTexelBackground)
            << "pixel " << c << "," << r << " at spacing " << spacing_px;
      }
    }
  }
}

// A separation one pixel wider than the lattice leaves a one-pixel background line: the
// gap is what the paper's crack pictures show.
TEST(Splat, SeparationShowsAsGap) {
  View v = empty_view();
  const double dx = 4e-4;  // 4 px
  v.splat_radius = 0.5 * dx;
  for (double x : {-2e-4, 2e-4 + 1e-4}) {  // second particle 1 px further than dx
    v.x.push_back(x);
    v.y.push_back(0.0);
    v.scalar.values.push_back(0.5);
  }
  const FieldBuffer b = splat(v);
  // left square: centre 30 px, columns 28..31; right: centre 35 px, columns 33..36
  EXPECT_EQ(b.kind(31, 31), kTexelMapped);
  EXPECT_EQ(b.kind(32, 31), kTexelBackground);
  EXPECT_EQ(b.kind(33, 31), kTexelMapped);
}

// Two neighbours whose shared edge falls on a pixel centre (column 32's, x = 0.05 mm): moved
// apart by 1 % of dx (elastic motion; 0.04 px) they leave no gap, where the old 1e-6 px reach
// left that column white (the white dashes of docs/rendering.md); moved apart by 4 % of dx,
// beyond the splats' reach of 1 % of dx each (kReachFraction), the gap shows.
TEST(Splat, NeighboursMovedApartBySubPercentOfDxLeaveNoGapButAnOpeningDoes) {
  const double dx = 4e-4;  // 4 px
  for (const auto& [separation, gap] : {std::pair{0.01, false}, std::pair{0.04, true}}) {
    View v = empty_view();
    v.splat_radius = 0.5 * dx;
    const double edge = 0.5e-4;  // the centre of pixel column 32
    v.x = {edge - 0.5 * dx - 0.5 * separation * dx, edge + 0.5 * dx + 0.5 * separation * dx};
    v.y = {0.0, 0.0};
    v.scalar.values = {0.5, 0.5};
    const FieldBuffer b = splat(v);
    EXPECT_EQ(b.kind(32, 31), gap ? kTexelBackground : kTexelMapped)
        << "moved apart by " << separation << " dx";
    EXPECT_EQ(b.kind(31, 31), kTexelMapped);
    EXPECT_EQ(b.kind(33, 31), kTexelMapped);
  }
}

// Overlapping splats: each pixel takes the particle whose centre is nearest; an exact tie
// goes to the lower index, so the result does not depend on anything but the data.
TEST(Splat, NearestCentreWinsOverlaps) {
  View v = empty_view();
  v.splat_radius = 5e-4;  // 5 px: the squares overlap
  v.x = {-2e-4, 2e-4};    // centres at 30 and 34 px
  v.y = {0.0, 0.0};
  v.scalar.values = {1.0, 2.0};
  FieldBuffer b = splat(v);
  EXPECT_FLOAT_EQ(b.value(31, 31), 1.0f);  // centre 31.5: 1.5 px from A, 2.5 px from B
  EXPECT_FLOAT_EQ(b.value(32, 31), 2.0f);  // centre 32.5: 2.5 px from A, 1.5 px from B

  v.x = {-2e-4, 3e-4};  // centres at 30 and 35 px: pixel 32 (centre 32.5) is 2.5 px from both
  b = splat(v);
  EXPECT_FLOAT_EQ(b.value(32, 31), 1.0f);
  v.x = {3e-4, -2e-4};  // the same two, listed the other way round
  v.scalar.values = {2.0, 1.0};
  b = splat(v);
  EXPECT_FLOAT_EQ(b.value(32, 31), 2.0f);
}

TEST(Splat, NonFiniteValuesAndUnknownCategoriesUseTheInvalidSlot) {
  View v = empty_view();
  v.x = {0.5e-4};
  v.y = {-0.5e-4};
  v.scalar.values = {std::nan("")};
  FieldBuffer b = splat(v);
  EXPECT_EQ(b.kind(32, 32), kTexelPalette);
  EXPECT_EQ(b.value(32, 32), static_cast<float>(kInvalidSlot));

  v.kind = FieldKind::category;
  v.category.palette = {{"a", {1, 2, 3}}};
  v.category.categories = {4};
  b = splat(v);
  EXPECT_EQ(b.value(32, 32), static_cast<float>(kInvalidSlot));
}

// Platens: the top bar from top_y up, the bottom one from bottom_y down, full plot width.
// y = 1 mm is the edge between rows 21 and 22 (32 - 10), so [1, 1.5] mm covers rows 17..21;
// [-1.5, -1] mm covers rows 42..46. They are flat rectangles, not texels.
TEST(Splat, PlatensAreBarsAboveAndBelow) {
  View v = empty_view();
  v.platens = {true, 1e-3, -1e-3, 0.5e-3, 0.0, 0.0, {9, 9, 9}};
  const std::vector<FlatRect> rects = flat_rects(v);
  ASSERT_EQ(rects.size(), 2u);
  const auto same = [](const PixelRect& a, const PixelRect& b) {
    return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height;
  };
  EXPECT_TRUE(same(rects[0].rect, {0, 17, 64, 5}));
  EXPECT_TRUE(same(rects[1].rect, {0, 42, 64, 5}));
  EXPECT_EQ(rects[0].color, (Rgb8{9, 9, 9}));
  EXPECT_EQ(count_kind(splat(v), kTexelBackground), 64 * 64);
}

// The legend swatches are flat rectangles in the exact palette colours.
TEST(Splat, LegendSwatchesCarryThePaletteColours) {
  View v = empty_view();
  v.kind = FieldKind::category;
  v.color_bar = {true, "Mineral", "", {40, 0, 24, 64}};
  v.category.palette = {{"a", {1, 2, 3}}, {"b", {4, 5, 6}}};
  const std::vector<FlatRect> rects = flat_rects(v);
  ASSERT_EQ(rects.size(), 2u);
  EXPECT_EQ(rects[1].color, (Rgb8{4, 5, 6}));
  EXPECT_EQ(rects[1].rect.y, legend_swatch(v.color_bar.area, 1).y);
}

// Only the particles' bounding box and the colour-bar strip need the field shader.
TEST(Splat, ShadedRectanglesAreTheParticleBoxAndTheStrip) {
  View v = empty_view();
  v.x = {0.5e-4};
  v.y = {-0.5e-4};
  v.scalar.values = {0.7};
  FieldBuffer b = splat(v);
  ASSERT_EQ(b.shaded.size(), 1u);
  EXPECT_EQ(b.shaded[0].x, 30);
  EXPECT_EQ(b.shaded[0].y, 30);
  EXPECT_EQ(b.shaded[0].width, 5);
  EXPECT_EQ(b.shaded[0].height, 5);
}

// The colour-bar strip increases upwards from lo to hi, one value per row.
TEST(Splat, ColorBarStripRampsFromLoToHi) {
  View v = empty_view();
  v.plot_area = {0, 0, 40, 64};
  v.color_bar = {true, "x", "", {40, 0, 24, 64}};
  v.scalar.lo = -1.0;
  v.scalar.hi = 3.0;
  const FieldBuffer b = splat(v);
  const PixelRect strip = color_bar_strip(v.color_bar.area);
  ASSERT_GT(strip.height, 4);
  const int c = strip.x + strip.width / 2;
  const double step = 4.0 / strip.height;
  EXPECT_NEAR(b.value(c, strip.y), 3.0 - 0.5 * step, 1e-6);
  EXPECT_NEAR(b.value(c, strip.y + strip.height - 1), -1.0 + 0.5 * step, 1e-6);
}

TEST(Splat, ValidateRejectsInconsistentViews) {
  View v = empty_view();
  v.x = {0.0, 1.0};
  v.y = {0.0};
  EXPECT_THROW(validate_view(v, 64, 64), std::invalid_argument);
  v.y = {0.0, 1.0};
  v.scalar.values = {1.0, 2.0};
  EXPECT_NO_THROW(validate_view(v, 64, 64));
  v.plot_area = {0, 0, 65, 64};
  EXPECT_THROW(validate_view(v, 64, 64), std::invalid_argument);
}

}  // namespace
}  // namespace rockfrac::render
