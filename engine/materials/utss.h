// Yu's unified twin shear strength (UTSS) criterion in plane stress, its intact and
// fractured surfaces, the damage law and the proportional return (docs/materials.md §1).
//
// Stresses are tension positive [Pa]; p_c = -sigma_m is the compression-positive pressure.
//
//   4.1 [D]  sbar = (sxx + syy)/2, R = sqrt(((sxx - syy)/2)^2 + sxy^2),
//            principal triple {sbar + R, sbar - R, 0} sorted s1 >= s2 >= s3,
//            sigma_m = 2 sbar / 3, J2 = R^2 + sbar^2 / 3,
//            theta = atan2(sqrt3 (s2 - s3), 2 s1 - s2 - s3) in [0, pi/3]
//   4.2 [L:S2] F  = s1 - alpha/(1+b) (b s2 + s3)       if (1+alpha) s2 <= s1 + alpha s3
//              F' = (s1 + b s2)/(1+b) - alpha s3       otherwise;  admissible: F <= sigma_t
//       [D]  invariant form F = (1-alpha) sigma_m + sqrt(J2) g(theta), with g piecewise
//            a cos(theta) + c sin(theta) split at theta_b = atan(sqrt3 / (1 + 2 alpha))
//   4.4 [DEFAULT, JH-2-like L:S6]
//            Y_i = max(0, sigma_t + (1-alpha) p_c) / g(theta)
//            Y_f = min(Y_i, L(theta) (B_f sigma_c / sqrt3) (max(p_c,0)/sigma_c)^M_f)
//            Y   = (1-D) Y_i + D Y_f,   L(theta) = (1 + 2 alpha) / (sqrt3 g(theta))
//   4.5 [DEFAULT] eps_f = max(eps_f_min, D1 (p_c/sigma_c + alpha)^D2), eps_f_min = G_f/(sigma_t h)
//   4.6 [DEFAULT] at D = 1 the positive in-plane principal stresses are set to 0
//   4.7 [DEFAULT] sigma_new = k sigma_trial with sqrt(J2(k sigma)) = Y(k p_c, theta, D),
//            d_eps_p = (1 - k) sigma_vm(sigma_trial) / E
//
// The return works in "g-scaled" form, which needs neither theta nor a trigonometric call:
// sqrt(J2) g(theta) = F(s) - (1-alpha) sigma_m is linear in the sorted principal stresses
// (the principal form), and g Y = (1-D) A + D min(A, P) with A = max(0, sigma_t + (1-alpha) p_c)
// and P = (1 + 2 alpha) B_f sigma_c / 3 (max(p_c,0)/sigma_c)^M_f. Dividing the yield function by
// g(theta) > 0, which k leaves unchanged, gives the same root k. The theta-based functions
// are kept for reporting and to verify the g-scaled path (tests/materials/utss_test.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "engine/materials/lanes.h"

