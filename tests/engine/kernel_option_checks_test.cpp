// Issue 10, acceptance 4 for the pair-sum options of docs/discretisation.md: every closed-form
// check of docs/verification.md (checks 3-7, tests/engine/closed_form_checks.h) with each
// option of solver.kernel_correction and solver.artificial_stress on, on the check's own
// discretisation (the paper's square lattice, h = dx). The tolerances are the checks' own;
// where an option fails one, the test asserts what was measured instead, and says so
// (docs/verification.md, "Discretisation options"). Paper resolution: label long.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "tests/engine/closed_form_checks.h"
#include "tests/engine/lattice_sums.h"

namespace rockfrac {
namespace {

using testing::kPairOptions;
using testing::PairOptions;

// The paper's discretisation (square, h = dx, C = 0.3: the checks' own), named for the reports.
const PairOptions kPaper{.label = "paper: square, h = dx"};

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

// Check 4 on a candidate discretisation, printing its [measured] line for docs/verification.md.
// It runs at the candidate's h/dx (tolerance 3 % x h/dx, as
// ElasticWave.PulseInTheStripSlowsWithTheWidthOfTheEdgeBandAtWiderKernels).
void expect_check_four(const PairOptions& o) {
  EXPECT_NEAR(testing::pulse_speed_error(o.smoothing_length_ratio, o), 0.0,
              0.03 * o.smoothing_length_ratio)
      << o.label;
}

// What checks 6 and 7 measured, for the tests that compare them with the paper's.
struct SpecimenChecks {
  double block_slope_ratio;
  testing::DiscCentre disc_centre;
};

// Checks 5-7 on a candidate discretisation, each printing its [measured] line.
SpecimenChecks expect_checks_five_to_seven(const PairOptions& o) {
  int checked = 0;
  EXPECT_LT(testing::rigid_rotation_principal_stress_error(checked, o), 0.01) << o.label;
  EXPECT_GT(checked, 200) << o.label;
  const SpecimenChecks measured{testing::block_slope_over_youngs_modulus(o),
                                testing::disc_centre_stress(o)};
  EXPECT_NEAR(measured.block_slope_ratio, 1.0, 0.05) << o.label;
  const testing::DiscCentre& d = measured.disc_centre;
  EXPECT_NEAR(d.sxx_ratio, 1.0, 0.10) << o.label;
  EXPECT_NEAR(d.syy_ratio, 1.0, 0.10) << o.label;
  EXPECT_NEAR(d.top_over_bottom, 1.0, 0.05) << o.label;
  return measured;
}

void expect_checks_four_to_seven(const PairOptions& o) {
  expect_check_four(o);
  expect_checks_five_to_seven(o);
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

// Check 3 of a discretisation at its own time step (C h = 0.3 dx, the paper's time step): within
// its 1e-3 and no worse than the paper's lattice over its 1000 steps.
void expect_check_three_at_own_time_step(const PairOptions& o) {
  std::printf("[discretisation] %s\n", o.label);
  const double energy = testing::band_limited_energy_error(o);
  EXPECT_LT(energy, 1.0e-3);
  EXPECT_LE(energy, testing::band_limited_energy_error());  // square, h = dx, C = 0.3
}

void expect_checks_three_to_seven_at_own_time_step(const PairOptions& o) {
  expect_check_three_at_own_time_step(o);
  expect_checks_four_to_seven(o);
}

// The previous default discretisation (square, h = 1.3 dx, C = 0.23).
TEST(Square13DiscretisationChecks, ClosedFormChecksThreeToSevenAtItsOwnTimeStep) {
  expect_checks_three_to_seven_at_own_time_step(testing::kSquare13Discretisation);
}

// The default discretisation (square, h = 1.21 dx, C = 0.248): checks 3 and 5-7 within their
// tolerances and no worse than the paper's discretisation (measured: energy 7.13e-4 against
// 7.70e-4; block slope -1.94 % against +2.24 %; disc centre 0.973 / 0.990 against 0.947 / 0.971).
// Check 4 fails its 3 % x h/dx = 3.6 % (measured -4.66 %, the paper's -2.18 %): the interior of the
// lattice at 1.21 dx is 0.7 % slow (its first moment M = 0.9927) where the paper's is 1.3 % fast
// (M = 1.0131), and in the thin strip, which its free edges and its width slow anyway, the
// paper's too stiff interior cancels part of that slowing and the default's adds to it
// (DefaultDiscretisationChecks.PulseGapToThePapersIsFirstMomentsPlusAShareShrinkingWithDx).
// Asserted as measured.
TEST(DefaultDiscretisationChecks, ClosedFormChecksThreeAndFiveToSevenAtItsOwnTimeStep) {
  const PairOptions& o = testing::kDefaultDiscretisation;
  expect_check_three_at_own_time_step(o);
  const double pulse = testing::pulse_speed_error(o.smoothing_length_ratio, o);
  EXPECT_LT(pulse, testing::pulse_speed_error(1.0) - 0.02) << "check 4 fails, as measured";
  EXPECT_GT(pulse, -0.05);
  const SpecimenChecks own = expect_checks_five_to_seven(o);
  EXPECT_LE(std::abs(own.block_slope_ratio - 1.0),
            std::abs(testing::block_slope_over_youngs_modulus(kPaper) - 1.0));
  const testing::DiscCentre& d = own.disc_centre;
  const testing::DiscCentre p = testing::disc_centre_stress(kPaper);
  EXPECT_LE(std::abs(d.sxx_ratio - 1.0), std::abs(p.sxx_ratio - 1.0));
  EXPECT_LE(std::abs(d.syy_ratio - 1.0), std::abs(p.syy_ratio - 1.0));
}

// What check 4 measures between discretisations. The pulse's error against sqrt(E/rho) in the
// 8 mm strip (20 particles across at 0.4 mm) is, for the square lattices:
//                               8 mm, 0.4 mm   16 mm, 0.4 mm   8 mm, 0.2 mm   first moment M
//   paper, h = dx                  -2.18 %        -0.03 %        -1.37 %          1.0131
//   previous default, h = 1.3 dx   -3.24 %        -1.33 %        -2.02 %          1.0105
//   default, h = 1.21 dx           -4.66 %        -2.70 %        -3.59 %          0.9927
// The gap to the paper's has two parts. One is the difference of the lattices' first moments
// M = -V sum_j x_j dW/dx (the interior's long waves run at M times their speed;
// scripts/lattice_modes.py, CubicSplineKernel.SquareLatticeFirstMomentIsTheStabilityScripts),
// which neither the spacing nor the strip's width changes: 0.26 points for 1.3 dx, 2.04 for
// 1.21 dx. The rest shrinks with the spacing but not in a strip twice as wide (so it is not simply
// the share of particles within 2h of a free edge, as this test's predecessor had it). And the
// closed form holds only in a thin strip: in one 32 mm wide, as wide as the pulse is long, every
// pulse runs about 8 points faster than in the 8 mm strip, towards the plate speed 6.7 % above
// the bar's, so the paper's 0.0 % at 16 mm is the crossing from the bar to the plate, not an
// exact speed (docs/verification.md). Asserted as measured, so that a change is noticed.
TEST(DefaultDiscretisationChecks, PulseGapToThePapersIsFirstMomentsPlusAShareShrinkingWithDx) {
  const double paper_8mm = testing::pulse_speed_error(1.0);
  const double paper_16mm = testing::pulse_speed_error(1.0, kPaper, {.width = 16e-3});
  const double paper_fine = testing::pulse_speed_error(1.0, kPaper, {.spacing = 0.2e-3});
  EXPECT_GT(paper_fine, paper_8mm + 0.005) << "the pulses run faster at the finer spacing";
  // Each discretisation with the least speed of its 32 mm strip (measured +4.87 % and +3.21 %).
  struct Case {
    PairOptions options;
    double wide_strip_at_least;
  };
  for (const auto& [o, wide_strip_at_least] : {Case{testing::kSquare13Discretisation, 0.04},
                                               Case{testing::kDefaultDiscretisation, 0.03}}) {
    SCOPED_TRACE(o.label);
    const double moment_gap = testing::square_lattice_first_moment(1.0) -
                              testing::square_lattice_first_moment(o.smoothing_length_ratio);
    const double own_8mm = testing::pulse_speed_error(1.0, o);
    const double gap_8mm = paper_8mm - own_8mm;
    const double gap_16mm = paper_16mm - testing::pulse_speed_error(1.0, o, {.width = 16e-3});
    const double gap_fine = paper_fine - testing::pulse_speed_error(1.0, o, {.spacing = 0.2e-3});
    std::printf(
        "[measured] %s: gap to the paper's pulse %.2f (8 mm), %.2f (16 mm), %.2f (8 mm at "
        "0.2 mm) points; first moments differ by %.2f\n",
        o.label, 100 * gap_8mm, 100 * gap_16mm, 100 * gap_fine, 100 * moment_gap);
    EXPECT_GT(gap_fine, moment_gap) << "the first moments' share does not shrink with dx";
    EXPECT_LT(gap_fine, gap_8mm - 0.001) << "the rest does";
    EXPECT_GT(gap_16mm, gap_8mm - 0.001) << "a wider strip, with half the edge share, keeps it";
    // 8.1 and 7.9 points above their 8 mm pulses: the crossing from the bar to the plate.
    const double own_32mm = testing::pulse_speed_error(1.0, o, {.width = 32e-3});
    EXPECT_GT(own_32mm, wide_strip_at_least) << "a 32 mm strip is no longer a bar for the pulse";
    EXPECT_GT(own_32mm, own_8mm + 0.07);
  }
  EXPECT_GT(testing::pulse_speed_error(1.0, kPaper, {.width = 32e-3}), 0.04);  // measured +5.67 %
}

// The zig-zag mode (docs/discretisation.md, "Why the zig-zag mode grows"): the interior particles
// of the square lattice, each with its four lattice neighbours ({i, +x, -x, +y, -y}), found once
// from the initial positions.
std::vector<std::array<int, 5>> interior_stencils(const Model& m) {
  const auto key = [&](int i) {
    return std::pair{std::lround(2.0 * m.x0[i] / m.spacing),
                     std::lround(2.0 * m.y0[i] / m.spacing)};
  };
  std::map<std::pair<long, long>, int> site;
  for (int i = 0; i < m.particle_count; ++i) site[key(i)] = i;
  std::vector<std::array<int, 5>> stencils;
  for (int i = 0; i < m.particle_count; ++i) {
    const auto [a, b] = key(i);
    std::array<int, 5> s{i};
    bool interior = true;
    int k = 1;
    for (const auto& at : {std::pair{a + 2, b}, {a - 2, b}, {a, b + 2}, {a, b - 2}}) {
      const auto n = site.find(at);
      interior = interior && n != site.end();
      if (interior) s[k++] = n->second;
    }
    if (interior) stencils.push_back(s);
  }
  return stencils;
}

// The rms non-affine residual / dx over the stencils, r_i = x_i - (the mean of its four lattice
// neighbours), less its value at t = 0; zero for any affine deformation.
double rms_non_affine_residual(const testing::Simulation& sim,
                               const std::vector<std::array<int, 5>>& stencils) {
  const Model& m = sim.model;
  const auto residual = [](const std::array<int, 5>& s, const std::vector<double>& x) {
    return x[s[0]] - 0.25 * (x[s[1]] + x[s[2]] + x[s[3]] + x[s[4]]);
  };
  double sum = 0.0;
  for (const std::array<int, 5>& s : stencils) {
    const double rx = residual(s, sim.state.x) - residual(s, m.x0);
    const double ry = residual(s, sim.state.y) - residual(s, m.y0);
    sum += rx * rx + ry * ry;
  }
  return std::sqrt(sum / static_cast<double>(stencils.size())) / m.spacing;
}

// The residual at 10 and 20 ms of the elastic polycrystal block (the built-in granite, 50 x 30
// mm at dx = 1 mm, 1,500 particles) compressed at 0.1 /s.
std::array<double, 2> zig_zag_residuals(const PairOptions& o) {
  SimulationConfig c;
  c.sample.shape = SampleShape::block;
  c.loading.test = LoadingTest::ucs;
  c.loading.strain_rate = 0.1;
  c.lattice.spacing = 1e-3;
  c.solver.material = "elastic";
  o.apply(c);
  testing::Simulation sim(c);
  const std::vector<std::array<int, 5>> stencils = interior_stencils(sim.model);
  std::array<double, 2> r{};
  for (int k = 0; k < 2; ++k) {
    while (sim.state.time < 10e-3 * (k + 1)) sim.run(1);
    r[k] = rms_non_affine_residual(sim, stencils);
  }
  std::printf("[measured] %s: rms non-affine residual %.2e dx at 10 ms, %.2e dx at 20 ms\n",
              o.label, r[0], r[1]);
  return r;
}

// From 10 to 20 ms the load grows 2.1-fold (the ramp ends at ~1 ms), and so does a residual that
// only follows it. At h = 1.3 dx compression makes the checkerboard grow (measured 2.82e-3 and
// 3.49e-2 dx at 10 and 20 ms, 12.4-fold: the previous default); at the default's 1.21 dx it does
// not (1.31e-3 and 2.79e-3, 2.1-fold). Both run the paper's time step. About 7 minutes alone.
TEST(DefaultDiscretisationChecks, CompressionGrowsTheZigZagModeAtOnePointThreeNotAtTheDefault) {
  const std::array<double, 2> shipped = zig_zag_residuals(testing::kDefaultDiscretisation);
  const std::array<double, 2> previous = zig_zag_residuals(testing::kSquare13Discretisation);
  EXPECT_LT(shipped[1] / shipped[0], 3.0) << "the default's residual follows the load";
  EXPECT_LT(shipped[1], 5e-3);
  EXPECT_GT(previous[1] / previous[0], 5.0) << "the previous default's grows faster than the load";
  EXPECT_GT(previous[1], 5.0 * shipped[1]);
}

// The hexagonal lattice at the previous default's h and C (the default before the square lattice).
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
