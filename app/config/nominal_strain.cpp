#include "app/config/nominal_strain.h"

#include <cmath>

namespace rockfrac::app {

double time_at_nominal_strain(double strain, double rate, double t0) {
  if (strain <= 0.5 * rate * t0) return std::sqrt(2.0 * strain * t0 / rate);
  return strain / rate + 0.5 * t0;
}

}  // namespace rockfrac::app