namespace rockfrac::utss {

// In-plane Cauchy stress, tension positive [Pa]; sigma_zz = 0 (plane stress): one particle's
// (PlaneStress), or two particles' in lanes (InPlaneStress<lanes::Lanes>, below).
template <class T>
struct InPlaneStress {
  T sxx{};
  T syy{};
  T sxy{};
};
using PlaneStress = InPlaneStress<double>;

// The expressions of the elastic path (4.1, 4.2, 4.4) are templates on the value type T: double
// for one particle, lanes::Lanes for two at once (the materials' elastic screens, issue 12).
// Choices are written `condition ? a : b`, which the vector extension takes lane by lane, and
// each lane does the double expression's operations in its order, so both give the same bits.
namespace detail {
inline double square_root(double v) { return std::sqrt(v); }
[[gnu::always_inline]] inline lanes::Lanes square_root(const lanes::Lanes& v) {
  return lanes::sqrt(v);
}
}  // namespace detail

// The principal triple including the out-of-plane 0, sorted s1 >= s2 >= s3 [Pa].
template <class T>
struct Principal {
  T s1{};
  T s2{};
  T s3{};
};
using PrincipalStresses = Principal<double>;

// Centre sbar and radius R of the in-plane Mohr circle [Pa] (4.1).
template <class T>
[[gnu::always_inline]] inline T mohr_centre(const T& sxx, const T& syy) {
  return 0.5 * (sxx + syy);
}
template <class T>
[[gnu::always_inline]] inline T mohr_radius(const T& sxx, const T& syy, const T& sxy) {
  const T half_difference = 0.5 * (sxx - syy);
  return detail::square_root(half_difference * half_difference + sxy * sxy);
}
inline double mohr_centre(const PlaneStress& s) { return mohr_centre(s.sxx, s.syy); }
inline double mohr_radius(const PlaneStress& s) { return mohr_radius(s.sxx, s.syy, s.sxy); }

// A trial stress with its Mohr circle [Pa].
template <class T>
struct MohrCircle {
  T sxx, syy, sxy;
  T centre, radius;
};
template <class T>
[[gnu::always_inline]] inline MohrCircle<T> mohr_circle(const T& sxx, const T& syy, const T& sxy) {
  return {sxx, syy, sxy, mohr_centre(sxx, syy), mohr_radius(sxx, syy, sxy)};
}

// The triple {centre + radius, centre - radius, 0}, sorted: {high, low, 0} where low >= 0,
// {high, 0, low} where high >= 0 > low, else {0, high, low} (a NaN too).
template <class T>
[[gnu::always_inline]] inline Principal<T> principal_stresses(const T& centre, const T& radius) {
  const T high = centre + radius;
  const T low = centre - radius;
  const T zero{};
  // One particle: branches (the selects below cost the paper preset's material stage 13 % more,
  // 121 against 107 us per step, 2026-12-25); two: the same choices lane by lane.
  if constexpr (std::is_same_v<T, double>) {
    if (low >= 0.0) return {high, low, zero};
    if (high >= 0.0) return {high, zero, low};
    return {zero, high, low};
  } else {
    const auto low_ok = low >= 0.0;
    const auto high_ok = high >= 0.0;
    return {low_ok ? high : (high_ok ? high : zero), low_ok ? low : (high_ok ? zero : high),
            low_ok ? zero : low};
  }
}
inline PrincipalStresses principal_stresses(const PlaneStress& s) {
  return principal_stresses(mohr_centre(s), mohr_radius(s));
}

template <class T>
[[gnu::always_inline]] inline T mean_stress(const Principal<T>& s) {
  return (s.s1 + s.s2 + s.s3) / 3.0;
}
template <class T>
[[gnu::always_inline]] inline T pressure(const Principal<T>& s) {  // p_c [Pa]
  return -mean_stress(s);
}

// J2 = [(s1-s2)^2 + (s2-s3)^2 + (s3-s1)^2] / 6 [Pa^2].
inline double second_invariant(const PrincipalStresses& s) {
  const double d12 = s.s1 - s.s2, d23 = s.s2 - s.s3, d31 = s.s3 - s.s1;
  return (d12 * d12 + d23 * d23 + d31 * d31) / 6.0;
}

// The constants of the twin-shear principal form (4.2) for alpha = sigma_t/sigma_c and b:
// one mineral's (T = double) or the minerals of two particles (T = lanes::Lanes).
template <class T>
struct TwinShearWeights {
  T alpha{};
  T b{};
  T one_plus_alpha{};
  T minor_weight{};  // alpha / (1 + b)
  T major_weight{};  // 1 / (1 + b)
};

// F or F' of the principal form (4.2): the value compared with sigma_t [Pa].
template <class T>
[[gnu::always_inline]] inline T twin_shear_form(const Principal<T>& s,
                                                const TwinShearWeights<T>& w) {
  return w.one_plus_alpha * s.s2 <= s.s1 + w.alpha * s.s3
             ? s.s1 - w.minor_weight * (w.b * s.s2 + s.s3)
             : (s.s1 + w.b * s.s2) * w.major_weight - w.alpha * s.s3;
}

// sqrt(J2) g(theta) = F - (1 - alpha) sigma_m from the principal stresses, no trigonometry [Pa].
template <class T>
[[gnu::always_inline]] inline T twin_shear_equivalent_stress(const Principal<T>& s,
                                                             const TwinShearWeights<T>& w) {
  return twin_shear_form(s, w) - (1.0 - w.alpha) * mean_stress(s);
}

// g(theta) Y_i = max(0, sigma_t + (1-alpha) p_c) [Pa] (4.4), written as std::max(0, x) chooses.
template <class T>
[[gnu::always_inline]] inline T scaled_intact_strength(const T& sigma_t, const T& alpha,
                                                       const T& p_c) {
  const T trial = sigma_t + (1.0 - alpha) * p_c;
  return 0.0 < trial ? trial : T{};
}

// is_admissible's first, sufficient test: q = sqrt(J2) g(theta) <= (1 - D) g Y_i (the
// fractured cap is >= 0).
template <class T>
[[gnu::always_inline]] inline auto within_damaged_intact(const T& q, const T& damage,
                                                         const T& scaled_intact) {
  return q <= (1.0 - damage) * scaled_intact;
}

// Plane-stress von Mises stress sqrt(sxx^2 + syy^2 - sxx syy + 3 sxy^2) = sqrt(3 J2) [Pa].
inline double von_mises(const PlaneStress& s) {
  return std::sqrt(s.sxx * s.sxx + s.syy * s.syy - s.sxx * s.syy + 3.0 * s.sxy * s.sxy);
}

// Lode angle theta in [0, pi/3]: 0 on the tensile meridian (s2 = s3), pi/3 on the
// compressive meridian (s1 = s2). 0 for a zero stress.
double lode_angle(const PrincipalStresses& s);

// Everything of 4.1 at once, for reporting and tests.
struct Invariants {
  double centre = 0.0;  // sbar [Pa]
  double radius = 0.0;  // R [Pa]
  PrincipalStresses principal;
  double mean_stress = 0.0;  // sigma_m [Pa]
  double pressure = 0.0;     // p_c = -sigma_m [Pa]
  double j2 = 0.0;           // [Pa^2]
  double lode_angle = 0.0;   // theta [rad]
};
Invariants invariants(const PlaneStress& s);

// Yu's UTSS surface shape for alpha = sigma_t/sigma_c in (0, 1] and b in [0, 1] (4.2),
// with the weights of the principal form precomputed for the per-particle loop.
class TwinShear {
 public:
  TwinShear() : TwinShear(1.0 / 16.0, 0.75) {}
  TwinShear(double alpha, double b)
      : weights_{alpha, b, 1.0 + alpha, alpha / (1.0 + b), 1.0 / (1.0 + b)} {}

