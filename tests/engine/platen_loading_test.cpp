// Acceptance 6 and 7 (issue 2): elastic uniaxial compression of the 50 x 30 mm block and the
// elastic Brazilian disc (D = 50 mm) between free-slip rigid platens (docs/engine.md §5.1-§5.5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "engine/specimen/arrangement.h"
#include "tests/engine/closed_form_checks.h"

namespace rockfrac {
namespace {

using testing::homogeneous_config;
using testing::Simulation;

TEST(ElasticPlatenLoading, BlockStressStrainSlopeIsYoungsModulus) {
  EXPECT_NEAR(testing::block_slope_over_youngs_modulus(), 1.0, 0.05);
}

TEST(ElasticPlatenLoading, BrazilianDiscCentreStressMatchesTheClosedForm) {
  const testing::DiscCentre d = testing::disc_centre_stress();
  EXPECT_NEAR(d.sxx_ratio, 1.0, 0.10);
  EXPECT_NEAR(d.syy_ratio, 1.0, 0.10);
  EXPECT_NEAR(d.top_over_bottom, 1.0, 0.05);
}

TEST(ElasticPlatenLoading, OneMovingPlatenGivesStrainRateV0OverL) {
  SimulationConfig c = homogeneous_config(SampleShape::block, LoadingTest::ucs);
  c.loading.one_platen_moving = true;
  c.loading.strain_rate = 10.0;
  Simulation sim(c);
  // eps_dot = v0 / L with one moving platen: v0 = 10 /s * 0.03 m.
  EXPECT_NEAR(sim.model.platens.speed, 0.3, 1e-12);
  EXPECT_EQ(sim.model.platens.velocity(1, 1.0), 0.0);
  sim.run(2000);
  EXPECT_EQ(sim.state.platen_y[1], sim.model.platens.start_y[1]);
}

// --- The hexagonal lattice's platen ghosts (loading.platen_ghosts, docs/engine.md §5.4) --------

// The elastic 50 x 30 mm block at dx = 1 mm on the unrotated hexagonal lattice, h = 1.3 dx.
SimulationConfig hexagonal_block(PlatenGhosts ghosts) {
  SimulationConfig c = homogeneous_config(SampleShape::block, LoadingTest::ucs);
  c.lattice.spacing = 1e-3;
  c.lattice.arrangement = Arrangement::hexagonal;
  c.solver.smoothing_length_ratio = 1.3;
  c.solver.courant = 0.23;
  c.loading.strain_rate = 10.0;
  c.loading.platen_ghosts = ghosts;
  return c;
}

// With the lattice-continuing ghosts, reals and ghosts together are one hexagonal lattice at the
// start: every ghost's nearest item (real or ghost) is a lattice spacing a away, never closer.
TEST(HexagonalPlatenGhosts, ReadyTheNextRowsOfTheLattice) {
  Simulation sim(hexagonal_block(PlatenGhosts::lattice));
  sim.run(1);  // the ghosts of the first step (the particles have moved by < 1e-12 m)
  const int n = sim.model.particle_count;
  const std::vector<double>& x = sim.scratch.pair.x;
  const std::vector<double>& y = sim.scratch.pair.y;
  std::vector<int> items(n);
  for (int i = 0; i < n; ++i) items[i] = i;
  const std::vector<int>& ghosts = sim.scratch.ghosts.active;
  items.insert(items.end(), ghosts.begin(), ghosts.end());
  const double a = hexagonal_spacing(sim.model.spacing);
  double nearest_overall = 1e9, farthest_nearest = 0.0;
  for (const int g : ghosts) {
    double nearest = 1e9;
    for (const int k : items)
      if (k != g) nearest = std::min(nearest, std::hypot(x[g] - x[k], y[g] - y[k]));
    nearest_overall = std::min(nearest_overall, nearest);
    farthest_nearest = std::max(farthest_nearest, nearest);
  }
  std::printf("[measured] %zu ghosts: nearest item %.9f a to %.9f a\n", ghosts.size(),
              nearest_overall / a, farthest_nearest / a);
  ASSERT_GT(ghosts.size(), 100u);
  EXPECT_NEAR(nearest_overall / a, 1.0, 1e-6);
  EXPECT_NEAR(farthest_nearest / a, 1.0, 1e-6);
}

// The RMS of sigma_xx over the block against its mean |sigma_yy| at nominal strain 5e-4: zero
// for the uniaxial stress the free-slip platens impose on a continuum.
double lateral_stress_noise(PlatenGhosts ghosts) {
  Simulation sim(hexagonal_block(ghosts));
  do sim.run(1);
  while (read_platens(sim.model, sim.scratch).nominal_strain < 5e-4);
  double sum_sxx2 = 0.0, sum_syy = 0.0;
  for (int i = 0; i < sim.model.particle_count; ++i) {
    sum_sxx2 += sim.state.sxx[i] * sim.state.sxx[i];
    sum_syy += sim.state.syy[i];
  }
  const double n = sim.model.particle_count;
  return std::sqrt(sum_sxx2 / n) / std::abs(sum_syy / n);
}

// The plain mirror stacks two hexagonal rows over each other at the plane; the lattice it seeds
// carries a sigma_xx alternating from row to row, which in the granite's tensile crack channel
// (f_t ~ sigma_c / 75) cracks the rows at the platens long before the block's strength.
TEST(HexagonalPlatenGhosts, LeaveNoAlternatingLateralStress) {
  const double continued = lateral_stress_noise(PlatenGhosts::lattice);
  const double mirrored = lateral_stress_noise(PlatenGhosts::mirror);
  std::printf("[measured] RMS sigma_xx / |mean sigma_yy| at strain 5e-4: lattice ghosts %.4f, "
              "mirror %.4f\n", continued, mirrored);
  EXPECT_LT(continued, 0.005);
  EXPECT_GT(mirrored, 0.01);  // the test can tell
}

}  // namespace
}  // namespace rockfrac
