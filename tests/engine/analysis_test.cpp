// Fragments and cracks as connected sets (issue 7 definitions, engine/analysis.h).
#include <gtest/gtest.h>

#include "engine/analysis.h"
#include "tests/engine/engine_fixtures.h"

namespace rockfrac {
namespace {

testing::Simulation block() {
  return testing::Simulation(
      testing::homogeneous_config(SampleShape::block, LoadingTest::none));  // 125 x 75
}

TEST(Fragments, AnIntactBlockIsOneFragment) {
  testing::Simulation sim = block();
  const FragmentSummary f = find_fragments(sim.model, sim.state);
  EXPECT_EQ(f.fragments, 1);
  EXPECT_EQ(f.largest, 9375);
}

TEST(Fragments, AFullyDamagedBandSplitsTheBlockInTwo) {
  testing::Simulation sim = block();
  // One column of fully damaged particles at x = 20.2 mm: 50 columns left, 74 right.
  for (std::size_t i = 0; i < sim.state.size(); ++i)
    if (std::abs(sim.state.x[i] - 20.2e-3) < 1e-5) sim.state.damage[i] = 1.0;
  const FragmentSummary f = find_fragments(sim.model, sim.state);
  ASSERT_EQ(f.fragments, 2);
  EXPECT_EQ(f.sizes[0], 74 * 75);
  EXPECT_EQ(f.sizes[1], 50 * 75);
  EXPECT_EQ(largest_crack(sim.model, sim.state), 75);  // the band is one connected crack
}

TEST(Fragments, SmallPiecesAreBelowTheMinimumSize) {
  testing::Simulation sim = block();
  // Isolate a 2 x 2 corner by damaging the particles around it.
  for (std::size_t i = 0; i < sim.state.size(); ++i) {
    const double x = sim.state.x[i], y = sim.state.y[i];
    const bool ring = (x < 1.3e-3 && y < 36.3e-3) && !(x < 0.7e-3 && y < 35.7e-3);
    if (ring) sim.state.damage[i] = 1.0;
  }
  const FragmentSummary all = find_fragments(sim.model, sim.state, 0.99, 1);
  const FragmentSummary big = find_fragments(sim.model, sim.state, 0.99, 10);
  EXPECT_EQ(all.fragments, 2);
  EXPECT_EQ(all.sizes.back(), 4);
  EXPECT_EQ(big.fragments, 1);
}

TEST(Fragments, ADiagonalStaircaseCrackOneParticleWideSeparates) {
  testing::Simulation sim = block();  // 125 x 75: x = (i + 0.5) dx, y = 35 mm + j dx
  const double dx = sim.model.spacing;
  // Cracked particles on the diagonal i - j = 20 (8-connected through corners only).
  int cracked = 0;
  for (std::size_t i = 0; i < sim.state.size(); ++i) {
    const long col = std::lround(sim.state.x[i] / dx - 0.5);
    const long row = std::lround((sim.state.y[i] - 35e-3) / dx);  // first row at y = 35.0 mm
    if (col - row == 20) {
      sim.state.damage[i] = 1.0;
      ++cracked;
    }
  }
  ASSERT_EQ(cracked, 75);
  EXPECT_EQ(largest_crack(sim.model, sim.state), 75);  // one crack through the corners
  const FragmentSummary f = find_fragments(sim.model, sim.state);
  ASSERT_EQ(f.fragments, 2);
  EXPECT_EQ(f.particles_in_fragments, 9375 - 75);
}

TEST(Cracks, ScatteredDamageIsNotOneCrack) {
  testing::Simulation sim = block();
  EXPECT_EQ(largest_crack(sim.model, sim.state), 0);
  // Every 10th particle of a row cracked: isolated particles, each its own set.
  int cracked = 0;
  for (std::size_t i = 0; i < sim.state.size(); ++i)
    if (std::abs(sim.state.y[i] - 50.2e-3) < 1e-5 && (cracked++ % 10 == 0))
      sim.state.damage[i] = 0.995;
  EXPECT_EQ(largest_crack(sim.model, sim.state), 1);
  EXPECT_EQ(largest_crack(sim.model, sim.state, 0.999), 0);  // below the threshold
}

}  // namespace
}  // namespace rockfrac
