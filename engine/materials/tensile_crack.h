// The tensile (mode I) crack channel of "utss_tensile_damage" (docs/materials.md §7): a smeared
// crack with linear crack-band softening, driven by the largest in-plane principal extension
// (or stress), directional (fixed crack normal) or isotropic (rotating, whole tensor scaled).
//
// Per particle with tensile strength f_t = sigma_t,i [Pa], E, nu and G_f of its mineral:
//   7.1 driving stress  s_hat = sigma_1 - nu sigma_2 = E eps_1 (strain driver: the largest
//       in-plane principal elastic extension of plane stress) or s_hat = sigma_1 (stress driver),
//       sigma_1 >= sigma_2 the in-plane principal stresses; on a fixed crack n (directional)
//       s_hat = sigma_nn - nu sigma_tt (strain) or sigma_nn (stress), t = (-n_y, n_x).
//   7.2 softening  s_hat <= S(kappa) = f_t (1 - kappa / eps_u), kappa the crack (opening) strain,
//       eps_u = 2 G_f / (f_t w), w = 2h the crack band: the work per unit volume to S = 0 is
//       f_t eps_u / 2 = G_f / w, so a band of width w dissipates G_f per unit crack area,
//       whatever h (Bazant & Oh 1983). d_t = kappa / eps_u in [0, 1] is the tensile damage.
//   7.3 return (backward Euler, exact for the linear law): where s_hat > S(kappa),
//       d_kappa = (s_hat - S(kappa)) / (E_d - f_t / eps_u), so that s_hat - E_d d_kappa =
//       S(kappa + d_kappa); kappa = eps_u (d_t = 1) at most, where S = 0.
//       Directional: the crack strain d_kappa n (x) n is removed elastically,
//       sigma_nn -= E' d_kappa, sigma_tt -= nu E' d_kappa, E' = E / (1 - nu^2), which lowers
//       s_hat by E_d d_kappa with E_d = E (strain) or E' (stress). Then the shear on the crack
//       plane is capped, |sigma_nt| <= (1 - d_t) f_t + mu <-sigma_nn>.
//       Isotropic: sigma <- k sigma with k = S(kappa + d_kappa) / s_hat, E_d = E.
//   The crack normal is set once, to the sigma_1 direction at onset (directional); it is the
//   current sigma_1 direction under the isotropic model. A crack never heals.
#pragma once

#include <cmath>
#include <type_traits>

#include "engine/config.h"
#include "engine/materials/lanes.h"
#include "engine/materials/utss.h"

