// The first gap and the damage onset of issue 11 (engine/analysis.h find_gaps, damage_onset)
// on hand-made particle sets.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/analysis.h"

namespace rockfrac {
namespace {

constexpr double kDx = 1e-3;  // [m]

// An nx x ny square lattice of spacing kDx, row-major from the origin.
struct Grid {
  std::vector<double> x0, y0, x, y;
  Grid(int nx, int ny) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        x0.push_back(i * kDx);
        y0.push_back(j * kDx);
      }
    x = x0;
    y = y0;
  }
};

TEST(FirstGap, AnElasticStretchOpensNoPair) {
  Grid g(10, 10);
  for (double& v : g.x) v *= 1.005;  // 0.5 % strain: 5 x the elastic strain at a granite's peak
  const GapSummary s = find_gaps(g.x0, g.y0, g.x, g.y, kDx, 0.1);
  EXPECT_EQ(s.opened_pairs, 0);
  EXPECT_EQ(s.largest, 0);
}

TEST(FirstGap, ASplitAcrossTheGridIsOneSetOfItsOpenedPairs) {
  Grid g(10, 10);
  // the right half (columns 5..9) moves 0.2 dx to the right: a vertical gap between columns 4
  // and 5, opening the 10 orthogonal pairs across it and the 18 diagonal ones (each by
  // sqrt(1.2^2 + 1) - sqrt 2 = 0.148 dx > 0.1 dx)
  for (std::size_t k = 0; k < g.x.size(); ++k)
    if (g.x0[k] > 4.5 * kDx) g.x[k] += 0.2 * kDx;
  const GapSummary s = find_gaps(g.x0, g.y0, g.x, g.y, kDx, 0.1);
  EXPECT_EQ(s.opened_pairs, 28);
  EXPECT_EQ(s.largest, 28);
  EXPECT_EQ(s.sets, 1);
  // an opening threshold above both: nothing
  EXPECT_EQ(find_gaps(g.x0, g.y0, g.x, g.y, kDx, 0.25).opened_pairs, 0);
  // between the diagonal (0.148) and orthogonal (0.2) openings: the 10 orthogonal pairs,
  // a dx apart, still one set
  const GapSummary orthogonal = find_gaps(g.x0, g.y0, g.x, g.y, kDx, 0.17);
  EXPECT_EQ(orthogonal.opened_pairs, 10);
  EXPECT_EQ(orthogonal.largest, 10);
}

TEST(FirstGap, TwoShortGapsFarApartAreTwoSets) {
  Grid g(20, 10);
  // particle (2, 0) and particle (15, 9) pulled 0.3 dx away from their neighbours' side:
  // each opens the pairs to its left neighbour and its two left diagonals (fewer at an edge)
  for (std::size_t k = 0; k < g.x.size(); ++k) {
    const bool first = g.x0[k] > 1.5 * kDx && g.x0[k] < 2.5 * kDx && g.y0[k] < 0.5 * kDx;
    const bool second = g.x0[k] > 14.5 * kDx && g.x0[k] < 15.5 * kDx && g.y0[k] > 8.5 * kDx;
    if (first || second) g.x[k] += 0.3 * kDx;
  }
  const GapSummary s = find_gaps(g.x0, g.y0, g.x, g.y, kDx, 0.1);
  EXPECT_EQ(s.sets, 2);
  EXPECT_LT(s.largest, 5);  // neither is a gap of 5 pairs
}

TEST(DamageOnset, TheCentroidOfTheFirstDamagedParticles) {
  Grid g(40, 40);
  std::vector<double> damage(g.x0.size(), 0.0);
  // 49 particles in a 7 x 7 square centred on (30, 10) dx: not yet the onset of 50
  for (std::size_t k = 0; k < damage.size(); ++k)
    if (std::abs(g.x0[k] - 30 * kDx) < 3.5 * kDx && std::abs(g.y0[k] - 10 * kDx) < 3.5 * kDx)
      damage[k] = 1e-6;
  DamageOnset o = damage_onset(g.x0, g.y0, damage, 50);
  EXPECT_FALSE(o.found);
  EXPECT_EQ(o.particles, 49);
  // one more at (30, 24) dx: 50, the centroid moves up by 14 dx / 50
  damage[24 * 40 + 30] = 0.5;
  o = damage_onset(g.x0, g.y0, damage, 50);
  ASSERT_TRUE(o.found);
  EXPECT_EQ(o.particles, 50);
  EXPECT_NEAR(o.x, 30 * kDx, 1e-12);
  EXPECT_NEAR(o.y, (10 + 14.0 / 50) * kDx, 1e-12);
}

}  // namespace
}  // namespace rockfrac
