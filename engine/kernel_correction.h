// Per-particle tensors of the discretisation options (docs/discretisation.md): the
// kernel-gradient correction C_i of Randles and Libersky (1996) / Bonet and Lok (1999), and the
// artificial stress R_i of Monaghan (2000) / Gray, Monaghan and Swift (2001). Used by the pair
// sums (engine/stages.cpp); free functions so that tests can check them alone.
#pragma once

#include <algorithm>
#include <cmath>

namespace rockfrac {

// A 2 x 2 matrix, rows (xx, xy) and (yx, yy); the identity by default.
struct Matrix2 {
  double xx = 1.0, xy = 0.0, yx = 0.0, yy = 1.0;
};

// Where the correction is blended towards the identity, by the smaller eigenvalue lambda_min of
// M (dimensionless): full correction at and above kCorrectionFullFrom, none at and below
// kCorrectionNoneBelow, linear between, so C_i changes continuously as particles separate.
// An interior particle has M ~ 1.01 I (lambda_min ~ 1), a straight free edge about 0.5 normal to
// it; the 90-degree corners of the lattices stay above 0.1 at h = 1.3 dx (every particle of the
// free bodies of GradientCorrection.* is fully corrected); a particle with neighbours on one
// line only (a one-particle ligament, a pair of fragments) has 0. [DEFAULT,
// docs/discretisation.md]
inline constexpr double kCorrectionFullFrom = 0.1;
inline constexpr double kCorrectionNoneBelow = 0.05;

// The gradient correction C = M^-T of M = sum_j V_j (x_j - x_i) (x) grad_i W_ij (rows
// (mxx, mxy), (myx, myy)), so that the corrected gradient C grad_i W_ij differentiates linear
// fields exactly: sum_j V_j (x_j - x_i) (x) C grad_i W_ij = M C^T = I. Each neighbour adds
// -V_j r dW/dr (r^ (x) r^) with dW/dr <= 0, so M is symmetric positive semi-definite (up to
// rounding) and its eigenvalues measure how complete the particle's kernel support is. Near
// singular M (lambda_min below kCorrectionFullFrom) is blended towards the identity, the
// uncorrected gradient; NaN gives the identity.
inline Matrix2 gradient_correction(double mxx, double mxy, double myx, double myy) {
  const double mean = 0.5 * (mxx + myy), half_diff = 0.5 * (mxx - myy);
  const double off = 0.5 * (mxy + myx);
  const double lambda_min = mean - std::hypot(half_diff, off);
  if (!(lambda_min > kCorrectionNoneBelow)) return {};
  const double det = mxx * myy - mxy * myx;  // > 0: both eigenvalues exceed 0.05
  // M^-1 = (myy, -mxy; -myx, mxx) / det, and C is its transpose
  const Matrix2 c{myy / det, -myx / det, -mxy / det, mxx / det};
  if (lambda_min >= kCorrectionFullFrom) return c;
  const double beta = (lambda_min - kCorrectionNoneBelow) /
                      (kCorrectionFullFrom - kCorrectionNoneBelow);  // in (0, 1)
  return {1.0 + beta * (c.xx - 1.0), beta * c.xy, beta * c.yx, 1.0 + beta * (c.yy - 1.0)};
}

// The artificial stress R = -epsilon (positive part of S) of a symmetric S = sigma / rho^2
// [Pa m^6/kg^2] (Gray, Monaghan and Swift 2001, eq. 4.8-4.10 in 2D): in S's principal frame
// R'_aa = -epsilon S'_aa where S'_aa > 0 (tension), else 0, rotated back. Written without
// angles: with eigenvalues l1 >= l2 and p_k = max(l_k, 0), the positive part is
// p2 I + (p1 - p2) P1, P1 = (S - l2 I) / (l1 - l2) the projector on the larger axis; (p1 - p2)
// <= l1 - l2, so t below lies in [0, 1] and S = isotropic needs no special case.
inline void artificial_stress(double epsilon, double sxx, double syy, double sxy, double& rxx,
                              double& ryy, double& rxy) {
  const double mean = 0.5 * (sxx + syy), half_diff = 0.5 * (sxx - syy);
  const double radius = std::hypot(half_diff, sxy);
  const double l2 = mean - radius;
  const double p1 = std::max(mean + radius, 0.0), p2 = std::max(l2, 0.0);
  const double t = radius > 0.0 ? (p1 - p2) / (2.0 * radius) : 0.0;
  rxx = -epsilon * (p2 + t * (sxx - l2));
  ryy = -epsilon * (p2 + t * (syy - l2));
  rxy = -epsilon * t * sxy;
}

// base^n for the artificial stress's pair factor f_ij^n, n >= 1 small (4 in Monaghan 2000).
inline double integer_power(double base, int n) {
  double result = base;
  for (int k = 1; k < n; ++k) result *= base;
  return result;
}

}  // namespace rockfrac
