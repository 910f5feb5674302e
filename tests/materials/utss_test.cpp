// The UTSS criterion and the return of docs/materials.md §1.1-§1.6 as pure functions (utss.h).
#include "engine/materials/utss.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace rockfrac::utss {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMPa = 1.0e6;

// docs/materials.md §1.6 sample material: alpha = 1/16, b = 0.75, sigma_t = 10, sigma_c = 160 MPa,
// B_f = 0.8, M_f = 0.6.
Surfaces sample_surfaces() { return {TwinShear(1.0 / 16.0, 0.75), 0.8, 0.6}; }
PointStrength sample_strength() { return {10.0 * kMPa, 160.0 * kMPa}; }

PlaneStress random_stress(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> decade(5.0, 9.0);
  const double scale = std::pow(10.0, decade(rng));
  return {scale * unit(rng), scale * unit(rng), scale * unit(rng)};
}

double stress_scale(const PrincipalStresses& s) { return std::max(std::abs(s.s1), std::abs(s.s3)); }

TEST(PlaneStressInvariants, PrincipalTripleIncludesZeroAndIsSorted) {
  // sxx = 30, syy = -10, sxy = 0 -> in-plane 30, -10, plus the out-of-plane 0 in the middle.
  const Invariants inv = invariants({30.0, -10.0, 0.0});
  EXPECT_DOUBLE_EQ(inv.principal.s1, 30.0);
  EXPECT_DOUBLE_EQ(inv.principal.s2, 0.0);
  EXPECT_DOUBLE_EQ(inv.principal.s3, -10.0);
  EXPECT_DOUBLE_EQ(inv.mean_stress, 20.0 / 3.0);
  EXPECT_DOUBLE_EQ(inv.pressure, -20.0 / 3.0);
  // J2 = R^2 + sbar^2/3 with R = 20, sbar = 10.
  EXPECT_NEAR(inv.j2, 400.0 + 100.0 / 3.0, 1e-12);
  // Meridians: uniaxial tension theta = 0, uniaxial compression theta = pi/3.
  EXPECT_NEAR(lode_angle(principal_stresses({5.0, 0.0, 0.0})), 0.0, 1e-15);
  EXPECT_NEAR(lode_angle(principal_stresses({-5.0, 0.0, 0.0})), kPi / 3.0, 1e-15);
  // Pure shear (tau, 0, -tau): theta = pi/6.
  EXPECT_NEAR(lode_angle(principal_stresses({0.0, 0.0, 7.0})), kPi / 6.0, 1e-15);
  EXPECT_NEAR(von_mises({3.0, -4.0, 2.0}),
              std::sqrt(3.0 * second_invariant(principal_stresses({3.0, -4.0, 2.0}))), 1e-12);
}

// Acceptance 1: the invariant form equals the principal form on 100,000 random states within
// 1e-9 relative to the stress magnitude max|s_k| (the form is a difference of stresses, so it
// can be near 0 where a plain relative error is meaningless).
TEST(TwinShearCriterion, InvariantFormEqualsPrincipalFormOnRandomStates) {
  std::mt19937_64 rng(4201);
  std::uniform_real_distribution<double> alpha_dist(0.02, 1.0);
  std::uniform_real_distribution<double> b_dist(0.0, 1.0);
  double worst = 0.0;
  double worst_equivalent = 0.0;
  for (int n = 0; n < 100000; ++n) {
    const TwinShear shape(alpha_dist(rng), b_dist(rng));
    const PlaneStress s = random_stress(rng);
    const Invariants inv = invariants(s);
    const double principal = shape.principal_form(inv.principal);
    const double invariant = shape.invariant_form(inv.mean_stress, inv.j2, inv.lode_angle);
    const double scale = stress_scale(inv.principal);
    worst = std::max(worst, std::abs(invariant - principal) / scale);
    // The theta-free equivalent stress of the return is sqrt(J2) g(theta).
    const double equivalent = std::sqrt(inv.j2) * shape.lode_factor(inv.lode_angle);
    worst_equivalent = std::max(
        worst_equivalent, std::abs(shape.equivalent_stress(inv.principal) - equivalent) / scale);
  }
  RecordProperty("max_relative_difference", testing::PrintToString(worst));
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_equivalent, 1e-9);
}

