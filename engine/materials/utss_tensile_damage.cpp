// "utss_tensile_damage": the UTSS shear/crushing channel of "utss_damage" (docs/materials.md §1)
// with a tensile (mode I) crack channel before it (docs/materials.md §7, tensile_crack.h).
//
// Per particle and step: the tensile return (7.3) on the trial stress, then the UTSS return
// (4.6-4.7) on its result with the shear damage D_s; D_s grows from the plastic strain (4.5) as
// in utss_damage, d_t from the crack strain. The reported damage is D = max(D_s, d_t), so
// frames, crack detection and fragments read one field whatever the mechanism.
// Neither return can undo the other: the UTSS return scales the stress by k in (0, 1], which
// keeps s_hat <= S(kappa) (s_hat is linear in the stress, S >= 0) and the shear cap.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/material.h"
#include "engine/materials/tensile_crack.h"
#include "engine/materials/utss_channel.h"
#include "engine/state.h"

namespace rockfrac {

namespace {

constexpr const char* kName = "utss_tensile_damage";

class UtssTensileDamageMaterial final : public Material {
 public:
  explicit UtssTensileDamageMaterial(const MaterialInputs& in)
      : shear_minerals_(shear_channel_minerals(in)),
        utss_(shear_channel_inputs(in, shear_minerals_), kName),
        options_(in.crack) {
    utss_.require(in.poisson_ratio && in.poisson_ratio->size() == in.mineral->size(),
                  "poisson_ratio must have one entry per particle");
    utss_.require(options_.friction >= 0.0 && std::isfinite(options_.friction),
                  "crack friction must be >= 0");
    // A fixed crack cannot relax a Poisson extension: under uniaxial compression with free
    // sides, sigma_nn - nu sigma_tt <= S would need a crack strain along the load, which
    // n (x) n does not have, and the return has no solution (docs/materials.md §7.5).
    utss_.require(!(options_.driver == CrackDriver::strain &&
                    options_.model == CrackModel::directional),
                  "solver.crack.driver = strain needs solver.crack.model = isotropic (a fixed "
                  "crack cannot relax a Poisson extension; docs/materials.md §7.5)");
    points_.resize(in.mineral->size());
    for (int i = 0; i < utss_.size(); ++i) points_[i] = crack_point(in, i);
  }

  std::string_view name() const override { return kName; }

  // Two particles at a time; those certainly elastic in both channels are left as they are.
  void project(const State& state, StressSpan stress, Range range) const override {
    utss_.check(range);
    auto full = [&](int i) {
      const crack::CrackReturn t = tensile_return(state, i, stress, false);
      store_stress(stress, i, utss_.return_particle(i, state.shear_damage[i], t.stress).stress);
    };
    screened(state, stress, range, nullptr, [](int) {}, full);
  }

  void update(State& state, Range range) const override {
    utss_.check(range);
    // The message is built only on failure: step() allocates nothing.
    if (state.size() < static_cast<std::size_t>(range.end))
      utss_.require(false, "state smaller than range");
    const StressSpan stress{state.sxx.data(), state.syy.data(), state.sxy.data()};
    auto reported_damage = [&](int i) {
      state.damage[i] = std::max(state.shear_damage[i], state.tensile_damage[i]);
    };
    auto full = [&](int i) {
      const crack::CrackReturn t = tensile_return(state, i, stress, true);
      state.tensile_damage[i] = t.state.damage;
      state.crack_normal_x[i] = t.state.nx;
      state.crack_normal_y[i] = t.state.ny;
      const utss::ReturnResult r = utss_.return_particle(i, state.shear_damage[i], t.stress);
      store_stress(stress, i, r.stress);
      if (r.plastic_strain_increment > 0.0) {
        state.plastic_strain[i] += r.plastic_strain_increment;
        state.shear_damage[i] = utss_.damage_after(i, state.shear_damage[i], r);
      }
      reported_damage(i);
    };
    // the screen stores a passed particle's stress and d_t; its normal and shear damage stay
    screened(state, stress, range, state.tensile_damage.data(), reported_damage, full);
  }

