// Acceptance 6 and 7 (issue 2): elastic uniaxial compression of the 50 x 30 mm block and the
// elastic Brazilian disc (D = 50 mm) between free-slip rigid platens (docs/engine.md §5.1-§5.5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "tests/engine/engine_fixtures.h"

namespace rockfrac {
namespace {

using testing::homogeneous_config;
using testing::Simulation;

TEST(ElasticPlatenLoading, BlockStressStrainSlopeIsYoungsModulus) {
  SimulationConfig c = homogeneous_config(SampleShape::block, LoadingTest::ucs);
  c.loading.strain_rate = 10.0;
  Simulation sim(c);
  // Over 2e-4..1e-3, after the ramp (t0 = 2e-5 s ends at strain 1e-4).
  const double slope = testing::stress_strain_slope(sim, 2e-4, 1e-3);
  const double E = sim.model.youngs_modulus[0];
  std::printf("[measured] UCS slope %.2f GPa, E = %.2f GPa, error %.2f%%\n", slope / 1e9, E / 1e9,
              100 * (slope / E - 1));
  EXPECT_NEAR(slope / E, 1.0, 0.05);
}

TEST(ElasticPlatenLoading, BrazilianDiscCentreStressMatchesTheClosedForm) {
  SimulationConfig c = homogeneous_config(SampleShape::disc, LoadingTest::brazilian);
  c.loading.strain_rate = 10.0;
  Simulation sim(c);
  const Model& m = sim.model;
  // Load established: nominal strain 5e-4, five ramp times and ~13 wave transits in.
  PlatenReading r;
  do {
    sim.run(1);
    r = read_platens(m, sim.scratch);
  } while (r.nominal_strain < 5e-4);
  const double xc = 0.5 * (m.sample_extent.x_min + m.sample_extent.x_max);
  const double yc = 0.5 * (sim.state.platen_y[0] + sim.state.platen_y[1]);
  double sxx = 0, syy = 0;
  int count = 0;
  for (int i = 0; i < m.particle_count; ++i)
    if (std::hypot(sim.state.x[i] - xc, sim.state.y[i] - yc) < 2e-3) {
      sxx += sim.state.sxx[i];
      syy += sim.state.syy[i];
      ++count;
    }
  sxx /= count;
  syy /= count;
  const double D = m.loaded_width, P = r.force_average;
  const double expected_sxx = 2 * P / (std::numbers::pi * D);  // tension at the centre
  const double expected_syy = -6 * P / (std::numbers::pi * D);
  std::printf("[measured] centre sxx/(2P/piD) = %.4f, syy/(-6P/piD) = %.4f, Ptop/Pbot = %.4f\n",
              sxx / expected_sxx, syy / expected_syy, r.force_top / r.force_bottom);
  EXPECT_NEAR(sxx / expected_sxx, 1.0, 0.10);
  EXPECT_NEAR(syy / expected_syy, 1.0, 0.10);
  EXPECT_NEAR(r.force_top / r.force_bottom, 1.0, 0.05);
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

}  // namespace
}  // namespace rockfrac