// The random states almost never lie exactly on a meridian or on theta_b: check those too.
TEST(TwinShearCriterion, InvariantFormEqualsPrincipalFormOnMeridiansAndBranchBoundary) {
  for (const double alpha : {0.02, 1.0 / 16.0, 0.3, 1.0}) {
    for (const double b : {0.0, 0.5, 0.75, 1.0}) {
      const TwinShear shape(alpha, b);
      // theta_b: s2 = (s1 + alpha s3)/(1 + alpha) with s3 = 0 < s2 < s1 in-plane.
      const double s1 = 1.0 + alpha, s2 = 1.0;
      std::vector<PlaneStress> states = {{1, 0, 0}, {-1, 0, 0},  {-1, -1, 0}, {1, 1, 0},
                                         {0, 0, 1}, {s1, s2, 0}, {1, -3, 0}};
      for (const PlaneStress& s : states) {
        const Invariants inv = invariants(s);
        EXPECT_NEAR(shape.invariant_form(inv.mean_stress, inv.j2, inv.lode_angle),
                    shape.principal_form(inv.principal), 1e-12)
            << "alpha " << alpha << " b " << b << " state " << s.sxx << "," << s.syy;
      }
      EXPECT_NEAR(lode_angle(principal_stresses({s1, s2, 0})), shape.lode_boundary(), 1e-12);
    }
  }
}

// docs/materials.md §1.2: g continuous at theta_b, 0.656114 on both sides for alpha = 1/16, b =
// 0.75 (quoted to 6 decimals, hence 5e-7); continuous for any alpha and b to rounding (1e-12).
TEST(TwinShearCriterion, LodeFactorIsContinuousAtTheBranchBoundary) {
  const TwinShear sample(1.0 / 16.0, 0.75);
  const double theta_b = sample.lode_boundary();
  EXPECT_NEAR(sample.lode_factor(theta_b), 0.656114, 5e-7);
  EXPECT_NEAR(sample.lode_factor(std::nextafter(theta_b, 1.0)), 0.656114, 5e-7);
  for (const double alpha : {0.02, 0.1, 0.5, 1.0})
    for (const double b : {0.0, 0.3, 1.0}) {
      const TwinShear shape(alpha, b);
      const double t = shape.lode_boundary();
      EXPECT_NEAR(shape.lode_factor(t), shape.lode_factor(std::nextafter(t, 1.0)), 1e-12);
    }
  // alpha = 1: theta_b = 30 degrees (docs/materials.md §1.2).
  EXPECT_NEAR(TwinShear(1.0, 0.5).lode_boundary(), kPi / 6.0, 1e-15);
}

