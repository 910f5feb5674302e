// The constitutive-model interface: materials plug in by name and work on index ranges
// (a batch interface, never a virtual call per particle), so a material can run on a
// single material point with no neighbours at all.
//
// Every material shares the hypoelastic plane-stress stress rate with Jaumann terms
// (docs/engine.md §3.5, stage "stress rate" of step()); a material adds what happens after the
// elastic trial: the strength check, the return mapping and damage (docs/materials.md §1,
// docs/engine.md §6 stages 0 and 6).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/config.h"

namespace rockfrac {

struct State;

// Half-open range of particle indices [begin, end).
struct Range {
  int begin = 0;
  int end = 0;
};

// In-plane stress components of a set of particles (tension positive) [Pa].
struct StressSpan {
  double* sxx;
  double* syy;
  double* sxy;
};

// What a material is built from: per-particle mineral and Weibull scales, in engine order.
struct MaterialInputs {
  const std::vector<MineralProperties>* minerals = nullptr;
  const std::vector<int>* mineral = nullptr;            // per particle
  const std::vector<double>* strength_scale = nullptr;  // Weibull w per particle
  const std::vector<double>* youngs_modulus = nullptr;  // E_i per particle [Pa]
  double smoothing_length = 0.0;                        // h [m] (crack-band width 2h)
  const std::vector<double>* poisson_ratio = nullptr;   // nu_i per particle [-] (tensile channel)
  CrackConfig crack;                                    // the tensile channel's options
};

class Material {
 public:
  virtual ~Material() = default;
  virtual std::string_view name() const = 0;

  // Predictor (section 6, stage 0): return the predicted stress to the current strength
  // surface with damage frozen; `state` holds the damage (and crack) fields, not the stress.
  virtual void project(const State& state, StressSpan stress, Range range) const = 0;

  // Corrector (section 6, stage 6): strength check of the trial stress in `state`, return
  // mapping, damage and plastic strain update.
  virtual void update(State& state, Range range) const = 0;
};

// Build the material registered under `name` ("elastic", "utss_damage", "utss_tensile_damage"). Throws
// std::invalid_argument listing the registered names if `name` is unknown.
std::shared_ptr<const Material> make_material(std::string_view name, const MaterialInputs& in);

// The names make_material accepts.
std::vector<std::string> material_names();

}  // namespace rockfrac
