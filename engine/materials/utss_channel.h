// The UTSS shear/crushing channel on index ranges (docs/materials.md §1): the per-mineral
// surfaces and damage law, the per-particle Weibull-scaled strengths, crack-band floors and
// moduli. "utss_damage" is this channel alone; "utss_tensile_damage" runs it after its tensile
// channel (docs/materials.md §7).
//
// Per particle i of mineral k with Weibull scale w_i:
//   sigma_t,i = w_i sigma_t,k,  sigma_c,i = w_i sigma_c,k,  alpha_k = sigma_t,k / sigma_c,k,
//   eps_f_min,i = G_f,k / (2 A(alpha_k) sigma_t,i h), A the softening area (utss.h).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "engine/material.h"
#include "engine/materials/lanes.h"
#include "engine/materials/utss.h"

namespace rockfrac {

// Particle i's in-plane stress read from and written back to a StressSpan [Pa].
inline utss::PlaneStress stress_at(const StressSpan& s, int i) {
  return {s.sxx[i], s.syy[i], s.sxy[i]};
}
inline void store_stress(const StressSpan& s, int i, const utss::PlaneStress& value) {
  s.sxx[i] = value.sxx;
  s.syy[i] = value.syy;
  s.sxy[i] = value.sxy;
}

class UtssChannel {
 public:
  // Validates the inputs and every mineral; throws std::invalid_argument prefixed by `who`.
  UtssChannel(const MaterialInputs& in, std::string who);

  // 4.6-4.7 on one trial stress with damage D frozen.
  utss::ReturnResult return_particle(int i, double damage, const utss::PlaneStress& trial) const {
    return utss::return_to_surface(laws_[mineral_[i]].surfaces, strength_[i], damage,
                                   youngs_modulus_[i], trial);
  }

  // 4.5: D + d_eps_p / eps_f(p_c) after a return r, at most 1.
  double damage_after(int i, double damage, const utss::ReturnResult& r) const {
    const double eps_f = utss::failure_strain(laws_[mineral_[i]].damage, strength_[i],
                                              min_failure_strain_[i], r.pressure);
    return std::min(1.0, damage + r.plastic_strain_increment / eps_f);
  }

  // The lanes of particles i, i + 1 whose trial stress, of Mohr circle (centre, radius), is
  // certainly admissible at damage D < 1 by is_admissible's first test,
  // sqrt(J2) g(theta) <= (1 - D) g Y_i: return_particle would return it as it is, with no
  // plastic strain (issue 12). The lanes run return_to_surface's own expressions (utss.h's
  // templates), so the answer is the scalar test's; a NaN fails it.
  [[gnu::always_inline]] lanes::Mask certainly_admissible(int i, const lanes::Lanes& damage,
                                                          const lanes::Lanes& centre,
                                                          const lanes::Lanes& radius) const {
    using lanes::Lanes;
    const utss::Principal<Lanes> principal = utss::principal_stresses(centre, radius);
    const utss::TwinShearWeights<Lanes> w = weights_of_lanes(i);
    const Lanes q = utss::twin_shear_equivalent_stress(principal, w);
    const Lanes sigma_t = lanes::gather(i, [&](int k) { return strength_[k].sigma_t; });
    const Lanes intact = utss::scaled_intact_strength(sigma_t, w.alpha, utss::pressure(principal));
    return (damage < 1.0) & utss::within_damaged_intact(q, damage, intact);
  }

  // The twin-shear weights of particles i, i + 1's minerals, one per lane.
  [[gnu::always_inline]] utss::TwinShearWeights<lanes::Lanes> weights_of_lanes(int i) const {
    using Weights = utss::TwinShearWeights<double>;
    auto per_lane = [&](double Weights::*weight) {
      return lanes::gather(i, [&](int k) { return shape_of(k).weights().*weight; });
    };
    return {per_lane(&Weights::alpha), per_lane(&Weights::b), per_lane(&Weights::one_plus_alpha),
            per_lane(&Weights::minor_weight), per_lane(&Weights::major_weight)};
  }

  const utss::PointStrength& strength(int i) const { return strength_[i]; }
  const utss::TwinShear& shape_of(int i) const { return laws_[mineral_[i]].surfaces.shape(); }
  int mineral(int i) const { return mineral_[i]; }
  int size() const { return static_cast<int>(mineral_.size()); }

  // Throws std::out_of_range naming `who` when range is not within the particles.
  void check(Range range) const;
  // Throws std::invalid_argument prefixed by `who` when !ok.
  void require(bool ok, const std::string& what) const;
  // Throws std::invalid_argument prefixed by `who`: for messages built only on failure.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  struct MineralLaw {
    utss::Surfaces surfaces;
    utss::DamageLaw damage;
  };
  MineralLaw mineral_law(const MineralProperties& k) const;

  std::string who_;
  std::vector<MineralLaw> laws_;               // per mineral
  std::vector<int> mineral_;                   // per particle
  std::vector<utss::PointStrength> strength_;  // sigma_t,i, sigma_c,i [Pa]
  std::vector<double> min_failure_strain_;     // eps_f_min,i [-]
  std::vector<double> youngs_modulus_;         // E_i [Pa]
};

}  // namespace rockfrac