// Meridians and Lode shape (docs/materials.md §1.2): uniaxial tension and compression on the
// surface, L(pi/3) = 1, L(0) = K = (1 + 2 alpha)/(2 + alpha); exact to rounding.
TEST(TwinShearCriterion, MeridiansReproduceUniaxialStrengths) {
  const TwinShear shape(1.0 / 16.0, 0.75);
  const double st = 10.0 * kMPa, sc = 160.0 * kMPa;
  EXPECT_NEAR(shape.tensile_meridian(st, -st / 3.0), st / std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(shape.compressive_meridian(st, sc / 3.0), sc / std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(shape.lode_shape(kPi / 3.0), 1.0, 1e-14);
  EXPECT_NEAR(shape.lode_shape(0.0), (1.0 + 2.0 / 16.0) / (2.0 + 1.0 / 16.0), 1e-14);
  EXPECT_NEAR(shape.principal_form(principal_stresses({st, 0, 0})), st, 1e-6);
  EXPECT_NEAR(shape.principal_form(principal_stresses({-sc, 0, 0})), st, 1e-6);
}

// The theta-free g-scaled strength of the return equals g(theta) Y(p_c, theta, D) of 4.4.
TEST(DamagedSurfaces, ScaledStrengthEqualsLodeFactorTimesStrength) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Surfaces m = sample_surfaces();
  const PointStrength p = sample_strength();
  for (int n = 0; n < 10000; ++n) {
    const double p_c = (u(rng) * 1.2 - 0.2) * p.sigma_c;
    const double theta = u(rng) * kPi / 3.0;
    const double damage = u(rng);
    const double expected =
        m.shape().lode_factor(theta) * current_strength(m, p, p_c, theta, damage);
    EXPECT_NEAR(scaled_strength(m, p, p_c, damage), expected, 1e-12 * p.sigma_c);
  }
}

// The pow()-free lower bound of the fractured cap used by the elastic test: below the cap
// and within 1.48% of it for every M_f (the chord gap of x^M on [2^e, 2^(e+1)], largest at
// M_f = 0.5), 0 outside 2^-64 <= x < 2^16.
TEST(DamagedSurfaces, FracturedCapLowerBoundIsTightAndBelow) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst_gap = 0.0;
  for (int n = 0; n < 100000; ++n) {
    const Surfaces m(TwinShear(0.02 + 0.5 * u(rng), u(rng)), 0.2 + u(rng), 0.01 + 0.98 * u(rng));
    const double x = std::pow(10.0, -19.0 + 23.0 * u(rng));
    const double cap = m.fractured_cap(x);
    const double bound = m.fractured_cap_lower_bound(x);
    ASSERT_LE(bound, cap) << "x " << x << " M " << m.fractured_M();
    worst_gap = std::max(worst_gap, 1.0 - bound / cap);
  }
  EXPECT_LT(worst_gap, 0.0149);  // analytic maximum 0.014829 (M_f = 0.5)
  EXPECT_GT(worst_gap, 0.010);   // the bound is a chord, not the cap itself
  const Surfaces m = sample_surfaces();
  EXPECT_EQ(m.fractured_cap_lower_bound(std::ldexp(1.0, 16)), 0.0);
  EXPECT_EQ(m.fractured_cap_lower_bound(std::ldexp(1.0, -65)), 0.0);
  EXPECT_EQ(m.fractured_cap_lower_bound(-1.0), 0.0);
}

// The elastic test of the return agrees with q <= g Y (4.4) decided exactly, on random states
// concentrated near the surface (q within +-3% of g Y) and at D in {0, 1, random}.
TEST(DamagedSurfaces, AdmissibilityTestEqualsExactComparison) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Surfaces m = sample_surfaces();
  const PointStrength p = sample_strength();
  int admissible = 0;
  for (int n = 0; n < 100000; ++n) {
    const double p_c = (1.2 * u(rng) - 0.05) * p.sigma_c;
    const double pick = u(rng);
    const double damage = pick < 0.2 ? 0.0 : (pick < 0.4 ? 1.0 : u(rng));
    const double strength = scaled_strength(m, p, p_c, damage);
    const double q = strength * (0.97 + 0.06 * u(rng));
    const bool exact = q <= strength;
    ASSERT_EQ(is_admissible(m, p, damage, q, p_c), exact)
        << "p_c " << p_c << " D " << damage << " q/gY " << q / strength;
    admissible += exact;
  }
  EXPECT_GT(admissible, 40000);
  EXPECT_LT(admissible, 60000);
}

// docs/materials.md §1.3: fully fractured residual uniaxial compressive strength
// (B_f/3^M_f)^(1/(1-M_f)) sigma_c = 0.1102 sigma_c = 17.63 MPa at the defaults.
TEST(DamagedSurfaces, ResidualUniaxialStrengthLiesOnTheFracturedSurface) {
  const Surfaces m = sample_surfaces();
  const PointStrength p = sample_strength();
  const double q = residual_uniaxial_strength(m, p);
  EXPECT_NEAR(q / p.sigma_c, 0.1102, 5e-5);  // 0.11016..., quoted to 4 digits
  // On the fractured surface: sqrt(J2) = q/sqrt3 at p_c = q/3, theta = pi/3.
  EXPECT_NEAR(fractured_strength(m, p, q / 3.0, kPi / 3.0), q / std::sqrt(3.0), 1e-6);
  // No fractured strength in tension (p_c < 0).
  EXPECT_EQ(fractured_strength(m, p, -1.0 * kMPa, 0.3), 0.0);
}

