// Issue 4 at the paper's resolution (dx = h = 0.4 mm; label `long`, minutes each):
//   6. homogeneous material at 1 /s: block peak sigma_c within 10 %, disc 2P/(pi D) within
//      15 % of 0.903 sigma_t;
//   7. the polycrystal disc (default seed) at 1 /s fails by a crack along the loaded diameter:
//      most particles with D > 0.9 at the end lie within 5 mm of the vertical diameter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/engine/damage_fixtures.h"

namespace rockfrac {
namespace {

TEST(HomogeneousStrengthPaperResolution, CompressionBlockPeaksAtSigmaC) {
  const SimulationConfig c =
      testing::coarse_damage_config(SampleShape::block, LoadingTest::ucs, 1.0, 0.4e-3);
  const testing::FailureRecord r = testing::run_to_failure(c);
  std::printf("[measured] UCS peak %.2f MPa (sigma_c = 160 MPa), dx = 0.4 mm\n", r.strength / 1e6);
  EXPECT_NEAR(r.strength / 160e6, 1.0, 0.10);
}

TEST(HomogeneousStrengthPaperResolution, BrazilianDiscPeaksAtTheUtssPrediction) {
  const SimulationConfig c =
      testing::coarse_damage_config(SampleShape::disc, LoadingTest::brazilian, 1.0, 0.4e-3);
  const testing::FailureRecord r = testing::run_to_failure(c);
  const double expected = 10e6 / (1.0 + 3.0 / 16.0 / 1.75);  // docs/engine.md §7 item 7
  std::printf("[measured] Brazilian 2P/(pi D) %.3f MPa, UTSS prediction %.3f MPa, dx = 0.4 mm\n",
              r.strength / 1e6, expected / 1e6);
  EXPECT_NEAR(r.strength / expected, 1.0, 0.15);
}

TEST(PolycrystalDisc, SplitsAlongTheLoadedDiameterAtOnePerSecond) {
  SimulationConfig c;  // the default granite: polycrystal, Weibull scatter, utss_damage
  c.solver.material = "utss_damage";
  c.loading.strain_rate = 1.0;
  testing::Simulation sim(c);
  const testing::FailureRecord r = testing::run_to_failure(c, &sim);
  const double xc = 0.5 * (sim.model.sample_extent.x_min + sim.model.sample_extent.x_max);
  int damaged = 0, near_diameter = 0;
  for (int i = 0; i < sim.model.particle_count; ++i)
    if (sim.state.damage[i] > 0.9) {
      ++damaged;
      near_diameter += std::abs(sim.state.x[i] - xc) < 5e-3;
    }
  const double fraction = static_cast<double>(near_diameter) / damaged;
  std::printf("[measured] polycrystal disc at 1 /s: 2P/(pi D) = %.3f MPa; %d particles with "
              "D > 0.9, %.3f of them within 5 mm of the vertical diameter\n",
              r.strength / 1e6, damaged, fraction);
  EXPECT_GT(damaged, 100);  // a crack across the disc, not a few damaged points
  EXPECT_GT(fraction, 0.5);
}

}  // namespace
}  // namespace rockfrac
