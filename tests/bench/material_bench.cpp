// rockfrac_bench_material: cost per particle of the material update (docs/engine.md §6,
// stage 7), the call the SPH solver makes for every particle every step: utss_damage (the
// paper preset's material), then utss_tensile_damage (the default granite's: directional
// crack, stress driver, friction 0.6, shear_tension_factor 3, as scenarios/base/granite.toml).
//
//   build/tests/bench/rockfrac_bench_material [sweeps]      (default 400 sweeps per timing)
//
// 12,000 particles of the code's default minerals (6:3:1, mean-preserving Weibull w with
// m = 50, 5, 10). Each case fills the stresses along random directions at a fraction of the
// particle's current surface: elastic cases below it (0-0.9), plastic cases above it
// (1.05-2); for utss_tensile_damage also cases with every particle cracked. Sweeps that change the
// states (returns, tension cuts) restore stress, damage and plastic strain from a copy before each
// sweep; the restore is timed alone and subtracted. Each figure is the minimum of 7 timings of
// thread CPU time.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <random>
#include <string_view>
#include <vector>

#include "engine/config.h"
#include "engine/material.h"
#include "engine/materials/utss.h"
#include "engine/state.h"

namespace rockfrac {
namespace {

constexpr int kParticles = 12000;

struct Granite {
  std::vector<MineralProperties> minerals = default_granite_minerals();
  std::vector<int> mineral;
  std::vector<double> strength_scale;
  std::vector<double> youngs_modulus;
  std::vector<double> poisson_ratio;

  explicit Granite(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < kParticles; ++i) {
      const double pick = u(rng);
      const int k = pick < 0.6 ? 0 : (pick < 0.9 ? 1 : 2);
      const double m = minerals[k].weibull_m;
      mineral.push_back(k);
      strength_scale.push_back(std::pow(-std::log(1.0 - u(rng)), 1.0 / m) /
                               std::tgamma(1.0 + 1.0 / m));
      youngs_modulus.push_back(minerals[k].youngs_modulus);
      poisson_ratio.push_back(minerals[k].poisson_ratio);
    }
  }
  MaterialInputs inputs() const {
    CrackConfig crack;  // the default granite's tensile channel (scenarios/base/granite.toml)
    crack.shear_tension_factor = 3.0;
    return {&minerals, &mineral, &strength_scale, &youngs_modulus, 0.4e-3, &poisson_ratio, crack};
  }
};

// Stresses along random directions at fraction [lo, hi) of each particle's surface for
// damage drawn by `damage_of` (D of utss_damage, D_s of utss_tensile_damage). `compressive`
// keeps both in-plane principal stresses <= 0; `added_tension` [Pa] then adds an isotropic
// tension drawn in [0, added_tension), which the tension cut removes again at D = 1.
// `cracked`: every particle has a crack of random normal and tensile damage 0.5 (the tensile
// channel's full path).
State make_states(const Material& material, std::mt19937_64& rng, double lo, double hi,
                  const std::function<double()>& damage_of, bool compressive,
                  double added_tension = 0.0, bool cracked = false) {
  State s;
  s.resize(kParticles);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> fraction(lo, hi);
  for (int i = 0; i < kParticles; ++i) {
    s.damage[i] = s.shear_damage[i] = damage_of();
    if (cracked) {
      const double angle = 2.0 * std::acos(-1.0) * fraction(rng);
      s.crack_normal_x[i] = std::cos(angle);
      s.crack_normal_y[i] = std::sin(angle);
      s.tensile_damage[i] = 0.5;
    }
    utss::PlaneStress d{g(rng), g(rng), g(rng)};
    if (compressive)
      d = {-std::abs(d.sxx) - std::abs(d.sxy), -std::abs(d.syy) - std::abs(d.sxy), d.sxy};
    s.sxx[i] = 1e12 * d.sxx;  // far outside: project() puts it on the surface
    s.syy[i] = 1e12 * d.syy;
    s.sxy[i] = 1e12 * d.sxy;
  }
  material.project(s, StressSpan{s.sxx.data(), s.syy.data(), s.sxy.data()}, Range{0, kParticles});
  for (int i = 0; i < kParticles; ++i) {
    const double f = fraction(rng);
    const double t = added_tension * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    s.sxx[i] = f * s.sxx[i] + t;
    s.syy[i] = f * s.syy[i] + t;
    s.sxy[i] *= f;
  }
  return s;
}

double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

// Thread CPU time (not wall time: the machine is shared, and descheduled time is not ours),
// the minimum of 7 timings of `sweeps` sweeps, per particle [ns].
double min_ns_per_particle(int sweeps, const std::function<void()>& sweep) {
  double best = 1e300;
  for (int t = 0; t < 7; ++t) {
    const double start = thread_cpu_ns();
    for (int n = 0; n < sweeps; ++n) sweep();
    best = std::min(best, (thread_cpu_ns() - start) / (static_cast<double>(sweeps) * kParticles));
  }
  return best;
}

void restore(State& s, const State& from) {
  std::copy(from.sxx.begin(), from.sxx.end(), s.sxx.begin());
  std::copy(from.syy.begin(), from.syy.end(), s.syy.begin());
  std::copy(from.sxy.begin(), from.sxy.end(), s.sxy.begin());
  std::copy(from.damage.begin(), from.damage.end(), s.damage.begin());
  std::copy(from.plastic_strain.begin(), from.plastic_strain.end(), s.plastic_strain.begin());
  std::copy(from.shear_damage.begin(), from.shear_damage.end(), s.shear_damage.begin());
  std::copy(from.tensile_damage.begin(), from.tensile_damage.end(), s.tensile_damage.begin());
  std::copy(from.crack_normal_x.begin(), from.crack_normal_x.end(), s.crack_normal_x.begin());
  std::copy(from.crack_normal_y.begin(), from.crack_normal_y.end(), s.crack_normal_y.begin());
}

// `restore_each_sweep`: the update changes the states (a return or the tension cut), so restore
// them before each sweep and subtract the restore time.
void run_case(const char* label, const Material& material, const State& initial,
              bool restore_each_sweep, int sweeps) {
  State s = initial;
  const Range all{0, kParticles};
  double ns = 0.0;
  if (!restore_each_sweep) {
    ns = min_ns_per_particle(sweeps, [&] { material.update(s, all); });
  } else {
    const double with_restore = min_ns_per_particle(sweeps, [&] {
      restore(s, initial);
      material.update(s, all);
    });
    const double restore_only = min_ns_per_particle(sweeps, [&] { restore(s, initial); });
    ns = with_restore - restore_only;
    restore(s, initial);
    material.update(s, all);
  }
  // Checksum so the work cannot be optimised away, and a sanity figure of the case.
  double sum = 0.0;
  int yielded = 0, cracked = 0;
  for (int i = 0; i < kParticles; ++i) {
    sum += s.sxx[i] + s.damage[i];
    yielded += s.plastic_strain[i] > 0.0;
    cracked += s.crack_normal_x[i] != 0.0 || s.crack_normal_y[i] != 0.0;
  }
  std::printf("%-44s %8.1f ns/particle   (yielded %5d, cracked %5d of %d, checksum %.3e)\n", label,
              ns, yielded, cracked, kParticles, sum);
}

}  // namespace
}  // namespace rockfrac