 private:
  // 7.4: the minerals of the shear channel, sigma_t,s = factor sigma_t (<= sigma_c).
  static std::vector<MineralProperties> shear_channel_minerals(const MaterialInputs& in) {
    if (!in.minerals) return {};
    const double factor = in.crack.shear_tension_factor;
    if (!(factor >= 1.0 && std::isfinite(factor)))
      throw std::invalid_argument(std::string(kName) + ": crack shear_tension_factor must be >= 1");
    std::vector<MineralProperties> minerals = *in.minerals;
    for (MineralProperties& k : minerals)
      k.tensile_strength = std::min(k.compressive_strength, factor * k.tensile_strength);
    return minerals;
  }
  static MaterialInputs shear_channel_inputs(MaterialInputs in,
                                             const std::vector<MineralProperties>& minerals) {
    if (in.minerals) in.minerals = &minerals;
    return in;
  }

  crack::CrackPoint crack_point(const MaterialInputs& in, int i) const {
    const MineralProperties& k = (*in.minerals)[utss_.mineral(i)];
    crack::CrackPoint p;
    p.tensile_strength = (*in.strength_scale)[i] * k.tensile_strength;  // w_i sigma_t,k
    p.ultimate_strain =
        crack::ultimate_crack_strain(k.fracture_energy, p.tensile_strength, in.smoothing_length);
    p.youngs_modulus = (*in.youngs_modulus)[i];
    p.poisson_ratio = (*in.poisson_ratio)[i];
    // Snap-back: the softening modulus f_t / eps_u must stay below E, i.e. the band
    // w = 2h below 2 l_ch = 2 E G_f / f_t^2 (docs/materials.md §7.2).
    const double band = 2.0 * in.smoothing_length;
    const double limit = 2.0 * p.youngs_modulus * k.fracture_energy /
                         (p.tensile_strength * p.tensile_strength);
    if (!(p.tensile_strength / p.ultimate_strain < p.youngs_modulus))  // message on failure only
      utss_.fail("mineral '" + k.name + "', particle " + std::to_string(i) +
                 ": crack band 2h = " + std::to_string(band) +
                 " m is wider than 2 E G_f / sigma_t^2 = " + std::to_string(limit) +
                 " m (snap-back); lower h or raise fracture_energy");
    return p;
  }

  // passed(i) for the particles of `range` that the elastic screen passes, with their stress
  // (and, where `evolved_damage` is given, their d_t: the update) set to the returns' result,
  // full(i) for the others; full(i) for all of them under the isotropic model, which has no
  // screen.
  template <class Passed, class Full>
  [[gnu::always_inline]] void screened(const State& state, const StressSpan& stress, Range range,
                                       double* evolved_damage, Passed&& passed,
                                       Full&& full) const {
    if (options_.model != CrackModel::directional) {
      for (int i = range.begin; i < range.end; ++i) full(i);
      return;
    }
    lanes::screen_in_lanes(
        range.begin, range.end,
        [&](int i) { return return_if_elastic(state, stress, evolved_damage, i); }, passed, full);
  }