namespace rockfrac::crack {

// One particle's constants of the channel.
struct CrackPoint {
  double tensile_strength = 10.0e6;  // f_t [Pa]
  double ultimate_strain = 1.0e-3;   // eps_u = 2 G_f / (f_t w) [-]
  double youngs_modulus = 69.0e9;    // E [Pa]
  double poisson_ratio = 0.25;       // nu [-]
};

// eps_u = 2 G_f / (f_t w) for a band w = 2h [-] (7.2).
inline double ultimate_crack_strain(double fracture_energy, double tensile_strength,
                                    double smoothing_length) {
  return 2.0 * fracture_energy / (tensile_strength * 2.0 * smoothing_length);
}

// The per-particle history of the channel.
struct CrackState {
  double damage = 0.0;  // d_t = kappa / eps_u [-]
  double nx = 0.0;      // crack normal; (0, 0) = no crack yet
  double ny = 0.0;
  bool cracked() const { return nx != 0.0 || ny != 0.0; }
};

struct CrackReturn {
  utss::PlaneStress stress;  // [Pa]
  CrackState state;
};

// s_hat of 7.1 from the normal and tangential stress on a plane [Pa]; T = double, or
// lanes::Lanes for two points.
template <class T>
[[gnu::always_inline]] inline T driving_stress(CrackDriver driver, const T& normal,
                                               const T& tangential, const T& nu) {
  return driver == CrackDriver::strain ? normal - nu * tangential : normal;
}

// Stress components in the crack frame (n, t), t = (-n_y, n_x) [Pa].
template <class T>
struct CrackFrameStress {
  T nn, tt, nt;
};

template <class T>
[[gnu::always_inline]] inline CrackFrameStress<T> to_crack_frame(const utss::InPlaneStress<T>& s,
                                                                 const T& nx, const T& ny) {
  return {nx * nx * s.sxx + ny * ny * s.syy + 2.0 * nx * ny * s.sxy,
          ny * ny * s.sxx + nx * nx * s.syy - 2.0 * nx * ny * s.sxy,
          nx * ny * (s.syy - s.sxx) + (nx * nx - ny * ny) * s.sxy};
}

template <class T>
[[gnu::always_inline]] inline utss::InPlaneStress<T> from_crack_frame(const CrackFrameStress<T>& c,
                                                                      const T& nx, const T& ny) {
  return {c.nn * nx * nx + c.tt * ny * ny - 2.0 * c.nt * nx * ny,
          c.nn * ny * ny + c.tt * nx * nx + 2.0 * c.nt * nx * ny,
          (c.nn - c.tt) * nx * ny + c.nt * (nx * nx - ny * ny)};
}

// 7.3's cap on the crack plane: sigma_nt clamped to +-((1 - d_t) f_t + mu <-sigma_nn>) [Pa],
// written as std::max and std::clamp choose.
template <class T>
[[gnu::always_inline]] inline T capped_shear(const CrackFrameStress<T>& c, const T& damage,
                                             const T& tensile_strength, double friction) {
  const T opening = -c.nn;
  const T closing = 0.0 < opening ? opening : T{};  // std::max(0.0, -sigma_nn)
  const T cap = (1.0 - damage) * tensile_strength + friction * closing;
  const T low = -cap;
  return c.nt < low ? low : (cap < c.nt ? cap : c.nt);  // std::clamp(sigma_nt, -cap, cap)
}

// d_kappa of 7.3 for an excess s_hat > S(kappa) = f_t (1 - d_t) [-] at the return's stiffness
// [Pa], and the new d_t in new_damage (d_t itself when !evolve: the predictor caps the stress
// without softening).
template <class T>
[[gnu::always_inline]] inline T crack_strain_increment(const T& s_hat, const T& damage,
                                                       const T& tensile_strength,
                                                       const T& ultimate_strain, const T& stiffness,
                                                       bool evolve, T& new_damage) {
  const T softening_modulus = tensile_strength / ultimate_strain;  // f_t / eps_u [Pa]
  const T strength = tensile_strength * (1.0 - damage);            // S(kappa) [Pa]
  new_damage = damage;
  if (!evolve) return (s_hat - strength) / stiffness;
  const T increment = (s_hat - strength) / (stiffness - softening_modulus);
  new_damage = damage + increment / ultimate_strain;
  if constexpr (std::is_same_v<T, double>) {
    if (new_damage < 1.0) return increment;
    new_damage = 1.0;
    return s_hat / stiffness;  // S = 0
  } else {
    // the same choice lane by lane
    const auto softening = new_damage < 1.0;
    const T broken = s_hat / stiffness;  // S = 0
    new_damage = softening ? new_damage : T{} + 1.0;
    return softening ? increment : broken;
  }
}

// The directional crack's opening (7.3) where s_hat > S(kappa): the crack strain d_kappa n (x) n
// removed elastically from the crack-frame stress c, sigma_nn -= E' d_kappa,
// sigma_tt -= nu E' d_kappa; returns the new d_t (d_t itself when !evolve).
template <class T>
[[gnu::always_inline]] inline T open_crack(CrackDriver driver, const T& s_hat, const T& damage,
                                           const T& tensile_strength, const T& ultimate_strain,
                                           const T& youngs_modulus, const T& nu, bool evolve,
                                           CrackFrameStress<T>& c) {
  const T plane_modulus = youngs_modulus / (1.0 - nu * nu);  // E'
  const T stiffness = driver == CrackDriver::strain ? youngs_modulus : plane_modulus;
  T new_damage = damage;
  const T kappa = crack_strain_increment(s_hat, damage, tensile_strength, ultimate_strain,
                                         stiffness, evolve, new_damage);
  c.nn -= plane_modulus * kappa;
  c.tt -= nu * plane_modulus * kappa;
  return new_damage;
}

// certainly_below_onset's test on a stress with its Mohr circle, for a point (T = double) or two
// in lanes (T = lanes::Lanes, issue 12): the same operations in the same order.
template <class T>
[[gnu::always_inline]] inline auto below_onset_with_margin(CrackDriver driver,
                                                           const utss::MohrCircle<T>& s,
                                                           const T& nu, const T& strength) {
  using lanes::abs;
  using std::abs;
  const T s_hat = driving_stress<T>(driver, s.centre + s.radius, s.centre - s.radius, nu);
  const T margin = 1e-12 * (1.0 + abs(nu)) * (abs(s.sxx) + abs(s.syy) + 2.0 * abs(s.sxy));
  return s_hat + margin < strength;
}

// Whether an uncracked point is certainly below onset, s_hat <= f_t (1 - d_t), without the
// principal direction (one atan2, sin and cos: 60 % of the channel's cost per step, issue 12).
// s_hat is taken from the Mohr circle, sigma_1,2 = centre +- radius; tensile_return takes it
// in the frame of the rounded direction n, which differs by rounding only: sigma_nn is
// stationary in the angle at the principal direction, so the angle's error enters squared, and
// |n|^2 = 1 and the rounding of the sums add a few ulps of |sxx| + |syy| + 2 |sxy|. The margin
// is 1e-12 of that (a thousand times the bound), so below it both ways return the trial stress
// unchanged, and the results are bitwise those of the rotated test. Non-finite stresses fail
// the test and take the full path.
inline bool certainly_below_onset(CrackDriver driver, const utss::PlaneStress& s, double nu,
                                  double strength) {
  return below_onset_with_margin(driver, utss::mohr_circle(s.sxx, s.syy, s.sxy), nu, strength);
}

// Whether tensile_return certainly returns the trial stress and the state unchanged because a
// point is uncracked and below onset (directional model); inline, so that the materials skip
// the call for most points (issue 12).
inline bool certainly_intact(const CrackConfig& options, const CrackPoint& point,
                             const CrackState& state, const utss::PlaneStress& trial) {
  return options.model == CrackModel::directional && !state.cracked() &&
         certainly_below_onset(options.driver, trial, point.poisson_ratio,
                               point.tensile_strength * (1.0 - state.damage));
}

// 7.1-7.3 on one trial stress. evolve = false freezes kappa (the predictor, stage 0): the stress
// is capped at S(kappa) without softening and the returned state equals the given one.
CrackReturn tensile_return(const CrackConfig& options, const CrackPoint& point,
                           const CrackState& state, const utss::PlaneStress& trial, bool evolve);

}  // namespace rockfrac::crack
