// The "utss_damage" Material through the registry: batch update/project on State ranges
// (docs/engine.md §6, stages 0 and 7).
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "engine/config.h"
#include "engine/material.h"
#include "engine/materials/utss.h"
#include "engine/state.h"

namespace rockfrac {
namespace {

constexpr double kMPa = 1.0e6;

// Inputs for n particles of the default feldspar (sigma_t = 10, sigma_c = 160 MPa,
// alpha = 1/16, b = 0.75) with Weibull scale 1 unless changed.
struct Inputs {
  explicit Inputs(int n)
      : minerals(default_granite_minerals()),
        mineral(n, 0),
        strength_scale(n, 1.0),
        youngs_modulus(n, minerals[0].youngs_modulus) {}
  MaterialInputs get() const {
    return {&minerals, &mineral, &strength_scale, &youngs_modulus, 0.4e-3, nullptr, {}};
  }
  std::vector<MineralProperties> minerals;
  std::vector<int> mineral;
  std::vector<double> strength_scale;
  std::vector<double> youngs_modulus;
};

State state_with(const std::vector<utss::PlaneStress>& stress, double damage) {
  State s;
  s.resize(stress.size());
  for (std::size_t i = 0; i < stress.size(); ++i) {
    s.sxx[i] = stress[i].sxx;
    s.syy[i] = stress[i].syy;
    s.sxy[i] = stress[i].sxy;
    s.damage[i] = damage;
  }
  return s;
}

TEST(UtssDamageMaterial, IsRegisteredByName) {
  const auto names = material_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "utss_damage"), names.end());
  const Inputs in(1);
  EXPECT_EQ(make_material("utss_damage", in.get())->name(), "utss_damage");
}

// docs/materials.md §1.6 sample numbers through update() on a batch of particles; the elastic
// particle in the middle stays untouched. Relative 1e-12 (closed-form returns).
TEST(UtssDamageMaterial, UpdateReproducesSampleReturns) {
  const Inputs in(4);
  const auto material = make_material("utss_damage", in.get());
  State s = state_with({{20 * kMPa, 0, 0},
                        {-400 * kMPa, 0, 0},
                        {1 * kMPa, -3 * kMPa, 0.5 * kMPa},
                        {-400 * kMPa, -400 * kMPa, 0}},
                       0.0);
  material->update(s, Range{0, 4});
  EXPECT_NEAR(s.sxx[0], 10 * kMPa, 1e-12 * 10 * kMPa);
  EXPECT_NEAR(s.sxx[1], -160 * kMPa, 1e-12 * 160 * kMPa);
  EXPECT_EQ(s.sxx[2], 1 * kMPa);
  EXPECT_EQ(s.damage[2], 0.0);
  EXPECT_EQ(s.plastic_strain[2], 0.0);
  EXPECT_NEAR(s.syy[3], -160 * kMPa, 1e-12 * 160 * kMPa);
  // Tension: d_eps_p = 10 MPa / E, eps_f = eps_f_min = 30/(2 A 10 MPa 0.4 mm) = 6.671e-3
  // (A = 0.5622, the softening area of utss.h).
  const double dep = 10 * kMPa / in.minerals[0].youngs_modulus;
  const double eps_f = 30.0 / (2.0 * utss::softening_area(1.0 / 16.0) * 10 * kMPa * 0.4e-3);
  EXPECT_NEAR(s.plastic_strain[0], dep, 1e-12 * dep);
  EXPECT_NEAR(s.damage[0], dep / eps_f, 1e-12 * dep / eps_f);

  State broken = state_with({{20 * kMPa, 0, 0}, {-400 * kMPa, 0, 0}}, 1.0);
  material->update(broken, Range{0, 2});
  EXPECT_EQ(broken.sxx[0], 0.0);
  EXPECT_NEAR(broken.sxx[1], -17.6 * kMPa, 0.05 * kMPa);  // 4.7 quotes one decimal
  EXPECT_EQ(broken.damage[1], 1.0);
}

