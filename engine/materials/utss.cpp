// UTSS criterion, surfaces, damage law and return of docs/materials.md §1: the parts off the
// per-particle hot path. Equations and provenance are listed in utss.h.
#include "engine/materials/utss.h"

#include <numbers>

namespace rockfrac::utss {

namespace {
constexpr double kSqrt3 = std::numbers::sqrt3;
}  // namespace

double lode_angle(const PrincipalStresses& s) {
  return std::atan2(kSqrt3 * (s.s2 - s.s3), 2.0 * s.s1 - s.s2 - s.s3);
}

Invariants invariants(const PlaneStress& s) {
  Invariants out;
  out.centre = mohr_centre(s);
  out.radius = mohr_radius(s);
  out.principal = principal_stresses(s);
  out.mean_stress = mean_stress(out.principal);
  out.pressure = -out.mean_stress;
  out.j2 = second_invariant(out.principal);
  out.lode_angle = lode_angle(out.principal);
  return out;
}

double TwinShear::lode_boundary() const { return std::atan(kSqrt3 / (1.0 + 2.0 * alpha())); }

// Substituting s_k = sigma_m + (2/sqrt3) sqrt(J2) cos(theta - 2 pi (k-1)/3) into F and F'
// (docs/materials.md §1.2, derived and numerically verified).
double TwinShear::lode_factor(double theta) const {
  const double c = std::cos(theta), s = std::sin(theta);
  if (theta <= lode_boundary())
    return (2.0 + alpha()) / kSqrt3 * c + alpha() * (1.0 - b()) / (1.0 + b()) * s;
  return ((2.0 - b()) / (1.0 + b()) + alpha()) / kSqrt3 * c + (alpha() + b() / (1.0 + b())) * s;
}

double TwinShear::invariant_form(double mean_stress, double j2, double theta) const {
  return (1.0 - alpha()) * mean_stress + std::sqrt(j2) * lode_factor(theta);
}

double TwinShear::lode_shape(double theta) const {
  return (1.0 + 2.0 * alpha()) / (kSqrt3 * lode_factor(theta));
}

double TwinShear::tensile_meridian(double sigma_t, double p_c) const {
  return scaled_intact_strength(sigma_t, alpha(), p_c) / lode_factor(0.0);
}

double TwinShear::compressive_meridian(double sigma_t, double p_c) const {
  return scaled_intact_strength(sigma_t, alpha(), p_c) / lode_factor(std::numbers::pi / 3.0);
}

Surfaces::Surfaces(const TwinShear& shape, double fractured_B, double fractured_M)
    : shape_(shape),
      fractured_B_(fractured_B),
      fractured_M_(fractured_M),
      cap_scale_((1.0 + 2.0 * shape.alpha()) * fractured_B / 3.0),
      chord_slope_(std::pow(2.0, fractured_M) - 1.0) {
  for (int e = kMinExponent; e <= kMaxExponent; ++e)
    cap_at_power_of_two_[e - kMinExponent] =
        (1.0 - 1e-15) * cap_scale_ * std::pow(std::ldexp(1.0, e), fractured_M);
}

double intact_strength(const Surfaces& m, const PointStrength& p, double p_c, double theta) {
  return scaled_intact_strength(m, p, p_c) / m.shape().lode_factor(theta);
}

double fractured_strength(const Surfaces& m, const PointStrength& p, double p_c, double theta) {
  const double cap = m.shape().lode_shape(theta) * (m.fractured_B() * p.sigma_c / kSqrt3) *
                     std::pow(std::max(p_c, 0.0) / p.sigma_c, m.fractured_M());
  return std::min(intact_strength(m, p, p_c, theta), cap);
}

double current_strength(const Surfaces& m, const PointStrength& p, double p_c, double theta,
                        double damage) {
  return (1.0 - damage) * intact_strength(m, p, p_c, theta) +
         damage * fractured_strength(m, p, p_c, theta);
}

// Uniaxial compression q: sqrt(J2) = q/sqrt3, p_c = q/3, theta = pi/3 (L = 1), so
// q/sqrt3 = (B_f sigma_c/sqrt3) (q/(3 sigma_c))^M_f.
double residual_uniaxial_strength(const Surfaces& m, const PointStrength& p) {
  const double M = m.fractured_M();
  return std::pow(m.fractured_B() / std::pow(3.0, M), 1.0 / (1.0 - M)) * p.sigma_c;
}

double failure_strain(const DamageLaw& law, const PointStrength& p, double min_failure_strain,
                      double p_c) {
  const double bracket = (p_c + p.sigma_t) / p.sigma_c;
  if (bracket <= 0.0) return min_failure_strain;
  return std::max(min_failure_strain, law.D1 * std::pow(bracket, law.D2));
}

PlaneStress cut_principal_tension(const PlaneStress& s, double& centre, double& radius) {
  if (centre + radius <= 0.0) return s;
  const double low = std::min(centre - radius, 0.0);
  // New principal values (0, low) on the same principal axes.
  const double new_centre = 0.5 * low;
  const double new_radius = -0.5 * low;
  const double old_radius = radius;
  centre = new_centre;
  radius = new_radius;
  if (old_radius == 0.0) return {new_centre, new_centre, 0.0};
  const double cos_2phi = 0.5 * (s.sxx - s.syy) / old_radius;
  const double sin_2phi = s.sxy / old_radius;
  return {new_centre + new_radius * cos_2phi, new_centre - new_radius * cos_2phi,
          new_radius * sin_2phi};
}

double return_scale(const Surfaces& m, const PointStrength& p, double damage, double q,
                    double p_c) {
  const double one_minus_alpha = 1.0 - m.shape().alpha();
  if (p_c <= 0.0 || damage <= 0.0) {
    // g Y = (1-D) (sigma_t + (1-alpha) k p_c): the fractured cap is 0 in tension and absent
    // at D = 0, so k q = g Y is linear in k.
    const double w = 1.0 - damage;
    const double k = w * p.sigma_t / (q - w * one_minus_alpha * p_c);
    return std::clamp(k, 0.0, 1.0);
  }
  // Compression with D > 0: f(k) = k q - g Y(k p_c) is convex (g Y is concave in k: an affine
  // term plus the min of an affine and a power with M_f < 1), f(0) <= 0 < f(1).
  const double d_intact = one_minus_alpha * p_c;  // d(g Y_i)/dk
  double lo = 0.0, hi = 1.0, k = 1.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double intact = p.sigma_t + one_minus_alpha * k * p_c;
    const double cap = scaled_fractured_cap(m, p, k * p_c);
    const bool cap_active = cap < intact;
    const double f = k * q - (1.0 - damage) * intact - damage * (cap_active ? cap : intact);
    if (f > 0.0) {
      hi = k;
    } else if (f < 0.0) {
      lo = k;
    } else {
      return k;
    }
    const double d_fractured = cap_active ? m.fractured_M() * cap / k : d_intact;
    const double slope = q - (1.0 - damage) * d_intact - damage * d_fractured;
    double next = k - f / slope;
    if (!(slope > 0.0) || !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - k) <= 1e-15 * k || hi - lo <= 1e-15 * hi) return next;
    k = next;
  }
  return 0.5 * (lo + hi);
}

double return_scale_bisection(const Surfaces& m, const PointStrength& p, double damage,
                              const PlaneStress& trial, int iterations) {
  const Invariants inv = invariants(trial);
  const double sqrt_j2 = std::sqrt(inv.j2);
  const auto yield = [&](double k) {
    return k * sqrt_j2 - current_strength(m, p, k * inv.pressure, inv.lode_angle, damage);
  };
  if (yield(1.0) <= 0.0) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    (yield(mid) <= 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double softening_area(double alpha) {
  const double c = (1.0 - alpha) / 3.0;  // in [0, 1/3] for alpha in [0, 1]
  double sum = 0.0, power = 1.0;
  for (int k = 0; k < 40; ++k, power *= c) sum += power / ((k + 1.0) * (k + 2.0));  // c^40 < 1e-19
  return sum;
}

}  // namespace rockfrac::utss
