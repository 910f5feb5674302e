// Acceptance 1 (issue 2): normalisation, lattice Shepard sum, gradient antisymmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/kernel.h"
#include "tests/engine/lattice_sums.h"

namespace rockfrac {
namespace {

TEST(CubicSplineKernel, IntegratesToOneOverThePlane) {
  const double h = 0.4e-3;
  const CubicSplineKernel kernel(h);
  // Midpoint rule on a lattice 40 times finer than h: the quadrature error is O(dx^2).
  const double dx = h / 40.0;
  double integral = 0.0;
  for (double x = -2 * h + dx / 2; x < 2 * h; x += dx)
    for (double y = -2 * h + dx / 2; y < 2 * h; y += dx)
      integral += kernel.value(std::hypot(x, y)) * dx * dx;
  std::printf("[measured] integral of W = %.6f\n", integral);
  EXPECT_NEAR(integral, 1.0, 1e-3);
}

TEST(CubicSplineKernel, ShepardSumOnThePaperLatticeIs1_0009) {
  // docs/engine.md §3.1: h = dx = 0.4 mm gives 8 neighbours; sum_j V_j W_ij (self included)
  // = 1.0009.
  const double dx = 0.4e-3;
  const CubicSplineKernel kernel(dx);
  double sum = 0.0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) sum += dx * dx * kernel.value(dx * std::hypot(i, j));
  std::printf("[measured] Shepard sum = %.6f\n", sum);
  EXPECT_NEAR(sum, 1.0009, 1e-4);
}

// The lattice sum's first moment, which sets the interior's wave speed (M times the continuum's)
// and stiffness (M^2 E) on the square lattice: scripts/lattice_modes.py's last column, from the
// engine's kernel. It is above 1 for the paper's h = dx and the previous default's 1.3 dx and
// below 1 for the default's 1.21 dx (docs/discretisation.md, "Why the zig-zag mode grows";
// DefaultDiscretisationChecks.PulseGapToThePapersIsFirstMomentsPlusAShareShrinkingWithDx).
TEST(CubicSplineKernel, SquareLatticeFirstMomentIsTheStabilityScripts) {
  EXPECT_NEAR(testing::square_lattice_first_moment(1.0), 1.0131, 1e-4);
  EXPECT_NEAR(testing::square_lattice_first_moment(1.21), 0.9927, 1e-4);
  EXPECT_NEAR(testing::square_lattice_first_moment(1.24), 0.9989, 1e-4);
  EXPECT_NEAR(testing::square_lattice_first_moment(1.3), 1.0105, 1e-4);
}

TEST(CubicSplineKernel, GradientIsAntisymmetricAndMatchesTheDerivative) {
  const double h = 0.4e-3;
  const CubicSplineKernel kernel(h);
  for (double r = 0.01 * h; r < 2.0 * h; r += 0.013 * h) {
    const double dx = r * 0.6, dy = r * 0.8;  // x_i - x_j, |.| = r
    // grad_i W_ij = F(r) (x_i - x_j) and grad_j W_ji = F(r) (x_j - x_i): exactly opposite
    EXPECT_EQ(kernel.gradient_factor(r) * dx, -(kernel.gradient_factor(r) * -dx));
    EXPECT_EQ(kernel.gradient_factor(r) * dy, -(kernel.gradient_factor(r) * -dy));
    // dW/dr against a central difference (truncation ~ (1e-6 h)^2 W''' , well below 1e-5)
    const double e = 1e-6 * h;
    const double numeric = (kernel.value(r + e) - kernel.value(r - e)) / (2 * e);
    EXPECT_NEAR(kernel.derivative(r), numeric, 1e-5 * std::abs(kernel.derivative(h)));
    EXPECT_NEAR(kernel.gradient_factor(r) * r, kernel.derivative(r),
                1e-12 * std::abs(kernel.derivative(h)));
    double w = 0, gradient = 0;  // the combined evaluation is the same arithmetic
    kernel.evaluate(r, w, gradient);
    EXPECT_EQ(w, kernel.value(r));
    EXPECT_EQ(gradient, kernel.gradient_factor(r));
  }
  EXPECT_EQ(kernel.value(2.0 * h), 0.0);  // compact support 2h
  EXPECT_EQ(kernel.derivative(2.0 * h), 0.0);
}

}  // namespace
}  // namespace rockfrac
