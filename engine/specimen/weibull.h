// Particle-level heterogeneity: Weibull scale factors per particle (docs/specimen.md §6).
//
// [P] Within mineral k the property u follows the Weibull density
//   f(u) = (m/u0) (u/u0)^(m-1) exp(-(u/u0)^m),   m = MineralProperties::weibull_m,
// and u_i = w_i * (the mineral's tabulated value). Inverse-CDF sampling from xi ~ U(0,1):
//   mean_preserving [DEFAULT]:  w = (-ln(1 - xi))^(1/m) / Gamma(1 + 1/m)    mean(w) = 1
//   scale_equals_mean (RFPA):   w = (-ln(1 - xi))^(1/m)                     mean(w) = Gamma(1 +
//   1/m)
// Coefficient of variation (both conventions):
//   cv(m) = sqrt(Gamma(1 + 2/m) / Gamma(1 + 1/m)^2 - 1)  = 0.025 (m 50), 0.120 (m 10), 0.229 (m 5).
// One xi per N1 particle in lattice order, whatever its mineral, so a particle's draw depends
// only on the seed and its lattice index.
#pragma once

#include <vector>

#include "engine/config.h"
#include "engine/specimen/random.h"

namespace rockfrac {

double weibull_scale(double xi, double m, WeibullConvention convention);
double weibull_mean(double m, WeibullConvention convention);
double weibull_cv(double m);

// Throws std::invalid_argument naming the mineral if a weibull_m is not > 0.
void validate_weibull_moduli(const std::vector<MineralProperties>& minerals);

// w per particle of the given minerals, one xi each from `stream` of `seed` (validates first).
std::vector<double> weibull_scales(const std::vector<int>& particle_mineral,
                                   const std::vector<MineralProperties>& minerals,
                                   WeibullConvention convention, std::uint64_t seed,
                                   RandomStream stream);

}  // namespace rockfrac
