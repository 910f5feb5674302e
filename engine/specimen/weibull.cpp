#include "engine/specimen/weibull.h"

#include <cmath>
#include <stdexcept>

#include "engine/format.h"
#include "engine/limits.h"

namespace rockfrac {

namespace {

// 1 / mean of the unnormalised sample (-ln(1 - xi))^(1/m) under the convention.
double normalisation(double m, WeibullConvention convention) {
  return convention == WeibullConvention::mean_preserving ? 1.0 / std::tgamma(1.0 + 1.0 / m) : 1.0;
}

// w = (-ln(1 - xi))^exponent * factor, with exponent = 1/m.
double inverse_cdf_sample(double xi, double exponent, double factor) {
  return std::pow(-std::log1p(-xi), exponent) * factor;
}

}  // namespace

double weibull_scale(double xi, double m, WeibullConvention convention) {
  return inverse_cdf_sample(xi, 1.0 / m, normalisation(m, convention));
}

double weibull_mean(double m, WeibullConvention convention) {
  return convention == WeibullConvention::mean_preserving ? 1.0 : std::tgamma(1.0 + 1.0 / m);
}

double weibull_cv(double m) {
  const double g1 = std::tgamma(1.0 + 1.0 / m), g2 = std::tgamma(1.0 + 2.0 / m);
  return std::sqrt(g2 / (g1 * g1) - 1.0);
}

void validate_weibull_moduli(const std::vector<MineralProperties>& minerals) {
  for (const MineralProperties& mineral : minerals)
    if (!(mineral.weibull_m >= limits::min_weibull_m))
      throw std::invalid_argument("minerals." + mineral.name + ".weibull_m = " +
                                  format_number(mineral.weibull_m) + " must be >= " +
                                  format_number(limits::min_weibull_m) +
                                  " (smaller m underflow the strength scales to 0)");
}

std::vector<double> weibull_scales(const std::vector<int>& particle_mineral,
                                   const std::vector<MineralProperties>& minerals,
                                   WeibullConvention convention, std::uint64_t seed,
                                   RandomStream stream) {
  validate_weibull_moduli(minerals);
  std::vector<double> exponent(minerals.size()), factor(minerals.size());
  for (std::size_t k = 0; k < minerals.size(); ++k) {
    exponent[k] = 1.0 / minerals[k].weibull_m;
    factor[k] = normalisation(minerals[k].weibull_m, convention);
  }
  UniformStream random(seed, stream);
  std::vector<double> w(particle_mineral.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    const int k = particle_mineral[i];
    w[i] = inverse_cdf_sample(random.open(), exponent[k], factor[k]);
  }
  return w;
}

}  // namespace rockfrac