// Softening area (utss.h): int_0^1 (1-D)/(1-cD) dD, c = (1-alpha)/3, against its closed
// form 1/c + (1 - 1/c)(-ln(1-c))/c; linear softening (0.5) at alpha = 1.
TEST(DamageLaw, SofteningAreaMatchesTheClosedForm) {
  for (double alpha : {1.0 / 16.0, 0.1, 0.5, 0.9}) {
    const double c = (1.0 - alpha) / 3.0;
    const double closed = 1.0 / c + (1.0 - 1.0 / c) * -std::log(1.0 - c) / c;
    EXPECT_NEAR(softening_area(alpha), closed, 1e-13);
  }
  EXPECT_NEAR(softening_area(1.0 / 16.0), 0.5622, 1e-4);
  EXPECT_DOUBLE_EQ(softening_area(1.0), 0.5);
}

// docs/materials.md §1.4 numbers: the crack band 30 N/m / (2 A sigma_t h), A = 0.5622 the softening
// area, = 6.671e-3 (the specification's linear-softening 30 / (10 MPa 0.4 mm) = 7.5e-3, divided by
// 2A = 1.124); D1 term in uniaxial compression at the peak p_c = sigma_c/3:
// 0.02 (1/3 + 1/16) = 7.917e-3; the floor where the bracket is <= 0. Exact formulas.
TEST(DamageLaw, FailureStrainNumbers) {
  const PointStrength p = sample_strength();
  const double floor = crack_band_failure_strain(30.0, p.sigma_t, 0.4e-3, 1.0 / 16.0);
  EXPECT_NEAR(floor, 7.5e-3 / (2.0 * softening_area(1.0 / 16.0)), 1e-15);
  EXPECT_NEAR(floor, 6.671e-3, 1e-6);
  const DamageLaw law{0.02, 1.0};
  EXPECT_NEAR(failure_strain(law, p, floor, p.sigma_c / 3.0), 0.02 * (1.0 / 3.0 + 1.0 / 16.0),
              1e-15);
  EXPECT_EQ(failure_strain(law, p, floor, -p.sigma_t), floor);
  EXPECT_EQ(failure_strain(law, p, floor, -2.0 * p.sigma_t), floor);
  EXPECT_EQ(failure_strain(law, p, floor, 0.0), floor);  // 0.02/16 = 1.25e-3 < floor
}

// docs/materials.md §1.5: positive principal stresses removed, directions and negative ones kept.
TEST(TensionCut, RemovesOnlyPositivePrincipalStresses) {
  const PlaneStress compressive{-10.0, -20.0, 3.0};
  const PlaneStress kept = cut_principal_tension(compressive);
  EXPECT_EQ(kept.sxx, compressive.sxx);
  EXPECT_EQ(kept.syy, compressive.syy);
  EXPECT_EQ(kept.sxy, compressive.sxy);

  const PlaneStress mixed{10.0, -20.0, 5.0};
  const PlaneStress cut = cut_principal_tension(mixed);
  const PrincipalStresses before = principal_stresses(mixed);
  const PrincipalStresses after = principal_stresses(cut);
  EXPECT_NEAR(after.s1, 0.0, 1e-12);
  EXPECT_NEAR(after.s2, 0.0, 1e-12);
  EXPECT_NEAR(after.s3, before.s3, 1e-12);  // the compressive principal value survives
  // Same principal axes: tan(2 phi) = 2 sxy/(sxx - syy) unchanged.
  EXPECT_NEAR(std::atan2(2.0 * cut.sxy, cut.sxx - cut.syy),
              std::atan2(2.0 * mixed.sxy, mixed.sxx - mixed.syy), 1e-12);

  const PlaneStress biaxial_tension = cut_principal_tension({3.0, 4.0, 1.0});
  EXPECT_EQ(biaxial_tension.sxx, 0.0);
  EXPECT_EQ(biaxial_tension.syy, 0.0);
  EXPECT_EQ(biaxial_tension.sxy, 0.0);
}

