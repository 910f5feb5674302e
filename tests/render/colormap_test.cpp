#include "render/colormap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rockfrac::render {
namespace {

// Endpoints against the published data: matplotlib's viridis starts at (0.267004, 0.004874,
// 0.329415) and ends at (0.993248, 0.906157, 0.143936); x 255 and rounded, exactly.
TEST(Colormap, ViridisEndpointsMatchPublishedData) {
  EXPECT_EQ(colormap_table(ColorMap::viridis).front(), (Rgb8{68, 1, 84}));
  EXPECT_EQ(colormap_table(ColorMap::viridis).back(), (Rgb8{253, 231, 37}));
}

// cividis starts at (0, 0.135112, 0.304751); Moreland's cool-warm at (0.2298, 0.2987, 0.7537)
// and ends at (0.7057, 0.0156, 0.1502): exact after x 255 and rounding.
TEST(Colormap, CividisAndCoolwarmEndpointsMatchPublishedData) {
  EXPECT_EQ(colormap_table(ColorMap::cividis).front(), (Rgb8{0, 34, 78}));
  EXPECT_EQ(colormap_table(ColorMap::coolwarm).front(), (Rgb8{59, 76, 192}));
  EXPECT_EQ(colormap_table(ColorMap::coolwarm).back(), (Rgb8{180, 4, 38}));
}

// The diverging map is near-neutral in the middle (Moreland's white point 0.865 grey): the
// channels of entries 127/128 differ by at most 12 levels from each other.
TEST(Colormap, CoolwarmMiddleIsNeutral) {
  for (int i : {127, 128}) {
    const Rgb8 c = colormap_table(ColorMap::coolwarm)[static_cast<std::size_t>(i)];
    EXPECT_LE(std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}), 12) << "entry " << i;
  }
}

// Sequential maps have monotonic lightness. Relative luminance Y (sRGB decoded, Rec. 709
// weights) is monotonic in lightness; 8-bit rounding makes single steps dip by up to 3e-4
// (viridis entries 95, 146), so compare entries two apart, which rise by at least 1.5e-4.
double relative_luminance(Rgb8 c) {
  const auto linear = [](std::uint8_t v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
}

TEST(Colormap, SequentialMapsGetLighter) {
  for (ColorMap m : {ColorMap::viridis, ColorMap::cividis, ColorMap::inferno}) {
    const ColorTable& t = colormap_table(m);
    for (std::size_t i = 2; i < t.size(); ++i) {
      EXPECT_GT(relative_luminance(t[i]), relative_luminance(t[i - 2]))
          << colormap_name(m) << " entry " << i;
    }
  }
}

// The index rule floor(255 t + 0.5) with t clamped to [0, 1].
TEST(Colormap, IndexRuleRoundsAndClamps) {
  EXPECT_EQ(colormap_index(0.0, 0.0, 1.0), 0);
  EXPECT_EQ(colormap_index(1.0, 0.0, 1.0), 255);
  EXPECT_EQ(colormap_index(0.5, 0.0, 1.0), 128);         // 127.5 rounds up
  EXPECT_EQ(colormap_index(-3.0, -2.0, 2.0), 0);         // clamped below
  EXPECT_EQ(colormap_index(9.0, -2.0, 2.0), 255);        // clamped above
  EXPECT_EQ(colormap_index(100.0 / 255.0, 0.0, 1.0), 100);
}

TEST(Colormap, NamesRoundTripAndUnknownNameIsRejected) {
  for (ColorMap m : {ColorMap::viridis, ColorMap::cividis, ColorMap::inferno, ColorMap::coolwarm}) {
    EXPECT_EQ(colormap_from_name(colormap_name(m)), m);
  }
  EXPECT_THROW(colormap_from_name("jet"), std::invalid_argument);
}

// The paper's look: biotite darkest, quartz lightest, feldspar between (exact values are the
// documented defaults of docs/rendering.md).
TEST(Colormap, MineralPaletteIsThePapersGreys) {
  const auto palette = mineral_palette({"feldspar", "quartz", "biotite", "calcite"});
  ASSERT_EQ(palette.size(), 4u);
  EXPECT_EQ(palette[0].color, (Rgb8{150, 150, 150}));
  EXPECT_EQ(palette[1].color, (Rgb8{222, 222, 214}));
  EXPECT_EQ(palette[2].color, (Rgb8{38, 36, 34}));
  EXPECT_EQ(palette[3].color, (Rgb8{230, 159, 0}));  // first Okabe-Ito colour
  EXPECT_EQ(palette[3].name, "calcite");
}

}  // namespace
}  // namespace rockfrac::render
