// Cubic B-spline smoothing kernel in 2D, support 2h (docs/engine.md §3.1; Monaghan & Lattanzio
// 1985; identical to miluphcuda cubic_spline() with sml = 2h).
//
//   q = r/h, alpha_D = 10 / (7 pi h^2)
//   W(r)    = alpha_D * (1 - 1.5 q^2 + 0.75 q^3)      0 <= q < 1
//             alpha_D * 0.25 (2 - q)^3                1 <= q < 2
//   dW/dr   = alpha_D / h * (-3 q + 2.25 q^2)         0 <= q < 1
//             alpha_D / h * (-0.75 (2 - q)^2)         1 <= q < 2
//   grad_i W_ij = dW/dr(r_ij) * (x_i - x_j) / r_ij
#pragma once

#include <numbers>

namespace rockfrac {

class CubicSplineKernel {
 public:
  CubicSplineKernel() = default;
  explicit CubicSplineKernel(double h)
      : h_(h),
        inv_h_(1.0 / h),
        norm_(10.0 / (7.0 * std::numbers::pi * h * h)),
        outer_w_(norm_ * 0.25),
        inner_gradient_(norm_ * inv_h_ * inv_h_),
        outer_gradient_(-norm_ * inv_h_ * 0.75) {}

  double smoothing_length() const { return h_; }  // h [m]
  double support() const { return 2.0 * h_; }     // 2h [m]

  // W(r) [1/m^2]
  double value(double r) const {
    const double q = r * inv_h_;
    if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return norm_ * 0.25 * t * t * t;
    }
    return 0.0;
  }

  // dW/dr [1/m^3]
  double derivative(double r) const {
    const double q = r * inv_h_;
    if (q < 1.0) return norm_ * inv_h_ * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -norm_ * inv_h_ * 0.75 * t * t;
    }
    return 0.0;
  }

  // W(r) and (dW/dr)/r together, sharing q (the pair loop evaluates both per pair). The
  // constant factors are the leading products of gradient_factor() and value(), evaluated once
  // in the same order, so the results are bitwise theirs.
  void evaluate(double r, double& w, double& gradient) const {
    const double q = r * inv_h_;
    if (q < 1.0) {
      w = norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
      gradient = inner_gradient_ * (-3.0 + 2.25 * q);
    } else if (q < 2.0) {
      const double t = 2.0 - q;
      w = outer_w_ * t * t * t;
      gradient = outer_gradient_ * t * t / r;
    } else {
      w = gradient = 0.0;
    }
  }

  // evaluate() on every lane of a GCC vector of doubles V (the pair loop's four pairs at a
  // time, issue 12). Each lane does evaluate()'s operations in the same order; both pieces are
  // computed and each lane takes its own, so the results are bitwise evaluate()'s without a
  // branch on q (at h = dx the nearest neighbours sit at q ~ 1, where that branch is a coin
  // toss). A lane's unchosen piece may be infinite (r = 0); it is never read.
  template <class V>
  [[gnu::always_inline]] void evaluate_lanes(V r, V& w, V& gradient) const {
    const V q = r * inv_h_;
    const V t = 2.0 - q;
    const V w_inner = norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const V gradient_inner = inner_gradient_ * (-3.0 + 2.25 * q);
    const V w_outer = outer_w_ * t * t * t;
    const V gradient_outer = outer_gradient_ * t * t / r;
    const V zero = {};
    const auto inner = q < 1.0, outer = q < 2.0;
    w = inner ? w_inner : (outer ? w_outer : zero);
    gradient = inner ? gradient_inner : (outer ? gradient_outer : zero);
  }

  // (dW/dr) / r [1/m^4], so that grad_i W_ij = gradient_factor(r) * (x_i - x_j).
  // Finite at r -> 0 for q < 1: (dW/dr)/r = alpha_D/h^2 (-3 + 2.25 q).
  double gradient_factor(double r) const {
    const double q = r * inv_h_;
    if (q < 1.0) return norm_ * inv_h_ * inv_h_ * (-3.0 + 2.25 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -norm_ * inv_h_ * 0.75 * t * t / r;
    }
    return 0.0;
  }

 private:
  double h_ = 0.0;
  double inv_h_ = 0.0;
  double norm_ = 0.0;
  double outer_w_ = 0.0;         // alpha_D / 4 [1/m^2]
  double inner_gradient_ = 0.0;  // alpha_D / h^2 [1/m^4]
  double outer_gradient_ = 0.0;  // -0.75 alpha_D / h [1/m^3]
};

}  // namespace rockfrac
