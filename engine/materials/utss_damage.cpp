// "utss_damage": the elastoplastic damage model on Yu's unified twin shear strength criterion
// (docs/materials.md §1; stages 0 and 7 of docs/engine.md §6). Intact and fractured surfaces with
// damage interpolation (4.4, JH-2-like [DEFAULT]), damage from plastic strain over a
// pressure-dependent failure strain with a crack-band floor (4.5 [DEFAULT]), no tension at
// D = 1 (4.6 [DEFAULT]), proportional return in plane stress (4.7 [DEFAULT]). The equations
// are in engine/materials/utss.h, the per-particle constants in utss_channel.h; parameters and
// provenance in docs/materials.md.
// Elastic moduli are not degraded: damage only shrinks the strength surface.
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/limits.h"
#include "engine/material.h"
#include "engine/materials/utss_channel.h"
#include "engine/state.h"

namespace rockfrac {

UtssChannel::UtssChannel(const MaterialInputs& in, std::string who) : who_(std::move(who)) {
  require(in.minerals && !in.minerals->empty(), "no minerals given");
  require(in.mineral && in.strength_scale && in.youngs_modulus,
          "mineral, strength_scale and youngs_modulus are required");
  const std::size_t n = in.mineral->size();
  require(in.strength_scale->size() == n && in.youngs_modulus->size() == n,
          "mineral, strength_scale and youngs_modulus must have one entry per particle");
  require(in.smoothing_length > 0.0, "smoothing_length must be > 0");
  for (const auto& k : *in.minerals) laws_.push_back(mineral_law(k));

  mineral_ = *in.mineral;
  strength_.resize(n);
  min_failure_strain_.resize(n);
  youngs_modulus_ = *in.youngs_modulus;
  for (std::size_t i = 0; i < n; ++i) {
    const int k = mineral_[i];
    // per particle: the messages are built only on failure
    if (!(k >= 0 && k < static_cast<int>(laws_.size())))
      fail("particle " + std::to_string(i) + " has mineral index " + std::to_string(k));
    const double w = (*in.strength_scale)[i];
    if (!(w > 0.0 && std::isfinite(w)))
      fail("particle " + std::to_string(i) + " has strength scale " + std::to_string(w));
    if (!(youngs_modulus_[i] > 0.0)) fail("particle " + std::to_string(i) + " has E <= 0");
    const MineralProperties& props = (*in.minerals)[k];
    strength_[i] = {w * props.tensile_strength, w * props.compressive_strength};
    min_failure_strain_[i] = utss::crack_band_failure_strain(
        props.fracture_energy, strength_[i].sigma_t, in.smoothing_length,
        props.tensile_strength / props.compressive_strength);
  }
}

void UtssChannel::require(bool ok, const std::string& what) const {
  if (!ok) fail(what);
}

void UtssChannel::fail(const std::string& what) const {
  throw std::invalid_argument(who_ + ": " + what);
}

void UtssChannel::check(Range range) const {
  if (range.begin < 0 || range.end > size() || range.begin > range.end)
    throw std::out_of_range(who_ + ": particle range [" + std::to_string(range.begin) + ", " +
                            std::to_string(range.end) + ") outside the " +
                            std::to_string(size()) + " particles");
}

UtssChannel::MineralLaw UtssChannel::mineral_law(const MineralProperties& k) const {
  const std::string who = "mineral '" + k.name + "': ";
  require(k.tensile_strength > 0.0, who + "tensile_strength must be > 0");
  require(k.compressive_strength >= k.tensile_strength,
          who + "compressive_strength must be >= tensile_strength (alpha <= 1)");
  require(k.utss_b >= 0.0 && k.utss_b <= limits::max_utss_b, who + "utss_b must lie in [0, 1]");
  require(k.fractured_B > 0.0, who + "fractured_B must be > 0");
  require(k.fractured_M > 0.0 && k.fractured_M < limits::max_fractured_M,
          who + "fractured_M must lie in (0, 1)");
  require(k.damage_D1 > 0.0, who + "damage_D1 must be > 0");
  require(k.damage_D2 > 0.0, who + "damage_D2 must be > 0");
  require(k.fracture_energy > 0.0, who + "fracture_energy must be > 0");
  MineralLaw law;
  law.surfaces =
      utss::Surfaces(utss::TwinShear(k.tensile_strength / k.compressive_strength, k.utss_b),
                     k.fractured_B, k.fractured_M);
  law.damage = {k.damage_D1, k.damage_D2};
  return law;
}

namespace {

class UtssDamageMaterial final : public Material {
 public:
  explicit UtssDamageMaterial(const MaterialInputs& in) : channel_(in, "utss_damage") {}

  std::string_view name() const override { return "utss_damage"; }

  void project(const State& state, StressSpan stress, Range range) const override {
    channel_.check(range);
    const double* damage = state.damage.data();
    for (int i = range.begin; i < range.end; ++i) {
      store_stress(stress, i, channel_.return_particle(i, damage[i], stress_at(stress, i)).stress);
    }
  }

  void update(State& state, Range range) const override {
    channel_.check(range);
    // The message is built only on failure: step() allocates nothing.
    if (state.size() < static_cast<std::size_t>(range.end))
      channel_.require(false, "state smaller than range");
    const StressSpan stress{state.sxx.data(), state.syy.data(), state.sxy.data()};
    double* damage = state.damage.data();
    double* plastic_strain = state.plastic_strain.data();
    for (int i = range.begin; i < range.end; ++i) {
      const utss::ReturnResult r = channel_.return_particle(i, damage[i], stress_at(stress, i));
      // The stress is written even when admissible: at D = 1 the tension cut may have changed it.
      store_stress(stress, i, r.stress);
      if (r.plastic_strain_increment <= 0.0) continue;  // no return: damage unchanged
      plastic_strain[i] += r.plastic_strain_increment;
      damage[i] = channel_.damage_after(i, damage[i], r);
    }
  }

 private:
  UtssChannel channel_;
};

}  // namespace

std::shared_ptr<const Material> make_utss_damage_material(const MaterialInputs& in) {
  return std::make_shared<UtssDamageMaterial>(in);
}

}  // namespace rockfrac
