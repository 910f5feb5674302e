// Issue 10, acceptance 4 for the pair-sum options of docs/discretisation.md: every closed-form
// check of docs/verification.md (checks 3-7, tests/engine/closed_form_checks.h) with each
// option of solver.kernel_correction and solver.artificial_stress on, on the check's own
// discretisation (the paper's square lattice, h = dx). The tolerances are the checks' own;
// where an option fails one, the test asserts what was measured instead, and says so
// (docs/verification.md, "Discretisation options"). Paper resolution: label long.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/closed_form_checks.h"

namespace rockfrac {
namespace {

using testing::kPairOptions;
using testing::PairOptions;

// The options only, without the paper's plain SPH (its checks are the tests of issue 2).
template <class F>
void for_each_option(F&& check) {
  for (const PairOptions& o : kPairOptions)
    if (o.correction != KernelCorrection::none || o.artificial_stress != 0.0) {
      std::printf("[option] %s\n", o.label);
      check(o);
    }
}

TEST(KernelOptionChecks, TotalEnergyWithoutSmoothing) {
  for_each_option([](const PairOptions& o) {
    EXPECT_LT(testing::band_limited_energy_error(o), 1e-3) << o.label;
  });
}

TEST(KernelOptionChecks, LongitudinalPulseInANarrowStripTravelsAtTheBarSpeed) {
  for_each_option([](const PairOptions& o) {
    EXPECT_NEAR(testing::pulse_speed_error(1.0, o), 0.0, 0.03) << o.label;
  });
}

TEST(KernelOptionChecks, PrestressedSquareInRigidRotationKeepsItsPrincipalStresses) {
  for_each_option([](const PairOptions& o) {
    int checked = 0;
    EXPECT_LT(testing::rigid_rotation_principal_stress_error(checked, o), 0.01) << o.label;
    EXPECT_GT(checked, 200);
  });
}

TEST(KernelOptionChecks, BlockStressStrainSlopeIsYoungsModulus) {
  for_each_option([](const PairOptions& o) {
    EXPECT_NEAR(testing::block_slope_over_youngs_modulus(o), 1.0, 0.05) << o.label;
  });
}

TEST(KernelOptionChecks, BrazilianDiscCentreStressMatchesTheClosedForm) {
  for_each_option([](const PairOptions& o) {
    const testing::DiscCentre d = testing::disc_centre_stress(o);
    if (o.artificial_stress > 0.0) {
      // Fails check 7 (measured 1.173 and 1.196 with epsilon = 0.3): the artificial stress's
      // pair terms carry part of the tension across the centre, so sigma_xx there overshoots
      // 2P/piD (docs/discretisation.md, "Artificial stress").
      EXPECT_GT(d.sxx_ratio, 1.10) << o.label;
      EXPECT_LT(d.sxx_ratio, 1.25) << o.label;
    } else {
      EXPECT_NEAR(d.sxx_ratio, 1.0, 0.10) << o.label;
    }
    EXPECT_NEAR(d.syy_ratio, 1.0, 0.10) << o.label;
    EXPECT_NEAR(d.top_over_bottom, 1.0, 0.05) << o.label;
  });
}

// Checks 4-7 on a candidate discretisation, each printing its [measured] line for
// docs/verification.md. Check 4 runs at the candidate's h/dx, whose wider free-edge band slows
// the pulse (tolerance 3 % x h/dx, as
// ElasticWave.PulseInTheStripSlowsWithTheWidthOfTheEdgeBandAtWiderKernels).
void expect_checks_four_to_seven(const PairOptions& o) {
  EXPECT_NEAR(testing::pulse_speed_error(o.smoothing_length_ratio, o), 0.0,
              0.03 * o.smoothing_length_ratio)
      << o.label;
  int checked = 0;
  EXPECT_LT(testing::rigid_rotation_principal_stress_error(checked, o), 0.01) << o.label;
  EXPECT_GT(checked, 200) << o.label;
  EXPECT_NEAR(testing::block_slope_over_youngs_modulus(o), 1.0, 0.05) << o.label;
  const testing::DiscCentre d = testing::disc_centre_stress(o);
  EXPECT_NEAR(d.sxx_ratio, 1.0, 0.10) << o.label;
  EXPECT_NEAR(d.syy_ratio, 1.0, 0.10) << o.label;
  EXPECT_NEAR(d.top_over_bottom, 1.0, 0.05) << o.label;
}

// The same checks on the candidates for the default discretisation (issue 10 acceptance 4), at
// the paper's Courant number 0.3.
TEST(DiscretisationCandidateChecks, ClosedFormChecksThreeToSeven) {
  const double paper_energy_error = testing::band_limited_energy_error();  // square, h = dx
  for (const PairOptions& o : testing::kDiscretisationCandidates) {
    std::printf("[candidate] %s\n", o.label);
    // Fails check 3 (measured 1.34e-3 and 1.32e-3 against its 1e-3; the paper's lattice 7.7e-4):
    // asserted as measured, so that a change is noticed (docs/verification.md).
    const double energy = testing::band_limited_energy_error(o);
    EXPECT_GT(energy, 1.0e-3) << o.label;
    EXPECT_LT(energy, 2.0e-3) << o.label;
    // The excess is the time step's, not the discretisation's: dt = C h / c is 1.3 times the
    // paper's, and the leap-frog error is O(dt^2) (1.3^2 x 7.7e-4 = 1.30e-3). At the paper's
    // time step over the paper's time (C = 0.3 / 1.3, 1300 steps) the error is the paper's or
    // smaller (measured 7.65e-4 and 7.30e-4 against 7.70e-4).
    EXPECT_LE(testing::band_limited_energy_error(o, true), paper_energy_error) << o.label;
    expect_checks_four_to_seven(o);
  }
}

// Checks 3-7 of a discretisation at its own time step (C = 0.23 at h = 1.3 dx: the paper's time
// step), check 3 within its 1e-3 and no worse than the paper's lattice over its 1000 steps.
void expect_checks_three_to_seven_at_own_time_step(const PairOptions& o) {
  std::printf("[discretisation] %s\n", o.label);
  const double energy = testing::band_limited_energy_error(o);
  EXPECT_LT(energy, 1.0e-3);
  EXPECT_LE(energy, testing::band_limited_energy_error());  // square, h = dx, C = 0.3
  expect_checks_four_to_seven(o);
}

// The default discretisation (square, h = 1.3 dx, C = 0.23).
TEST(DefaultDiscretisationChecks, ClosedFormChecksThreeToSevenAtItsOwnTimeStep) {
  expect_checks_three_to_seven_at_own_time_step(testing::kDefaultDiscretisation);
}

// Check 4 is the one the default does worse than the paper's discretisation (-3.23 % against
// -2.18 % in the 8 mm strip, 20 particles across), by its wider band of truncated kernels
// along the free edges (2h deep). That gap is a resolution effect: at half the spacing both
// pulses are faster and the gap is smaller (measured -1.37 % and -2.02 %, a gap of 0.64
// against 1.05 points; at 0.1 mm -1.06 % and -1.51 %). And the check's closed form holds only
// in a thin strip: in one 32 mm wide, as wide as the pulse is long, both pulses run near the
// plate speed, 6.7 % above the bar's (measured +5.68 % and +4.87 %), so the paper's 0.0 % at
// 16 mm is the crossing from the bar to the plate, not an exact speed (docs/verification.md).
// Asserted as measured, so that a change is noticed.
TEST(DefaultDiscretisationChecks, PulseSpeedGapToThePapersIsTheFreeEdgesAndShrinksWithTheSpacing) {
  const PairOptions& o = testing::kDefaultDiscretisation;
  const double paper = testing::pulse_speed_error(1.0);
  const double paper_fine = testing::pulse_speed_error(1.0, {}, {.spacing = 0.2e-3});
  const double default_coarse = testing::pulse_speed_error(o.smoothing_length_ratio, o);
  const double default_fine =
      testing::pulse_speed_error(o.smoothing_length_ratio, o, {.spacing = 0.2e-3});
  EXPECT_LT(default_coarse, paper - 0.005) << "the default's wider edge band is slower";
  EXPECT_GT(paper_fine, paper + 0.005) << "the edge bands narrow with the spacing";
  EXPECT_GT(default_fine, default_coarse + 0.005);
  EXPECT_LT(paper_fine - default_fine, 0.75 * (paper - default_coarse)) << "the gap shrinks";
  EXPECT_GT(paper_fine - default_fine, 0.0);
  for (const PairOptions& wide : {PairOptions{.label = "paper: square, h = dx"}, o}) {
    EXPECT_GT(testing::pulse_speed_error(1.0, wide, {.width = 32e-3}), 0.04)
        << wide.label << ": a 32 mm strip is no longer a bar for an 8 mm pulse";
  }
}

// The hexagonal lattice at the same h and C (the default before the square lattice).
TEST(HexagonalDiscretisationChecks, ClosedFormChecksThreeToSevenAtItsOwnTimeStep) {
  expect_checks_three_to_seven_at_own_time_step(testing::kHexagonalDiscretisation);
}

// The same with the lattice-continuing platen ghosts: checks 6 and 7 are the ones the ghosts
// touch (the platens' block and disc); checks 3-5 have no platens.
TEST(HexagonalDiscretisationChecks, PlatenChecksSixAndSevenWithLatticeGhosts) {
  const PairOptions& o = testing::kHexagonalWithLatticeGhosts;
  EXPECT_NEAR(testing::block_slope_over_youngs_modulus(o), 1.0, 0.05) << o.label;
  const testing::DiscCentre d = testing::disc_centre_stress(o);
  std::printf("[measured] %s: disc centre sxx %.3f, syy %.3f, top / bottom %.3f\n", o.label,
              d.sxx_ratio, d.syy_ratio, d.top_over_bottom);
  EXPECT_NEAR(d.sxx_ratio, 1.0, 0.10) << o.label;
  EXPECT_NEAR(d.syy_ratio, 1.0, 0.10) << o.label;
  EXPECT_NEAR(d.top_over_bottom, 1.0, 0.05) << o.label;
}

}  // namespace
}  // namespace rockfrac
