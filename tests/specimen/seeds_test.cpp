// Seed points by random sequential addition, Eq. (6) (docs/specimen.md §2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/specimen/lattice.h"
#include "engine/specimen/seeds.h"
#include "engine/specimen/specimen_io.h"
#include "tests/specimen/specimen_fixture.h"

namespace rockfrac {
namespace {

double distance(const Point2& a, const Point2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

Rectangle n1_box() { return lattice_rectangle(n1_lattice(LatticeConfig{})); }

TEST(Seeds, EveryPairIsAtLeastLminApartAndEachNewPointWithinLmaxOfAnEarlierOne) {
  const PolycrystalConfig config;
  const SeedPoints seeds = generate_seed_points(config, n1_box());
  ASSERT_GT(seeds.points.size(), 1u);
  for (std::size_t i = 0; i < seeds.points.size(); ++i) {
    double nearest_earlier = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < i; ++j) {
      const double d = distance(seeds.points[i], seeds.points[j]);
      // Eq. (6), exactly as accepted: d >= l_min for every pair (no tolerance: the generator
      // compares the same squared distances).
      ASSERT_GE(d * (1.0 + 1e-15), config.min_seed_distance) << "points " << i << ", " << j;
      nearest_earlier = std::min(nearest_earlier, d);
    }
    // ... and a new point lies within l_max of its nearest predecessor (1e-15 relative: the
    // hypot here against the squared comparison there).
    if (i > 0) {
      ASSERT_LE(nearest_earlier, config.max_seed_distance * (1.0 + 1e-15)) << i;
    }
  }
}

TEST(Seeds, AllPointsAreInsideTheRectangle) {
  const Rectangle box = n1_box();
  for (const Point2& p : generate_seed_points(PolycrystalConfig{}, box).points)
    ASSERT_TRUE(box.contains(p));
}

// The grid shortcut must give the very points of the all-points check of the paper.
TEST(Seeds, GridSearchGivesTheSamePointsAsTheAllPointsCheck) {
  PolycrystalConfig config;
  for (std::uint64_t seed : {20140808ull, 1ull, 987654321ull}) {
    config.seed = seed;
    const SeedPoints grid = generate_seed_points(config, n1_box(), SeedSearch::grid);
    const SeedPoints all = generate_seed_points(config, n1_box(), SeedSearch::all_points);
    EXPECT_EQ(grid.trials, all.trials) << "seed " << seed;
    EXPECT_EQ(grid.points, all.points) << "seed " << seed;
  }
  // The paper's literal 0.3 / 0.5 mm lengths (docs/specimen.md §2), on a 10 x 10 mm box.
  config.min_seed_distance = 0.3e-3;
  config.max_seed_distance = 0.5e-3;
  const Rectangle small{0.0, 0.0, 10e-3, 10e-3};
  const SeedPoints grid = generate_seed_points(config, small, SeedSearch::grid);
  const SeedPoints all = generate_seed_points(config, small, SeedSearch::all_points);
  EXPECT_GT(grid.points.size(), 500u);  // ~0.547 A / (pi l_min^2 / 4) = 774 at saturation
  EXPECT_EQ(grid.points, all.points);
}

// Acceptance 1: a few hundred grains of median equivalent diameter 3-5 mm in N1 [P: grain
// size 3.0-5.0 mm]. docs/specimen.md §2 estimates ~390 seeds for jammed RSA at l_min = 3 mm.
TEST(Seeds, N1HasAFewHundredGrainsOfMedianDiameterBetween3And5mm) {
  const testing::DefaultSamples samples;
  const Polycrystal& p = *samples.n1.polycrystal;
  const double median_diameter = median(grain_equivalent_diameters(p));
  std::printf("N1: %zu grains, median equivalent diameter %.3f mm, %lld RSA trials\n",
              p.grains.size(), 1e3 * median_diameter, static_cast<long long>(p.seed_trials));
  // "A few hundred": within +-30 % of the 390 estimate (boundary effects and the finite
  // rejection stop move the count either way).
  EXPECT_GE(p.grains.size(), 270u);
  EXPECT_LE(p.grains.size(), 510u);
  EXPECT_GE(median_diameter, 3.0e-3);
  EXPECT_LE(median_diameter, 5.0e-3);
}

TEST(Seeds, RejectsBadLengthsNamingTheParameters) {
  PolycrystalConfig config;
  config.min_seed_distance = 5e-3;
  config.max_seed_distance = 3e-3;
  try {
    generate_seed_points(config, n1_box());
    FAIL() << "l_min >= l_max accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("polycrystal.min_seed_distance"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("polycrystal.max_seed_distance"), std::string::npos);
  }
  config.max_seed_distance = config.min_seed_distance;  // equal is also rejected
  EXPECT_THROW(generate_seed_points(config, n1_box()), std::invalid_argument);
  config = PolycrystalConfig{};
  config.min_seed_distance = 0.0;
  EXPECT_THROW(generate_seed_points(config, n1_box()), std::invalid_argument);
  config = PolycrystalConfig{};
  config.max_consecutive_rejections = 0;
  EXPECT_THROW(generate_seed_points(config, n1_box()), std::invalid_argument);
}

}  // namespace
}  // namespace rockfrac
