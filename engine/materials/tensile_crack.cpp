// The tensile crack channel (see tensile_crack.h for the equations, docs/materials.md §7).
#include "engine/materials/tensile_crack.h"

#include <algorithm>
#include <cmath>

namespace rockfrac::crack {

namespace {

// Unit vector of the largest in-plane principal stress (x for an isotropic stress).
void principal_direction(const utss::PlaneStress& s, double& nx, double& ny) {
  const double angle = 0.5 * std::atan2(2.0 * s.sxy, s.sxx - s.syy);
  nx = std::cos(angle);
  ny = std::sin(angle);
}

CrackReturn directional_return(const CrackConfig& o, const CrackPoint& p, CrackState state,
                               const utss::PlaneStress& trial, bool evolve) {
  if (certainly_intact(o, p, state, trial)) return {trial, state};  // as the rotated test below
  double nx = state.nx, ny = state.ny;
  if (!state.cracked()) principal_direction(trial, nx, ny);
  CrackFrameStress<double> c = to_crack_frame(trial, nx, ny);
  const double nu = p.poisson_ratio;
  const double s_hat = driving_stress(o.driver, c.nn, c.tt, nu);
  const double strength = p.tensile_strength * (1.0 - state.damage);
  if (!state.cracked() && s_hat <= strength) return {trial, state};  // intact, below onset
  if (s_hat > strength) {
    const double new_damage = open_crack(o.driver, s_hat, state.damage, p.tensile_strength,
                                         p.ultimate_strain, p.youngs_modulus, nu, evolve, c);
    if (evolve) state = {new_damage, nx, ny};
  }
  c.nt = capped_shear(c, state.damage, p.tensile_strength, o.friction);
  return {from_crack_frame(c, nx, ny), state};
}

CrackReturn isotropic_return(const CrackConfig& o, const CrackPoint& p, CrackState state,
                             const utss::PlaneStress& trial, bool evolve) {
  const double centre = utss::mohr_centre(trial), radius = utss::mohr_radius(trial);
  const double s_hat = driving_stress(o.driver, centre + radius, centre - radius, p.poisson_ratio);
  const double strength = p.tensile_strength * (1.0 - state.damage);
  if (s_hat <= strength) return {trial, state};
  double new_damage = state.damage;
  const double kappa =
      crack_strain_increment(s_hat, state.damage, p.tensile_strength, p.ultimate_strain,
                             p.youngs_modulus, evolve, new_damage);
  const double k = (s_hat - p.youngs_modulus * kappa) / s_hat;
  if (evolve) {
    principal_direction(trial, state.nx, state.ny);
    state.damage = new_damage;
  }
  return {utss::scaled(trial, std::max(0.0, k)), state};
}

}  // namespace

CrackReturn tensile_return(const CrackConfig& options, const CrackPoint& point,
                           const CrackState& state, const utss::PlaneStress& trial, bool evolve) {
  if (options.model == CrackModel::isotropic)
    return isotropic_return(options, point, state, trial, evolve);
  return directional_return(options, point, state, trial, evolve);
}

}  // namespace rockfrac::crack