// Stage 0 projects with damage frozen: same stress as update() from the same trial, while
// damage and plastic strain are left exactly as they were.
TEST(UtssDamageMaterial, ProjectReturnsLikeUpdateButLeavesDamageUntouched) {
  const Inputs in(3);
  const auto material = make_material("utss_damage", in.get());
  const std::vector<utss::PlaneStress> trials = {{30 * kMPa, 5 * kMPa, 2 * kMPa},
                                                 {-300 * kMPa, -50 * kMPa, 40 * kMPa},
                                                 {8 * kMPa, -90 * kMPa, 0}};
  State updated = state_with(trials, 0.4);
  material->update(updated, Range{0, 3});

  State projected = state_with(trials, 0.4);
  const std::vector<double> damage_before = projected.damage;
  material->project(projected,
                    StressSpan{projected.sxx.data(), projected.syy.data(), projected.sxy.data()},
                    Range{0, 3});
  EXPECT_EQ(projected.damage, damage_before);
  EXPECT_EQ(projected.plastic_strain, std::vector<double>(3, 0.0));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(projected.sxx[i], updated.sxx[i]);
    EXPECT_EQ(projected.syy[i], updated.syy[i]);
    EXPECT_EQ(projected.sxy[i], updated.sxy[i]);
    EXPECT_GT(updated.damage[i], 0.4);  // every trial was plastic, so update did damage
  }
}

// The range is honoured: particles outside it keep their trial stress.
TEST(UtssDamageMaterial, UpdateTouchesOnlyTheRange) {
  const Inputs in(3);
  const auto material = make_material("utss_damage", in.get());
  State s = state_with({{50 * kMPa, 0, 0}, {50 * kMPa, 0, 0}, {50 * kMPa, 0, 0}}, 0.0);
  material->update(s, Range{1, 2});
  EXPECT_EQ(s.sxx[0], 50 * kMPa);
  EXPECT_NEAR(s.sxx[1], 10 * kMPa, 1e-6);
  EXPECT_EQ(s.sxx[2], 50 * kMPa);
  EXPECT_THROW(material->update(s, Range{0, 4}), std::out_of_range);
}

// Per-particle Weibull scale: sigma_t,i = w sigma_t,k (w = 1.3 -> 13 MPa in tension).
TEST(UtssDamageMaterial, StrengthScalesWithTheWeibullFactor) {
  Inputs in(1);
  in.strength_scale[0] = 1.3;
  const auto material = make_material("utss_damage", in.get());
  State s = state_with({{50 * kMPa, 0, 0}}, 0.0);
  material->update(s, Range{0, 1});
  EXPECT_NEAR(s.sxx[0], 13 * kMPa, 1e-12 * 13 * kMPa);
  // eps_f_min,i = G_f/(2 A sigma_t,i h) scales with 1/w.
  const double dep = 37 * kMPa / in.minerals[0].youngs_modulus;
  const double eps_f = 30.0 / (2.0 * utss::softening_area(1.0 / 16.0) * 13 * kMPa * 0.4e-3);
  EXPECT_NEAR(s.damage[0], dep / eps_f, 1e-12);
}

TEST(UtssDamageMaterial, RejectsInvalidInputs) {
  {
    Inputs in(2);
    in.minerals[0].utss_b = 1.5;
    EXPECT_THROW(make_material("utss_damage", in.get()), std::invalid_argument);
  }
  {
    Inputs in(2);
    in.minerals[0].fractured_M = 1.0;
    EXPECT_THROW(make_material("utss_damage", in.get()), std::invalid_argument);
  }
  {
    Inputs in(2);
    in.mineral[1] = 7;
    EXPECT_THROW(make_material("utss_damage", in.get()), std::invalid_argument);
  }
  {
    Inputs in(2);
    in.strength_scale.pop_back();
    EXPECT_THROW(make_material("utss_damage", in.get()), std::invalid_argument);
  }
  {
    Inputs in(2);
    in.strength_scale[0] = 0.0;
    EXPECT_THROW(make_material("utss_damage", in.get()), std::invalid_argument);
  }
  {
    Inputs in(1);
    MaterialInputs no_h = in.get();
    no_h.smoothing_length = 0.0;
    EXPECT_THROW(make_material("utss_damage", no_h), std::invalid_argument);
  }
}

}  // namespace
}  // namespace rockfrac