  // The particles i, i + 1 (bits(), lane l = i + l) whose two returns are certainly elastic
  // (directional model, issue 12), with their stresses set to what the returns give; the
  // others' are left to the full returns. Lane by lane as the scalar returns (tensile_return,
  // then return_particle):
  //  - uncracked and certainly below onset (crack::certainly_intact): the trial stress stays;
  //  - cracked: directional_return's stress, taken to the crack frame, opened where
  //    s_hat > f_t (1 - d_t) (crack::open_crack; the new d_t stored in evolved_damage[i] when
  //    given, else d_t stays, as in the predictor), its shear capped and taken back;
  //  - and that stress certainly admissible in the shear channel
  //    (UtssChannel::certainly_admissible), where the shear return leaves it as it is.
  [[gnu::always_inline]] int return_if_elastic(const State& state, const StressSpan& stress,
                                               double* evolved_damage, int i) const {
    using lanes::Lanes;
    using lanes::load;
    const utss::InPlaneStress<Lanes> trial = {load(stress.sxx + i), load(stress.syy + i),
                                              load(stress.sxy + i)};
    const Lanes nx = load(&state.crack_normal_x[i]), ny = load(&state.crack_normal_y[i]);
    const lanes::Mask cracked = (nx != 0.0) | (ny != 0.0);
    const Lanes f_t = lanes::gather(i, [&](int k) { return points_[k].tensile_strength; });
    const Lanes nu = lanes::gather(i, [&](int k) { return points_[k].poisson_ratio; });
    const Lanes d_t = load(&state.tensile_damage[i]);
    const Lanes strength = f_t * (1.0 - d_t);

    // the crack returns' stress: the trial's where uncracked; the crack frame's work only where
    // a lane is cracked (most particles never are, and they lie together)
    utss::InPlaneStress<Lanes> returned = trial;
    lanes::Mask crack_returned = {};  // cracked lanes of a number s_hat (not NaN)
    Lanes new_d_t = d_t;
    const int cracked_bits = lanes::bits(cracked);
    if (cracked_bits != 0) {
      crack::CrackFrameStress<Lanes> c = crack::to_crack_frame(trial, nx, ny);
      const Lanes s_hat = crack::driving_stress(options_.driver, c.nn, c.tt, nu);
      const lanes::Mask opening = s_hat > strength;
      crack_returned = opening | (s_hat <= strength);
      if (lanes::bits(cracked & opening) != 0) {
        crack::CrackFrameStress<Lanes> opened = c;
        const Lanes grown = crack::open_crack(
            options_.driver, s_hat, d_t, f_t,
            lanes::gather(i, [&](int k) { return points_[k].ultimate_strain; }),
            lanes::gather(i, [&](int k) { return points_[k].youngs_modulus; }), nu,
            evolved_damage != nullptr, opened);
        c.nn = opening ? opened.nn : c.nn;
        c.tt = opening ? opened.tt : c.tt;
        new_d_t = opening ? grown : d_t;
      }
      c.nt = crack::capped_shear(c, new_d_t, f_t, options_.friction);
      const utss::InPlaneStress<Lanes> back = crack::from_crack_frame(c, nx, ny);
      returned = {cracked ? back.sxx : trial.sxx, cracked ? back.syy : trial.syy,
                  cracked ? back.sxy : trial.sxy};
    }
    const utss::MohrCircle<Lanes> result =
        utss::mohr_circle(returned.sxx, returned.syy, returned.sxy);
    const lanes::Mask crack_elastic =
        cracked ? crack_returned
                : crack::below_onset_with_margin(options_.driver, result, nu, strength);
    const lanes::Mask shear_elastic =
        utss_.certainly_admissible(i, load(&state.shear_damage[i]), result.centre, result.radius);
    const int passed = lanes::bits(crack_elastic & shear_elastic);
    const int cracked_passed = passed & cracked_bits;  // the uncracked keep their trial stress
    if (cracked_passed != 0)
      for (int l = 0; l < lanes::kCount; ++l) {
        if (!(cracked_passed >> l & 1)) continue;
        store_stress(stress, i + l, {result.sxx[l], result.syy[l], result.sxy[l]});
        if (evolved_damage != nullptr) evolved_damage[i + l] = new_d_t[l];
      }
    return passed;
  }

  crack::CrackReturn tensile_return(const State& state, int i, const StressSpan& stress,
                                    bool evolve) const {
    const crack::CrackState c{state.tensile_damage[i], state.crack_normal_x[i],
                              state.crack_normal_y[i]};
    const utss::PlaneStress trial = stress_at(stress, i);
    if (crack::certainly_intact(options_, points_[i], c, trial)) return {trial, c};
    return crack::tensile_return(options_, points_[i], c, trial, evolve);
  }

  std::vector<MineralProperties> shear_minerals_;  // the shear channel's (7.4)
  UtssChannel utss_;
  CrackConfig options_;
  std::vector<crack::CrackPoint> points_;  // per particle
};

}  // namespace

std::shared_ptr<const Material> make_utss_tensile_damage_material(const MaterialInputs& in) {
  return std::make_shared<UtssTensileDamageMaterial>(in);
}

}  // namespace rockfrac
