// The tensile (mode I) crack channel of utss_tensile_damage (docs/materials.md §7; issue 11,
// acceptance 6): crack-band softening that dissipates G_f per crack area at any h, its opening
// under compression with free sides, and what the directional crack degrades.
#include "engine/materials/tensile_crack.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/material.h"
#include "engine/materials/material_point.h"
#include "engine/state.h"
#include "tests/materials/tensile_point.h"

namespace rockfrac {
namespace {

constexpr double kMPa = 1.0e6;

using testing::tensile_point;

std::vector<CrackConfig> well_posed_options() {
  CrackConfig directional_stress;
  CrackConfig isotropic_stress;
  isotropic_stress.model = CrackModel::isotropic;
  CrackConfig isotropic_strain = isotropic_stress;
  isotropic_strain.driver = CrackDriver::strain;
  return {directional_stress, isotropic_stress, isotropic_strain};
}

// Acceptance 6: uniaxial tension with free sides past the end of the softening curve, at
// h = 0.4 mm (the paper's) and 0.2 mm, for every mineral: the band w = 2h dissipates G_f per
// unit area within 5 %, the peak is sigma_t, and the point ends fully cracked and stress-free.
TEST(TensileCrack, SofteningCurveDissipatesTheFractureEnergyAtTwoResolutions) {
  for (const CrackConfig& crack : well_posed_options()) {
    for (const MineralProperties& k : default_granite_minerals()) {
      for (const double h : {0.4e-3, 0.2e-3}) {
        SCOPED_TRACE(k.name + ", h = " + std::to_string(h) + ", " +
                     (crack.model == CrackModel::isotropic ? "isotropic" : "directional") +
                     (crack.driver == CrackDriver::strain ? " strain" : " stress"));
        const MaterialPointResult r = testing::tension_past_softening(k, h, crack);
        const MaterialPointRow& last = r.rows.back();
        EXPECT_NEAR(testing::peak_sxx(r), k.tensile_strength, 0.01 * k.tensile_strength);
        EXPECT_NEAR(last.dissipation * 2.0 * h, k.fracture_energy, 0.05 * k.fracture_energy);
        EXPECT_EQ(last.tensile_damage, 1.0);
        EXPECT_NEAR(last.sxx, 0.0, 1e-6 * k.tensile_strength);
        EXPECT_EQ(last.plastic_strain, 0.0) << "the UTSS channel must not take the tension";
      }
    }
  }
}

// The softening is linear in the crack strain: halfway through it, the stress is sigma_t / 2.
TEST(TensileCrack, SofteningIsLinearInTheCrackStrain) {
  const MineralProperties k = default_granite_minerals()[0];
  MaterialPointConfig c = tensile_point(k, MaterialPointPath::uniaxial_tension, 0.4e-3, {});
  const double ultimate = crack::ultimate_crack_strain(k.fracture_energy, k.tensile_strength,
                                                       0.4e-3);
  c.final_strain = 2.0 * ultimate;
  for (const auto& row : run_material_point(c).rows) {
    if (row.tensile_damage <= 0.0 || row.tensile_damage >= 1.0) continue;
    ASSERT_NEAR(row.sxx, k.tensile_strength * (1.0 - row.tensile_damage), 1e-6 * kMPa);
  }
}

// Uniaxial compression with free sides: the extension criterion (strain driver) opens a crack
// parallel to the load (normal along the free lateral y) at nu |sigma_xx| = sigma_t; the
// Rankine crack (stress driver) stays closed at a homogeneous point (syy = 0 < sigma_t) and the
// point fails on the UTSS surface at sigma_c, as utss_damage does (docs/materials.md §7.5).
TEST(TensileCrack, CompressionWithFreeSidesOpensTheExtensionCrackOnly) {
  const MineralProperties k = default_granite_minerals()[0];
  CrackConfig extension;
  extension.model = CrackModel::isotropic;
  extension.driver = CrackDriver::strain;
  MaterialPointConfig c =
      tensile_point(k, MaterialPointPath::uniaxial_compression, 0.4e-3, extension);
  c.final_strain = 0.01;
  const MaterialPointResult opened = run_material_point(c);
  double onset = 0.0;
  for (const auto& row : opened.rows) {
    ASSERT_NEAR(row.syy, 0.0, 1e-3 + 1e-9 * std::abs(row.sxx));
    if (row.tensile_damage > 0.0 && onset == 0.0) {
      onset = -row.sxx;
      EXPECT_NEAR(std::abs(row.crack_normal_y), 1.0, 1e-12);
    }
  }
  EXPECT_NEAR(onset, k.tensile_strength / k.poisson_ratio, 0.01 * onset);
  EXPECT_GT(opened.rows.back().tensile_damage, 0.3);
  EXPECT_GT(opened.rows.back().strain.yy, k.poisson_ratio * 0.01) << "the sides open";

  c.crack = CrackConfig{};
  const MaterialPointResult closed = run_material_point(c);
  double peak = 0.0;
  for (const auto& row : closed.rows) {
    ASSERT_EQ(row.tensile_damage, 0.0);
    peak = std::max(peak, -row.sxx);
  }
  EXPECT_NEAR(peak, k.compressive_strength, 0.01 * k.compressive_strength);
}

// Biaxial cases. Equal biaxial compression has no tension: with factor 1 the material is
// utss_damage bit for bit. Equal biaxial tension opens one crack (normal x, the first principal
// direction) at sigma_t; the other direction is carried by the shear channel (one crack per
// particle, docs/materials.md §7.8) up to its UTSS tension side.
TEST(TensileCrack, BiaxialPaths) {
  const MineralProperties k = default_granite_minerals()[0];
  MaterialPointConfig c = tensile_point(k, MaterialPointPath::biaxial_compression, 0.4e-3, {});
  c.free_lateral = false;
  c.final_strain = 0.01;
  const MaterialPointResult with_crack = run_material_point(c);
  c.material = "utss_damage";
  const MaterialPointResult without = run_material_point(c);
  ASSERT_EQ(with_crack.rows.size(), without.rows.size());
  for (std::size_t n = 0; n < without.rows.size(); ++n) {
    ASSERT_EQ(with_crack.rows[n].sxx, without.rows[n].sxx) << n;
    ASSERT_EQ(with_crack.rows[n].damage, without.rows[n].damage) << n;
    ASSERT_EQ(with_crack.rows[n].tensile_damage, 0.0);
  }

  c = tensile_point(k, MaterialPointPath::biaxial_tension, 0.4e-3, {});
  c.free_lateral = false;
  c.final_strain = 4.0 * k.tensile_strength / k.youngs_modulus;
  double peak_xx = 0.0;
  bool opened = false;
  for (const auto& row : run_material_point(c).rows) {
    peak_xx = std::max(peak_xx, row.sxx);
    if (row.tensile_damage > 0.0) {
      opened = true;
      EXPECT_EQ(row.crack_normal_x, 1.0);
      EXPECT_LE(row.sxx, k.tensile_strength * (1.0 - row.tensile_damage) + 1e-6);
    }
  }
  EXPECT_TRUE(opened);
  EXPECT_NEAR(peak_xx, k.tensile_strength, 0.01 * k.tensile_strength);
}

crack::CrackPoint feldspar_point() {
  const MineralProperties k = default_granite_minerals()[0];
  return {k.tensile_strength,
          crack::ultimate_crack_strain(k.fracture_energy, k.tensile_strength, 0.4e-3),
          k.youngs_modulus, k.poisson_ratio};
}

// A fully open crack with normal x under a trial stress (5, -50, 2) MPa: the directional crack
// removes sigma_nn = sxx (its crack strain n (x) n lowers syy by the Poisson coupling nu sxx of
// plane stress, nothing else) and keeps the shear below mu <-sigma_nn> = 0; the isotropic crack
// scales the whole tensor, the -50 MPa along the crack included, to 0.
TEST(TensileCrack, DirectionalCrackDegradesOnlyTheNormalStress) {
  const crack::CrackPoint p = feldspar_point();
  const crack::CrackState open_x{1.0, 1.0, 0.0};
  const utss::PlaneStress trial{5 * kMPa, -50 * kMPa, 0.0};
  const crack::CrackReturn d = crack::tensile_return(CrackConfig{}, p, open_x, trial, true);
  EXPECT_NEAR(d.stress.sxx, 0.0, 1e-6);
  EXPECT_NEAR(d.stress.syy, -50 * kMPa - p.poisson_ratio * 5 * kMPa, 1e-6);
  EXPECT_EQ(d.stress.sxy, 0.0);
  EXPECT_EQ(d.state.nx, 1.0);

  CrackConfig isotropic;
  isotropic.model = CrackModel::isotropic;
  const crack::CrackReturn i = crack::tensile_return(isotropic, p, open_x, trial, true);
  EXPECT_EQ(i.stress.sxx, 0.0);
  EXPECT_EQ(i.stress.syy, 0.0);

  // A crack in compression (closed) carries the compression and friction-limited shear.
  const utss::PlaneStress closed{-20 * kMPa, -50 * kMPa, 30 * kMPa};
  const crack::CrackReturn c = crack::tensile_return(CrackConfig{}, p, open_x, closed, true);
  EXPECT_EQ(c.stress.sxx, closed.sxx);
  EXPECT_EQ(c.stress.syy, closed.syy);
  EXPECT_NEAR(c.stress.sxy, 0.6 * 20 * kMPa, 1e-6);
}

// The crack normal is set at onset to the sigma_1 direction and kept (directional); the
// predictor (evolve = false) changes no state.
TEST(TensileCrack, CrackNormalIsFixedAtOnset) {
  const crack::CrackPoint p = feldspar_point();
  const double c = std::cos(0.3), s = std::sin(0.3);
  const double sigma = 10.5 * kMPa;  // uniaxial along (c, s), above sigma_t
  const utss::PlaneStress trial{sigma * c * c, sigma * s * s, sigma * c * s};
  const crack::CrackReturn onset = crack::tensile_return(CrackConfig{}, p, {}, trial, true);
  EXPECT_NEAR(onset.state.nx, c, 1e-12);
  EXPECT_NEAR(onset.state.ny, s, 1e-12);
  EXPECT_GT(onset.state.damage, 0.0);
  const crack::CrackReturn frozen = crack::tensile_return(CrackConfig{}, p, {}, trial, false);
  EXPECT_EQ(frozen.state.damage, 0.0);
  EXPECT_EQ(frozen.state.nx, 0.0);
  const utss::PlaneStress& f = frozen.stress;
  EXPECT_NEAR(c * c * f.sxx + s * s * f.syy + 2.0 * c * s * f.sxy, p.tensile_strength, 1e-3);
  // Tension along y afterwards opens nothing on the x-ish crack beyond its normal component.
  const utss::PlaneStress along_y{0.0, 4 * kMPa, 0.0};
  const crack::CrackReturn later =
      crack::tensile_return(CrackConfig{}, p, onset.state, along_y, true);
  EXPECT_EQ(later.state.nx, onset.state.nx);
}

// Issue 12: an uncracked point is tested for onset on the Mohr circle first, and rotated into
// its principal frame (atan2, sin, cos) only near onset. Trial stresses whose sigma_1 lies within
// a few ulps to 1e-6 of f_t, in any orientation, must give what the rotated test alone gives:
// below onset (s_hat on the rounded principal frame <= f_t) the trial stress bitwise and no
// crack, above it a crack (evolve). A margin that were too small
// would keep some of the states just above onset intact.
TEST(TensileCrack, MohrCircleOnsetTestAgreesWithThePrincipalFrameNearOnset) {
  const crack::CrackPoint p = feldspar_point();
  std::mt19937_64 random(20261218);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int below = 0, above = 0;
  for (int k = 0; k < 200000; ++k) {
    const double angle = 3.2 * unit(random) - 1.6;
    const double sigma_2 = (100.0 * unit(random) - 80.0) * kMPa;
    // sigma_1 = f_t (1 + e), e from a few ulps to 1e-6 either side
    const double e = std::ldexp(unit(random) - 0.5, -static_cast<int>(20 + 30 * unit(random)));
    const double sigma_1 = std::max(sigma_2, p.tensile_strength * (1.0 + e));
    const double c = std::cos(angle), s = std::sin(angle);
    const utss::PlaneStress trial{sigma_1 * c * c + sigma_2 * s * s,
                                  sigma_1 * s * s + sigma_2 * c * c, (sigma_1 - sigma_2) * c * s};
    // the rotated test of directional_return, as written there
    const double twice = std::atan2(2.0 * trial.sxy, trial.sxx - trial.syy);
    const double nx = std::cos(0.5 * twice), ny = std::sin(0.5 * twice);
    const double nn = nx * nx * trial.sxx + ny * ny * trial.syy + 2.0 * nx * ny * trial.sxy;
    const bool intact = nn <= p.tensile_strength;
    for (const bool evolve : {false, true}) {
      const crack::CrackReturn r = crack::tensile_return(CrackConfig{}, p, {}, trial, evolve);
      const bool unchanged = r.stress.sxx == trial.sxx && r.stress.syy == trial.syy &&
                             r.stress.sxy == trial.sxy && !r.state.cracked();
      // above onset the predictor caps the stress, which may round back to the trial's bits
      if (intact || evolve) {
        ASSERT_EQ(unchanged, intact) << "sigma_1 = f_t (1 + " << e << "), angle " << angle
                                     << ", evolve " << evolve;
      }
    }
    (intact ? below : above) += 1;
  }
  EXPECT_GT(below, 1000);  // both sides sampled
  EXPECT_GT(above, 1000);
}

MaterialInputs one_feldspar(const std::vector<MineralProperties>& minerals,
                            const std::vector<int>& mineral, const std::vector<double>& w,
                            const std::vector<double>& E, const std::vector<double>& nu,
                            double h, const CrackConfig& crack) {
  return {&minerals, &mineral, &w, &E, h, &nu, crack};
}

TEST(TensileCrack, RejectsIllPosedOptions) {
  const std::vector<MineralProperties> minerals = default_granite_minerals();
  const std::vector<int> mineral = {0};
  const std::vector<double> w = {1.0}, E = {minerals[0].youngs_modulus},
                            nu = {minerals[0].poisson_ratio};
  EXPECT_NO_THROW(make_material("utss_tensile_damage",
                                one_feldspar(minerals, mineral, w, E, nu, 0.4e-3, {})));
  CrackConfig strain_directional;
  strain_directional.driver = CrackDriver::strain;
  EXPECT_THROW(make_material("utss_tensile_damage", one_feldspar(minerals, mineral, w, E, nu,
                                                                 0.4e-3, strain_directional)),
               std::invalid_argument);
  // 2h = 60 mm is wider than 2 E G_f / sigma_t^2 = 41 mm: snap-back.
  EXPECT_THROW(make_material("utss_tensile_damage",
                             one_feldspar(minerals, mineral, w, E, nu, 30e-3, {})),
               std::invalid_argument);
  const std::vector<double> no_nu;
  EXPECT_THROW(make_material("utss_tensile_damage",
                             one_feldspar(minerals, mineral, w, E, no_nu, 0.4e-3, {})),
               std::invalid_argument);
}

// D = max(D_s, d_t) is what the state reports; the channel's fields are the only ones it adds.
TEST(TensileCrack, ReportedDamageIsTheLargerOfTheTwoChannels) {
  const std::vector<MineralProperties> minerals = default_granite_minerals();
  const std::vector<int> mineral = {0, 0};
  const std::vector<double> w = {1.0, 1.0}, E(2, minerals[0].youngs_modulus),
                            nu(2, minerals[0].poisson_ratio);
  const auto material = make_material("utss_tensile_damage",
                                      one_feldspar(minerals, mineral, w, E, nu, 0.4e-3, {}));
  State s;
  s.resize(2);
  s.sxx = {10.2 * kMPa, -300 * kMPa};  // tension past sigma_t; compression past sigma_c
  material->update(s, Range{0, 2});
  EXPECT_GT(s.tensile_damage[0], 0.0);
  EXPECT_EQ(s.shear_damage[0], 0.0);
  EXPECT_EQ(s.damage[0], s.tensile_damage[0]);
  EXPECT_GT(s.shear_damage[1], 0.0);
  EXPECT_EQ(s.tensile_damage[1], 0.0);
  EXPECT_EQ(s.damage[1], s.shear_damage[1]);
}

}  // namespace
}  // namespace rockfrac
