#include "render/format.h"

#include <gtest/gtest.h>

namespace rockfrac::render {
namespace {

// Exact strings: formatting is snprintf("%.*g"), deterministic.
TEST(Format, PicksThePrefixThatKeepsOneToAThousand) {
  EXPECT_EQ(format_si(1.234e-5, "s"), "12.34 \u00b5s");
  EXPECT_EQ(format_si(84.2e6, "Pa"), "84.2 MPa");
  EXPECT_EQ(format_si(999.0, "N"), "999 N");
  EXPECT_EQ(format_si(1000.0, "N"), "1 kN");
  EXPECT_EQ(format_si(-2.5e-3, "m"), "-2.5 mm");
  EXPECT_EQ(format_si(0.0, "Pa"), "0 Pa");
}

TEST(Format, DimensionlessValuesGetNoPrefix) {
  EXPECT_EQ(format_si(1.25e-3, ""), "0.00125");
  EXPECT_EQ(si_scale(5e6, "").factor, 1.0);
}

TEST(Format, SharedScaleFormatsEveryTickAlike) {
  const SiScale scale = si_scale(50e6, "Pa");
  EXPECT_STREQ(scale.prefix, "M");
  EXPECT_EQ(format_scaled(-25e6, scale, "", 3), "-25");
  EXPECT_EQ(format_scaled(125e3, scale, "Pa", 3), "0.125 MPa");
}

}  // namespace
}  // namespace rockfrac::render
