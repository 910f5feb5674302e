// Acceptance 6 and 7 (issue 2): elastic uniaxial compression of the 50 x 30 mm block and the
// elastic Brazilian disc (D = 50 mm) between free-slip rigid platens (docs/engine.md §5.1-§5.5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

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

}  // namespace
}  // namespace rockfrac