int main(int argc, char** argv) {
  using namespace rockfrac;
  const int sweeps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 400;
  std::mt19937_64 rng(808359);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Granite granite(rng);
  const auto zero = [] { return 0.0; };
  const auto partial = [&] { return 0.05 + 0.9 * u(rng); };
  const auto broken = [] { return 1.0; };

  std::printf(
      "rockfrac_bench_material: %d particles, %d sweeps per timing, min of 7 (thread CPU time)\n",
      kParticles, sweeps);
  for (const char* name : {"utss_damage", "utss_tensile_damage"}) {
    const auto material = make_material(name, granite.inputs());
    const bool tensile = std::string_view(name) == "utss_tensile_damage";
    std::printf("%s:\n", name);
    auto states = [&](double lo, double hi, const std::function<double()>& damage_of,
                      bool compressive, double added_tension = 0.0, bool cracked = false) {
      return make_states(*material, rng, lo, hi, damage_of, compressive, added_tension, cracked);
    };
    // the elastic cases leave the states as they are, so they are not restored
    run_case("elastic, D = 0", *material, states(0.0, 0.9, zero, false), false, sweeps);
    run_case("elastic, 0 < D < 1", *material, states(0.0, 0.9, partial, false), false, sweeps);
    run_case("elastic, D = 1", *material, states(0.0, 0.9, broken, false), false, sweeps);
    run_case("D = 1, + isotropic tension 0-20 MPa (cut)", *material,
             states(0.0, 0.9, broken, false, 20e6), true, sweeps);
    run_case("plastic, D = 0 (closed-form k)", *material, states(1.05, 2.0, zero, false), true,
             sweeps);
    run_case("plastic, 0 < D < 1, compression (Newton k)", *material,
             states(1.05, 2.0, partial, true), true, sweeps);
    if (tensile) {
      run_case("cracked (d_t = 0.5), D_s = 0, elastic", *material,
               states(0.0, 0.9, zero, false, 0.0, true), true, sweeps);
      run_case("cracked (d_t = 0.5), D_s = 0, beyond", *material,
               states(1.05, 2.0, zero, false, 0.0, true), true, sweeps);
    }
  }

  // The return scale alone: safeguarded Newton against the 50-step reference bisection on
  // the same plastic compressive states with 0 < D < 1.
  const utss::Surfaces surfaces(utss::TwinShear(1.0 / 16.0, 0.75), 0.8, 0.6);
  const utss::PointStrength strength{10e6, 160e6};
  std::vector<utss::PlaneStress> trials;
  std::vector<double> damage;
  for (int i = 0; i < kParticles; ++i) {
    const double q = 100e6 + 300e6 * u(rng);
    trials.push_back({-q, -q * u(rng), 0.2 * q * (u(rng) - 0.5)});
    damage.push_back(0.05 + 0.9 * u(rng));
  }
  double sink = 0.0;
  const int scale_sweeps = std::max(1, sweeps / 20);
  const double newton = min_ns_per_particle(scale_sweeps, [&] {
    for (int i = 0; i < kParticles; ++i)
      sink += utss::return_to_surface(surfaces, strength, damage[i], 69e9, trials[i]).scale;
  });
  const double bisection = min_ns_per_particle(scale_sweeps, [&] {
    for (int i = 0; i < kParticles; ++i)
      sink += utss::return_scale_bisection(surfaces, strength, damage[i], trials[i]);
  });
  std::printf("%-44s %8.1f ns/particle\n", "return_to_surface (Newton), 0 < D < 1", newton);
  std::printf("%-44s %8.1f ns/particle   (sink %.3e)\n", "return_scale_bisection, 50 steps",
              bisection, sink);
  return 0;
}
