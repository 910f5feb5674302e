// Acceptance 4 (issue 2): a longitudinal pulse in a long narrow strip with free lateral
// edges travels at the bar speed sqrt(E/rho) (docs/engine.md §7 item 5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/engine/closed_form_checks.h"

namespace rockfrac {
namespace {

using testing::pulse_speed_error;

TEST(ElasticWave, LongitudinalPulseInANarrowStripTravelsAtTheBarSpeed) {
  EXPECT_NEAR(pulse_speed_error(1.0), 0.0, 0.03);
}

// The same strip with the wider kernels of solver.smoothing_length_ratio (docs/discretisation.md).
// The error does NOT stay at h = dx's -2.2 %: the band of truncated kernels along each free edge
// is 2h wide, so more of the 20 particles across sit in it (measured -3.25 % at 1.3 dx, -4.15 %
// at 1.5 dx). The tolerance scales with that band: 3 % times h/dx.
TEST(ElasticWave, PulseInTheStripSlowsWithTheWidthOfTheEdgeBandAtWiderKernels) {
  for (double ratio : {1.3, 1.5}) {
    const double error = pulse_speed_error(ratio);
    EXPECT_LT(error, 0.0) << "the free edges soften the strip";
    EXPECT_NEAR(error, 0.0, 0.03 * ratio) << "h = " << ratio << " dx";
  }
}

}  // namespace
}  // namespace rockfrac
