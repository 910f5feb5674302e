// Kernel sums over an infinite square lattice, for the tests that compare the engine's kernel
// with scripts/lattice_modes.py's linear analysis (docs/discretisation.md, "Why the zig-zag mode
// grows").
#pragma once

#include <cmath>

#include "engine/kernel.h"

namespace rockfrac::testing {

// The first moment M = -V sum_j x_j dW/dx(r_j) of the cubic spline at h = ratio dx over the square
// lattice of spacing dx (V = dx^2): 1 in the continuum; on the lattice the interior's long waves
// run at M times their speed. Dimensionless, so the spacing is 1 mm without loss.
inline double square_lattice_first_moment(double ratio) {
  const double dx = 1e-3;
  const CubicSplineKernel kernel(ratio * dx);
  const int reach = static_cast<int>(std::ceil(2.0 * ratio));
  double sum = 0.0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j) {
      const double r = dx * std::hypot(i, j);
      if (r > 0.0) sum += (i * dx) * (i * dx) * kernel.derivative(r) / r;
    }
  return -dx * dx * sum;
}

}  // namespace rockfrac::testing