  double alpha() const { return weights_.alpha; }
  double b() const { return weights_.b; }
  const TwinShearWeights<double>& weights() const { return weights_; }

  // F or F' of the principal form: the value compared with sigma_t [Pa].
  double principal_form(const PrincipalStresses& s) const { return twin_shear_form(s, weights_); }

  // sqrt(J2) g(theta) from the principal stresses, no trigonometry [Pa].
  double equivalent_stress(const PrincipalStresses& s) const {
    return twin_shear_equivalent_stress(s, weights_);
  }

  // theta_b = atan(sqrt3 / (1 + 2 alpha)) [rad]: the Lode angle where the branches meet.
  double lode_boundary() const;
  // g(theta) [-], continuous at theta_b.
  double lode_factor(double theta) const;
  // (1 - alpha) sigma_m + sqrt(J2) g(theta): the invariant form, compared with sigma_t [Pa].
  double invariant_form(double mean_stress, double j2, double theta) const;
  // L(theta) = g(pi/3) / g(theta) = (1 + 2 alpha) / (sqrt3 g(theta)): L(pi/3) = 1, L(0) = K.
  double lode_shape(double theta) const;
  // sqrt(J2) at failure on the tensile (theta = 0) and compressive (theta = pi/3) meridians
  // for pressure p_c [Pa].
  double tensile_meridian(double sigma_t, double p_c) const;
  double compressive_meridian(double sigma_t, double p_c) const;

 private:
  TwinShearWeights<double> weights_;
};

// The surfaces of one mineral (4.4): UTSS shape plus the fractured power law, with the
// table of its pow()-free lower bound.
class Surfaces {
 public:
  Surfaces() : Surfaces(TwinShear(), 0.8, 0.6) {}
  // fractured_B = B_f > 0, fractured_M = M_f in (0, 1) [-].
  Surfaces(const TwinShear& shape, double fractured_B, double fractured_M);

  const TwinShear& shape() const { return shape_; }
  double fractured_B() const { return fractured_B_; }
  double fractured_M() const { return fractured_M_; }

  // g L (B_f / sqrt3) x^M_f = (1 + 2 alpha) B_f / 3 x^M_f for x = max(p_c, 0) / sigma_c [-].
  double fractured_cap(double x) const {
    return x > 0.0 ? cap_scale_ * std::pow(x, fractured_M_) : 0.0;
  }