// docs/materials.md §1.6 sample numbers with the sample material, through the whole return
// (cut + check + k). Relative 1e-12: these are closed-form returns.
TEST(ProportionalReturn, SectionFourSevenSampleNumbers) {
  const Surfaces m = sample_surfaces();
  const PointStrength p = sample_strength();
  const double E = 69.0e9;
  const auto returned = [&](double damage, PlaneStress trial) {
    return return_to_surface(m, p, damage, E, trial).stress;
  };
  EXPECT_NEAR(returned(0.0, {20 * kMPa, 0, 0}).sxx, 10 * kMPa, 1e-12 * 10 * kMPa);
  EXPECT_NEAR(returned(0.0, {-400 * kMPa, 0, 0}).sxx, -160 * kMPa, 1e-12 * 160 * kMPa);
  const PlaneStress biaxial = returned(0.0, {-400 * kMPa, -400 * kMPa, 0});
  EXPECT_NEAR(biaxial.sxx, -160 * kMPa, 1e-12 * 160 * kMPa);
  EXPECT_NEAR(biaxial.syy, -160 * kMPa, 1e-12 * 160 * kMPa);
  EXPECT_EQ(returned(1.0, {20 * kMPa, 0, 0}).sxx, 0.0);
  // D = 1 compression: the residual (B_f/3^M_f)^(1/(1-M_f)) sigma_c = 17.6 MPa (4.7 quotes
  // one decimal, hence 0.05 MPa); to the Newton tolerance against the closed form.
  const double residual = returned(1.0, {-400 * kMPa, 0, 0}).sxx;
  EXPECT_NEAR(residual, -17.6 * kMPa, 0.05 * kMPa);
  EXPECT_NEAR(residual, -residual_uniaxial_strength(m, p), 1e-12 * 17.6 * kMPa);
  // d_eps_p = (1 - k) sigma_vm(trial) / E: tension trial 20 -> 10 MPa gives 10 MPa / E.
  EXPECT_NEAR(return_to_surface(m, p, 0.0, E, {20 * kMPa, 0, 0}).plastic_strain_increment,
              10 * kMPa / E, 1e-12 * 10 * kMPa / E);
  // An admissible trial is returned unchanged with k = 1.
  const ReturnResult elastic = return_to_surface(m, p, 0.3, E, {5 * kMPa, -20 * kMPa, 2 * kMPa});
  EXPECT_EQ(elastic.scale, 1.0);
  EXPECT_EQ(elastic.stress.syy, -20 * kMPa);
  EXPECT_EQ(elastic.plastic_strain_increment, 0.0);
}

// The production k (closed form or safeguarded Newton on the g-scaled function) equals the
// reference bisection of docs/materials.md §1.6 (50 iterations on the theta-based function,
// interval 2^-50 = 9e-16) to 1e-12 on 100,000 random trial states of random materials and damage.
TEST(ProportionalReturn, ScaleMatchesFiftyStepBisection) {
  std::mt19937_64 rng(1234);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  int plastic = 0;
  for (int n = 0; n < 100000; ++n) {
    const Surfaces m{TwinShear(0.02 + 0.48 * u(rng), u(rng)), 0.3 + 1.2 * u(rng),
                     0.1 + 0.85 * u(rng)};
    const double sigma_t = (1.0 + 20.0 * u(rng)) * kMPa;
    const PointStrength p{sigma_t, sigma_t / m.shape().alpha()};
    const double pick = u(rng);
    const double damage = pick < 0.25 ? 0.0 : (pick < 0.5 ? 1.0 : u(rng));
    PlaneStress trial = random_stress(rng);
    const ReturnResult r = return_to_surface(m, p, damage, 70.0e9, trial);
    if (damage >= 1.0) trial = cut_principal_tension(trial);
    const double reference = return_scale_bisection(m, p, damage, trial);
    if (reference < 1.0) ++plastic;
    worst = std::max(worst, std::abs(r.scale - reference));
  }
  RecordProperty("max_abs_difference", testing::PrintToString(worst));
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(plastic, 50000);  // most random states (up to 1 GPa) violate the surface
}

}  // namespace
}  // namespace rockfrac::utss
