// The elastic screen of utss_tensile_damage (engine/materials/lanes.h, issue 12): update() and
// project() on a range test two particles at a time and give those certainly elastic the stress
// the returns would give them (the trial's, or a crack's return). A range of
// one particle never reaches the screen (the tail takes the full returns), so each particle run
// alone is the scalar reference, and the batch must give the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "engine/config.h"
#include "engine/material.h"
#include "engine/state.h"

namespace rockfrac {
namespace {

constexpr double kMPa = 1.0e6;
constexpr int kParticles = 6000;

// The default granite's three minerals at random, Weibull scales 0.7-1.3.
struct Inputs {
  explicit Inputs(std::mt19937_64& rng) : minerals(default_granite_minerals()) {
    for (int i = 0; i < kParticles; ++i) {
      const int k = static_cast<int>(rng() % minerals.size());
      mineral.push_back(k);
      strength_scale.push_back(0.7 + 0.6 * unit(rng));
      youngs_modulus.push_back(minerals[k].youngs_modulus);
      poisson_ratio.push_back(minerals[k].poisson_ratio);
    }
  }
  MaterialInputs get(const CrackConfig& crack) const {
    return {&minerals, &mineral, &strength_scale, &youngs_modulus, 0.4e-3, &poisson_ratio, crack};
  }
  static double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
  std::vector<MineralProperties> minerals;
  std::vector<int> mineral;
  std::vector<double> strength_scale, youngs_modulus, poisson_ratio;
};

// Stresses from deep compression to past the tensile strengths, with exact zeros and NaNs, and
// some biaxial tensions 1e-13 above f_t, inside the onset test's margin; damage 0, 1 or
// between; a third of the tensile channel's points cracked.
State random_state(const Inputs& in, std::mt19937_64& rng) {
  auto unit = [&] { return Inputs::unit(rng); };
  auto some_damage = [&] {
    const double u = unit();
    return u < 0.5 ? 0.0 : u < 0.6 ? 1.0 : unit();
  };
  State s;
  s.resize(kParticles);
  for (int i = 0; i < kParticles; ++i) {
    s.sxx[i] = (-330.0 + 350.0 * unit()) * kMPa;
    s.syy[i] = (-330.0 + 350.0 * unit()) * kMPa;
    s.sxy[i] = (-70.0 + 140.0 * unit()) * kMPa;
    if (i % 97 == 0) s.sxx[i] = s.syy[i] = s.sxy[i] = 0.0;
    if (i % 499 == 0) s.syy[i] = std::numeric_limits<double>::quiet_NaN();
    s.damage[i] = some_damage();
    s.shear_damage[i] = some_damage();
    s.tensile_damage[i] = some_damage();
    if (unit() < 1.0 / 3.0) {
      const double angle = 6.283185307179586 * unit();
      s.crack_normal_x[i] = std::cos(angle);
      s.crack_normal_y[i] = std::sin(angle);
    }
    if (i % 53 == 1) {  // just past onset, inside the shear surface: the full return decides
      const double f_t = in.strength_scale[i] * in.minerals[in.mineral[i]].tensile_strength;
      s.sxx[i] = f_t * (1.0 + 1e-13);
      s.syy[i] = 0.5 * f_t;
      s.sxy[i] = 0.0;
      s.tensile_damage[i] = s.crack_normal_x[i] = s.crack_normal_y[i] = 0.0;
    }
  }
  return s;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// update() and project() on the whole range against each particle alone; also counts the
// particles the returns changed, so that both paths are seen to run.
void expect_batch_equals_particle_by_particle(const std::string& name, const CrackConfig& crack) {
  std::mt19937_64 rng(2026);
  const Inputs in(rng);
  const auto material = make_material(name, in.get(crack));
  const State start = random_state(in, rng);

  State batch = start, alone = start;
  material->update(batch, Range{0, kParticles});
  for (int i = 0; i < kParticles; ++i) material->update(alone, Range{i, i + 1});
#define ROCKFRAC_EXPECT_SAME_FIELD(field, unit, doc) \
  EXPECT_TRUE(same_bits(batch.field, alone.field)) << name << ": update, " #field;
  ROCKFRAC_STATE_FIELDS(ROCKFRAC_EXPECT_SAME_FIELD)
#undef ROCKFRAC_EXPECT_SAME_FIELD
  int changed = 0;
  for (int i = 0; i < kParticles; ++i)
    changed += batch.sxx[i] != start.sxx[i] || batch.syy[i] != start.syy[i] ||
               batch.sxy[i] != start.sxy[i];
  EXPECT_GT(changed, kParticles / 10) << name;
  EXPECT_LT(changed, kParticles * 9 / 10) << name;

  std::vector<double> sxx[2], syy[2], sxy[2];
  for (int k = 0; k < 2; ++k) sxx[k] = start.sxx, syy[k] = start.syy, sxy[k] = start.sxy;
  const StressSpan whole{sxx[0].data(), syy[0].data(), sxy[0].data()};
  const StressSpan one_by_one{sxx[1].data(), syy[1].data(), sxy[1].data()};
  material->project(start, whole, Range{0, kParticles});
  for (int i = 0; i < kParticles; ++i) material->project(start, one_by_one, Range{i, i + 1});
  EXPECT_TRUE(same_bits(sxx[0], sxx[1]) && same_bits(syy[0], syy[1]) && same_bits(sxy[0], sxy[1]))
      << name << ": project";
}

TEST(ElasticScreen, UtssTensileDamageBatchIsBitwiseParticleByParticle) {
  expect_batch_equals_particle_by_particle("utss_tensile_damage", CrackConfig{});
  CrackConfig isotropic;  // no screen: the loop of full returns
  isotropic.model = CrackModel::isotropic;
  expect_batch_equals_particle_by_particle("utss_tensile_damage", isotropic);
}

}  // namespace
}  // namespace rockfrac