  // A lower bound of fractured_cap(x) without pow(): x^M is concave, so on [2^e, 2^(e+1)] it
  // lies above its chord, 2^(eM) (1 + (2^M - 1)(m - 1)) with x = m 2^e, m in [1, 2). The
  // bound is within 1.42% of the cap for M_f = 0.6 (1.48% at worst, M_f = 0.5); 0 outside
  // 2^-64 <= x < 2^16, where only the exact cap decides.
  double fractured_cap_lower_bound(double x) const {
    if (!(x > 0.0)) return 0.0;
    const auto bits = std::bit_cast<std::uint64_t>(x);
    const int e = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
    if (e < kMinExponent || e > kMaxExponent) return 0.0;
    const double m = std::bit_cast<double>((bits & 0xfffffffffffffULL) | 0x3ff0000000000000ULL);
    return cap_at_power_of_two_[e - kMinExponent] * (1.0 + chord_slope_ * (m - 1.0));
  }

 private:
  static constexpr int kMinExponent = -64;
  static constexpr int kMaxExponent = 15;
  TwinShear shape_;
  double fractured_B_;
  double fractured_M_;
  double cap_scale_;    // (1 + 2 alpha) B_f / 3
  double chord_slope_;  // 2^M - 1
  // (1 - 1e-15) cap_scale 2^(e M) for e = kMinExponent..kMaxExponent: the factor keeps the
  // chord below the rounded cap.
  std::array<double, kMaxExponent - kMinExponent + 1> cap_at_power_of_two_;
};

// One particle's Weibull-scaled strengths sigma_t,i = w sigma_t,k, sigma_c,i = w sigma_c,k [Pa].
struct PointStrength {
  double sigma_t = 10.0e6;
  double sigma_c = 160.0e6;
};

// Y_i, Y_f and Y = (1-D) Y_i + D Y_f as bounds on sqrt(J2) [Pa] (4.4).
double intact_strength(const Surfaces& m, const PointStrength& p, double p_c, double theta);
double fractured_strength(const Surfaces& m, const PointStrength& p, double p_c, double theta);
double current_strength(const Surfaces& m, const PointStrength& p, double p_c, double theta,
                        double damage);

// g(theta) Y_i = max(0, sigma_t + (1-alpha) p_c) [Pa].
inline double scaled_intact_strength(const Surfaces& m, const PointStrength& p, double p_c) {
  return scaled_intact_strength(p.sigma_t, m.shape().alpha(), p_c);
}
// g(theta) L(theta) (B_f sigma_c / sqrt3) (max(p_c,0)/sigma_c)^M_f [Pa] (the fractured cap).
inline double scaled_fractured_cap(const Surfaces& m, const PointStrength& p, double p_c) {
  return p.sigma_c * m.fractured_cap(p_c / p.sigma_c);
}
// g(theta) Y(p_c, theta, D) [Pa].
inline double scaled_strength(const Surfaces& m, const PointStrength& p, double p_c,
                              double damage) {
  const double intact = scaled_intact_strength(m, p, p_c);
  if (damage <= 0.0) return intact;
  return (1.0 - damage) * intact + damage * std::min(intact, scaled_fractured_cap(m, p, p_c));
}

// Whether sqrt(J2) g(theta) = q is within g Y(p_c, D): the elastic test of the return. The
// cheap sufficient tests come first: (1-D) g Y_i (the cap is >= 0), then the pow()-free lower
// bound of the cap, and the exact cap only for states within 1.5% of the fractured surface.
inline bool is_admissible(const Surfaces& m, const PointStrength& p, double damage, double q,
                          double p_c) {
  const double intact = scaled_intact_strength(m, p, p_c);
  if (within_damaged_intact(q, damage, intact)) return true;
  if (damage <= 0.0 || q > intact) return false;  // g Y <= g Y_i
  const double x = p_c / p.sigma_c;
  const double base = (1.0 - damage) * intact;
  if (q <= base + damage * std::min(intact, p.sigma_c * m.fractured_cap_lower_bound(x)))
    return true;
  return q <= base + damage * std::min(intact, p.sigma_c * m.fractured_cap(x));
}

// Uniaxial compressive strength of a fully damaged point in plane stress:
// (B_f / 3^M_f)^(1/(1-M_f)) sigma_c [Pa] (4.4; 0.110 sigma_c at the defaults).
double residual_uniaxial_strength(const Surfaces& m, const PointStrength& p);

// Damage law constants (4.5).
struct DamageLaw {
  double D1 = 0.02;  // [-]
  double D2 = 1.0;   // [-]
};

// Area factor of the uniaxial-tension softening curve: the work to D = 1 per unit volume is
// softening_area(alpha) sigma_t eps_f. With sigma(D) = (1-D) sigma_t / (1 - c D),
// c = (1-alpha)/3 (the intact surface depends on p_c), it is int_0^1 (1-D)/(1-cD) dD
// = sum_k c^k / ((k+1)(k+2)): 0.5622 for alpha = 1/16, 0.5 (linear softening) for alpha = 1.
double softening_area(double alpha);

// Crack-band minimum failure strain eps_f_min [-] such that a band of width 2h softening in
// uniaxial tension dissipates exactly G_f [N/m]: G_f = softening_area(alpha) sigma_t eps_f 2h.
// docs/materials.md §1.4 writes G_f/(sigma_t h), which assumes linear softening (area 0.5) and
// would dissipate 1.124 G_f with this model's curved softening; docs/materials.md section 5.
inline double crack_band_failure_strain(double fracture_energy, double sigma_t,
                                        double smoothing_length, double alpha) {
  return fracture_energy / (2.0 * softening_area(alpha) * sigma_t * smoothing_length);
}

// eps_f(p_c) = max(eps_f_min, D1 (p_c/sigma_c + sigma_t/sigma_c)^D2); eps_f_min where the
// bracket is <= 0 [-].
double failure_strain(const DamageLaw& law, const PointStrength& p, double min_failure_strain,
                      double p_c);

// 4.6: the positive in-plane principal stresses set to 0, principal directions kept.
// `centre` and `radius` are those of s and are updated to those of the result.
PlaneStress cut_principal_tension(const PlaneStress& s, double& centre, double& radius);
inline PlaneStress cut_principal_tension(const PlaneStress& s) {
  double centre = mohr_centre(s), radius = mohr_radius(s);
  return cut_principal_tension(s, centre, radius);
}

inline PlaneStress scaled(const PlaneStress& s, double k) {
  return {k * s.sxx, k * s.syy, k * s.sxy};
}

// 4.7: the scale k in (0, 1) with k q = g Y(k p_c, D) for a trial stress with equivalent
// stress q = sqrt(J2) g(theta) and pressure p_c that violates the surface. Closed form where
// g Y is affine in k (tension, or D = 0); otherwise Newton from k = 1, safeguarded by
// bisection: the yield function is convex in k there, so Newton decreases monotonically onto
// the root. Agrees with return_scale_bisection to 1e-12 (tests/materials/utss_test.cpp).
double return_scale(const Surfaces& m, const PointStrength& p, double damage, double q, double p_c);

// Reference: docs/materials.md §1.6 as written, on the theta-based (unscaled) yield function
// f(k) = sqrt(J2(k sigma)) - Y(p_c(k sigma), theta, D), bisection on [0, 1]. Returns 1 if
// the trial stress (tension cut applied by the caller) is admissible.
double return_scale_bisection(const Surfaces& m, const PointStrength& p, double damage,
                              const PlaneStress& trial, int iterations = 50);

struct ReturnResult {
  PlaneStress stress;                     // returned stress [Pa]
  double scale = 1.0;                     // k [-]; 1 when elastic
  double pressure = 0.0;                  // p_c of the returned stress [Pa]
  double plastic_strain_increment = 0.0;  // d_eps_p = (1-k) sigma_vm(trial) / E [-]
};

// Sections 4.6-4.7 on one trial stress, damage frozen: the tension cut at D >= 1, then the
// admissibility check and the proportional return. The admissible (elastic) path costs one
// square root and, except within 1.5% of the fractured surface, no pow().
inline ReturnResult return_to_surface(const Surfaces& m, const PointStrength& p, double damage,
                                      double youngs_modulus, PlaneStress trial) {
  double centre = mohr_centre(trial), radius = mohr_radius(trial);
  if (damage >= 1.0) trial = cut_principal_tension(trial, centre, radius);
  const PrincipalStresses principal = principal_stresses(centre, radius);
  const double q = m.shape().equivalent_stress(principal);
  const double p_c = pressure(principal);
  ReturnResult result{trial, 1.0, p_c, 0.0};
  if (is_admissible(m, p, damage, q, p_c)) return result;
  const double k = return_scale(m, p, damage, q, p_c);
  result.stress = scaled(trial, k);
  result.scale = k;
  result.pressure = k * p_c;
  result.plastic_strain_increment = (1.0 - k) * von_mises(trial) / youngs_modulus;
  return result;
}

}  // namespace rockfrac::utss
