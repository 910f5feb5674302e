// Material-point acceptance of the utss_damage model (issue 4, acceptance points 2-4):
// one particle driven along prescribed plane-stress strain paths.
#include "engine/materials/material_point.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "engine/materials/utss.h"

namespace rockfrac {
namespace {

constexpr double kMPa = 1.0e6;

// Default feldspar: E = 69 GPa, nu = 0.348, sigma_t = 10, sigma_c = 160 MPa, b = 0.75,
// B_f = 0.8, M_f = 0.6, D1 = 0.02, D2 = 1, G_f = 30 N/m; h = 0.4 mm.
MaterialPointConfig feldspar(MaterialPointPath path, double final_strain) {
  MaterialPointConfig c;
  c.mineral = default_granite_minerals()[0];
  c.path = path;
  c.final_strain = final_strain;
  c.increments = 2000;
  return c;
}

// Largest value of `component` (a signed stress component times `sign`) over the rows [Pa].
template <class Component>
double peak(const MaterialPointResult& r, Component component) {
  double best = 0.0;
  for (const auto& row : r.rows) best = std::max(best, component(row));
  return best;
}

// Strength predicted by the principal form of UTSS for stress direction d: F is
// homogeneous of degree 1, so the failure stress is lambda d with lambda = sigma_t / F(d).
double criterion_strength(const MineralProperties& k, const PlaneStrain& d) {
  const utss::TwinShear shape(k.tensile_strength / k.compressive_strength, k.utss_b);
  return k.tensile_strength / shape.principal_form(utss::principal_stresses({d.xx, d.yy, d.xy}));
}

void expect_damage_monotone_in_unit_interval(const MaterialPointResult& r) {
  for (std::size_t n = 1; n < r.rows.size(); ++n) {
    ASSERT_GE(r.rows[n].damage, r.rows[n - 1].damage) << "increment " << n;
    ASSERT_GE(r.rows[n].damage, 0.0);
    ASSERT_LE(r.rows[n].damage, 1.0);
  }
}

// Acceptance 2: undamaged uniaxial tension peaks at sigma_t, compression at sigma_c, equal
// biaxial compression at the criterion's value, each within 1% (the acceptance tolerance;
// the proportional return puts the first yielding increment exactly on the D = 0 surface).
TEST(MaterialPoint, UndamagedPeaksMatchTheCriterion) {
  const MineralProperties k = default_granite_minerals()[0];
  const auto tension = run_material_point(feldspar(MaterialPointPath::uniaxial_tension, 0.01));
  const double tension_peak = peak(tension, [](const auto& row) { return row.sxx; });
  EXPECT_NEAR(tension_peak, k.tensile_strength, 0.01 * k.tensile_strength);

  const auto compression =
      run_material_point(feldspar(MaterialPointPath::uniaxial_compression, 0.02));
  const double compression_peak = peak(compression, [](const auto& row) { return -row.sxx; });
  EXPECT_NEAR(compression_peak, k.compressive_strength, 0.01 * k.compressive_strength);

  const auto biaxial = run_material_point(feldspar(MaterialPointPath::biaxial_compression, 0.02));
  const double biaxial_peak = peak(biaxial, [](const auto& row) { return -row.syy; });
  const double predicted = criterion_strength(k, {-1.0, -1.0, 0.0});
  EXPECT_NEAR(predicted, k.compressive_strength, 1e-6);  // F = alpha q for (0, -q, -q)
  EXPECT_NEAR(biaxial_peak, predicted, 0.01 * predicted);

  // Uniaxial paths stay uniaxial before and after the peak (stress direction kept).
  for (const auto& row : compression.rows) {
    EXPECT_LE(std::abs(row.syy), 1e-6 * k.compressive_strength);
    EXPECT_LE(std::abs(row.sxy), 1e-6 * k.compressive_strength);
  }
  RecordProperty("tension_peak_relative_error",
                 testing::PrintToString(tension_peak / k.tensile_strength - 1.0));
  RecordProperty("compression_peak_relative_error",
                 testing::PrintToString(compression_peak / k.compressive_strength - 1.0));
  RecordProperty("biaxial_peak_relative_error",
                 testing::PrintToString(biaxial_peak / predicted - 1.0));
}

// Acceptance 2: on pure shear (tau, 0, -tau) the UTSS strength is tau = sigma_t/(1 +
// alpha/(1+b)), increasing with b: b = 0 and b = 1 bracket b = 0.75 (9.41 < 9.66 < 9.70 MPa).
// Each peak is also within 1% of that value.
TEST(MaterialPoint, PureShearStrengthsOfBZeroAndOneBracketTheDefault) {
  double shear_peak[3];
  const double bs[3] = {0.0, 0.75, 1.0};
  for (int n = 0; n < 3; ++n) {
    MaterialPointConfig c = feldspar(MaterialPointPath::pure_shear, 0.005);
    c.mineral.utss_b = bs[n];
    const auto r = run_material_point(c);
    shear_peak[n] = peak(r, [](const auto& row) { return row.sxy; });
    const double predicted = criterion_strength(c.mineral, {0.0, 0.0, 1.0});
    EXPECT_NEAR(predicted, 10 * kMPa / (1.0 + 1.0 / 16.0 / (1.0 + bs[n])), 1e-6);
    EXPECT_NEAR(shear_peak[n], predicted, 0.01 * predicted);
  }
  EXPECT_LT(shear_peak[0], shear_peak[1]);
  EXPECT_LT(shear_peak[1], shear_peak[2]);
  RecordProperty("shear_peaks_MPa_b0_b075_b1",
                 testing::PrintToString(std::vector<double>{
                     shear_peak[0] / kMPa, shear_peak[1] / kMPa, shear_peak[2] / kMPa}));
}

// docs/engine.md §7 item 7: at the Brazilian disc centre the stress is (sigma, -3 sigma); UTSS
// (b = 0.75, alpha = 1/16) gives sigma = sigma_t/(1 + 3 alpha/(1 + b)) = 0.9032 sigma_t. A
// table path strained along C^-1 (1, -3, 0) peaks there (1%, as the other peaks).
TEST(MaterialPoint, BrazilianCentreStressStatePeaksAtNinetyPercentOfSigmaT) {
  MaterialPointConfig c = feldspar(MaterialPointPath::strain_increments, 0.0);
  const double E = c.mineral.youngs_modulus, nu = c.mineral.poisson_ratio;
  const double step = 0.1 * kMPa / E;  // 0.1 MPa of sxx per increment
  for (int n = 0; n < 400; ++n)        // C^-1 (1, -3, 0) = (1 + 3 nu, -3 - nu, 0) / E
    c.table.push_back({step * (1.0 + 3.0 * nu), step * (-3.0 - nu), 0.0});
  const auto r = run_material_point(c);
  const double tension_peak = peak(r, [](const auto& row) { return row.sxx; });
  const double expected = 10 * kMPa / (1.0 + 3.0 / 16.0 / 1.75);
  EXPECT_NEAR(expected / (10 * kMPa), 0.9032, 1e-4);
  EXPECT_NEAR(tension_peak, expected, 0.01 * expected);
  for (const auto& row : r.rows) EXPECT_NEAR(row.syy, -3.0 * row.sxx, 1e-6 * kMPa);
}

// Acceptance 3: damage never decreases and stays in [0, 1] along every standard path run far
// past the peak, and each of them breaks the point completely (D reaches 1).
TEST(MaterialPoint, DamageGrowsMonotonicallyToOneOnEveryStandardPath) {
  const std::pair<MaterialPointPath, double> paths[] = {
      {MaterialPointPath::uniaxial_tension, 0.02},
      {MaterialPointPath::uniaxial_compression, 0.03},
      {MaterialPointPath::biaxial_compression, 0.03},
      {MaterialPointPath::pure_shear, 0.02}};
  for (const auto& [path, strain] : paths) {
    const auto r = run_material_point(feldspar(path, strain));
    expect_damage_monotone_in_unit_interval(r);
    EXPECT_EQ(r.rows.back().damage, 1.0) << material_point_path_name(path);
  }
}

// Acceptance 3: the residual uniaxial compressive strength of a fully damaged point is the
// 4.4 value (B_f/3^M_f)^(1/(1-M_f)) sigma_c = 0.110 sigma_c = 17.6 MPa within 2%, both for a
// point that starts broken and for one broken by the compression itself.
TEST(MaterialPoint, FullyDamagedPointKeepsTheResidualCompressiveStrength) {
  const MineralProperties k = default_granite_minerals()[0];
  const double residual =
      std::pow(k.fractured_B / std::pow(3.0, k.fractured_M), 1.0 / (1.0 - k.fractured_M)) *
      k.compressive_strength;
  EXPECT_NEAR(residual / k.compressive_strength, 0.110, 0.001);

  MaterialPointConfig broken = feldspar(MaterialPointPath::uniaxial_compression, 0.01);
  broken.initial_damage = 1.0;
  const auto start_broken = run_material_point(broken);
  const double broken_peak = peak(start_broken, [](const auto& row) { return -row.sxx; });
  EXPECT_NEAR(broken_peak, residual, 0.02 * residual);
  EXPECT_NEAR(-start_broken.rows.back().sxx, residual, 0.02 * residual);

  const auto crushed = run_material_point(feldspar(MaterialPointPath::uniaxial_compression, 0.04));
  ASSERT_EQ(crushed.rows.back().damage, 1.0);
  EXPECT_NEAR(-crushed.rows.back().sxx, residual, 0.02 * residual);
  RecordProperty("residual_MPa", testing::PrintToString(-crushed.rows.back().sxx / kMPa));
}

// Acceptance 3: a fully damaged point carries no tensile principal stress: in uniaxial
// tension the stress is 0, and on random strain paths the major principal stress never
// exceeds rounding (1e-6 Pa against stresses of 1e7-1e8 Pa).
TEST(MaterialPoint, FullyDamagedPointCarriesNoTension) {
  MaterialPointConfig c = feldspar(MaterialPointPath::uniaxial_tension, 0.01);
  c.initial_damage = 1.0;
  for (const auto& row : run_material_point(c).rows) EXPECT_EQ(row.sxx, 0.0);

  std::mt19937_64 rng(99);
  std::normal_distribution<double> noise(0.0, 3e-4);
  MaterialPointConfig random = feldspar(MaterialPointPath::strain_increments, 0.0);
  random.initial_damage = 1.0;
  double max_principal = 0.0;
  double min_principal = 0.0;
  for (int path = 0; path < 100; ++path) {
    random.table.clear();
    for (int n = 0; n < 40; ++n) random.table.push_back({noise(rng), noise(rng), noise(rng)});
    for (const auto& row : run_material_point(random).rows) {
      const auto s = utss::principal_stresses({row.sxx, row.syy, row.sxy});
      max_principal = std::max(max_principal, s.s1);
      min_principal = std::min(min_principal, s.s3);
    }
  }
  EXPECT_LE(max_principal, 1e-6);
  EXPECT_LT(min_principal, -10 * kMPa);  // the paths did load the point in compression
}

// Acceptance 4 (and 3 on random paths): on 1,000 random strain paths through random
// minerals, Weibull scales and initial damage, every increment dissipates sigma_{n+1} :
// d_eps_p >= 0 (tolerance 1e-6 J/m^3 against typical 1e1-1e4 J/m^3 per plastic increment;
// rounding is ~1e-11), and damage never decreases and stays in [0, 1].
TEST(MaterialPoint, DissipationIsNonNegativeOnRandomStrainPaths) {
  const std::vector<MineralProperties> minerals = default_granite_minerals();
  std::mt19937_64 rng(2014);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  int plastic_paths = 0, broken_paths = 0;
  double min_increment = 0.0, total = 0.0;
  for (int path = 0; path < 1000; ++path) {
    MaterialPointConfig c = feldspar(MaterialPointPath::strain_increments, 0.0);
    c.mineral = minerals[path % 3];
    c.strength_scale = 0.5 + u(rng);
    const double pick = u(rng);
    c.initial_damage = pick < 0.6 ? 0.0 : (pick < 0.8 ? u(rng) : 1.0);
    // A drift direction (to reach the surface) plus noise (to turn and unload).
    const double size = std::pow(10.0, -5.0 + 2.0 * u(rng));
    const PlaneStrain drift{gauss(rng) * size, gauss(rng) * size, gauss(rng) * size};
    for (int n = 0; n < 50; ++n)
      c.table.push_back({drift.xx + gauss(rng) * size, drift.yy + gauss(rng) * size,
                         drift.xy + gauss(rng) * size});
    const auto r = run_material_point(c);
    expect_damage_monotone_in_unit_interval(r);
    for (const auto& row : r.rows)
      min_increment = std::min(min_increment, row.dissipation_increment);
    if (r.rows.back().plastic_strain > 0.0) ++plastic_paths;
    if (r.rows.back().damage == 1.0) ++broken_paths;
    total += r.rows.back().dissipation;
  }
  EXPECT_GE(min_increment, -1e-6);
  EXPECT_GT(total, 0.0);
  // The paths exercise the return: most yield, and some break the point.
  EXPECT_GT(plastic_paths, 500);
  EXPECT_GT(broken_paths, 100);
  RecordProperty("plastic_paths", plastic_paths);
  RecordProperty("broken_paths", broken_paths);
  RecordProperty("min_dissipation_increment", testing::PrintToString(min_increment));
}

// Crack band (4.5, utss.h): in uniaxial tension eps_f = eps_f_min = G_f/(2 A sigma_t h), so D
// reaches 1 when the plastic strain reaches it (within one 1e-5 increment), and the work
// dissipated per unit volume is A sigma_t eps_f = G_f / (2h): a band of width 2h dissipates
// exactly G_f (1% tolerance for the increment discretisation).
TEST(MaterialPoint, UniaxialTensionBreaksAtTheCrackBandStrain) {
  MaterialPointConfig c = feldspar(MaterialPointPath::uniaxial_tension, 0.01);
  c.increments = 4000;
  const auto r = run_material_point(c);
  const auto broken =
      std::find_if(r.rows.begin(), r.rows.end(), [](const auto& row) { return row.damage == 1.0; });
  ASSERT_NE(broken, r.rows.end());
  const double eps_f = 30.0 / (2.0 * utss::softening_area(1.0 / 16.0) * 10 * kMPa * 0.4e-3);
  const double increment = c.final_strain / c.increments;
  EXPECT_NEAR(broken->plastic_strain, eps_f, increment);

  const double expected = 30.0 / (2.0 * 0.4e-3);  // G_f / (2h) [J/m^3]
  EXPECT_NEAR(broken->dissipation, expected, 0.01 * expected);
  RecordProperty("dissipation_to_break_J_per_m3", testing::PrintToString(broken->dissipation));
}

// Tables of total strains and of increments describe the same path.
TEST(MaterialPoint, TotalStrainTableEqualsIncrementTable) {
  MaterialPointConfig inc = feldspar(MaterialPointPath::strain_increments, 0.0);
  MaterialPointConfig tot = feldspar(MaterialPointPath::total_strains, 0.0);
  PlaneStrain total;
  for (int n = 0; n < 100; ++n) {
    const PlaneStrain d{-4e-5, 1e-5 * std::sin(0.1 * n), 2e-5};
    inc.table.push_back(d);
    total = {total.xx + d.xx, total.yy + d.yy, total.xy + d.xy};
    tot.table.push_back(total);
  }
  const auto a = run_material_point(inc), b = run_material_point(tot);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  EXPECT_NEAR(a.rows.back().sxx, b.rows.back().sxx, 1e-6 * kMPa);
  EXPECT_NEAR(a.rows.back().damage, b.rows.back().damage, 1e-9);
  EXPECT_GT(a.rows.back().damage, 0.0);
}

// Strain directions are C^-1 d: uniaxial (1, -nu, 0), equal biaxial (-1, -1, 0).
TEST(MaterialPoint, PathStrainDirections) {
  const PlaneStrain t = path_strain_direction(MaterialPointPath::uniaxial_tension, 0.3);
  EXPECT_DOUBLE_EQ(t.xx, 1.0);
  EXPECT_DOUBLE_EQ(t.yy, -0.3);
  const PlaneStrain c = path_strain_direction(MaterialPointPath::uniaxial_compression, 0.3);
  EXPECT_DOUBLE_EQ(c.xx, -1.0);
  EXPECT_DOUBLE_EQ(c.yy, 0.3);
  const PlaneStrain b = path_strain_direction(MaterialPointPath::biaxial_compression, 0.3);
  EXPECT_DOUBLE_EQ(b.xx, -1.0);
  EXPECT_DOUBLE_EQ(b.yy, -1.0);
  const PlaneStrain s = path_strain_direction(MaterialPointPath::pure_shear, 0.3);
  EXPECT_DOUBLE_EQ(s.xy, 1.0);
  EXPECT_DOUBLE_EQ(s.xx, 0.0);
}

TEST(MaterialPoint, CsvTablesAndNames) {
  MaterialPointConfig c = feldspar(MaterialPointPath::uniaxial_tension, 1e-4);
  c.increments = 3;
  std::ostringstream out;
  write_material_point_csv(out, run_material_point(c));
  std::istringstream lines(out.str());
  std::string header, row;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("increment,exx,eyy,exy,sxx_Pa", 0), 0u);
  int count = 0;
  while (std::getline(lines, row)) ++count;
  EXPECT_EQ(count, 4);  // initial state + 3 increments

  std::istringstream table("# my path\nexx,eyy,exy\n1e-4, 0, 0\n\n2e-4 -1e-5 3e-6  # end\n");
  const auto rows = read_strain_table(table);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[1].yy, -1e-5);
  std::istringstream bad("1e-4 0 0\n1e-4, 0\n");  // a short row after the data
  EXPECT_THROW(read_strain_table(bad), std::runtime_error);

  for (const auto path : {MaterialPointPath::uniaxial_tension, MaterialPointPath::pure_shear,
                          MaterialPointPath::total_strains})
    EXPECT_EQ(parse_material_point_path(material_point_path_name(path)), path);
  EXPECT_THROW(parse_material_point_path("triaxial"), std::invalid_argument);

  MaterialPointConfig invalid = c;
  invalid.initial_damage = 1.5;
  EXPECT_THROW(run_material_point(invalid), std::invalid_argument);
}

}  // namespace
}  // namespace rockfrac
