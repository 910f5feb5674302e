#include "engine/config.h"

#include <algorithm>
#include <cmath>

namespace rockfrac {

const char* arrangement_name(Arrangement arrangement) {
  switch (arrangement) {
    case Arrangement::square: return "square";
    case Arrangement::hexagonal: return "hexagonal";
    case Arrangement::blue_noise: return "blue_noise";
  }
  return "unknown";
}

std::vector<MineralProperties> default_granite_minerals() {
  // docs/materials.md §3.1. Elastic constants from single-mineral aggregate moduli
  // (K, G) via E = 9KG/(3K+G), nu = (3K-2G)/(2(3K+G)); strengths are [DEFAULT].
  MineralProperties feldspar;  // S8 plagioclase row: K = 75.6, G = 25.6 GPa
  feldspar.name = "feldspar";
  feldspar.density = 2630.0;
  feldspar.youngs_modulus = 69.0e9;
  feldspar.poisson_ratio = 0.348;
  feldspar.compressive_strength = 160.0e6;
  feldspar.tensile_strength = 10.0e6;
  feldspar.weibull_m = 50.0;

  MineralProperties quartz = feldspar;  // S8: K = 37, G = 44 GPa
  quartz.name = "quartz";
  quartz.density = 2650.0;
  quartz.youngs_modulus = 94.5e9;
  quartz.poisson_ratio = 0.074;
  quartz.compressive_strength = 200.0e6;
  quartz.tensile_strength = 12.5e6;
  quartz.weibull_m = 5.0;

  MineralProperties biotite = feldspar;  // S9 Voigt-Reuss-Hill: K = 50.4, G = 27.4 GPa
  biotite.name = "biotite";
  biotite.density = 2800.0;
  biotite.youngs_modulus = 69.6e9;
  biotite.poisson_ratio = 0.270;
  biotite.compressive_strength = 80.0e6;
  biotite.tensile_strength = 5.0e6;
  biotite.weibull_m = 10.0;

  return {feldspar, quartz, biotite};
}

double longitudinal_wave_speed(const MineralProperties& m, double modulus_scale) {
  const double E = m.youngs_modulus * modulus_scale, nu = m.poisson_ratio;
  const double bulk = E / (3.0 * (1.0 - 2.0 * nu)), shear = E / (2.0 * (1.0 + nu));
  return std::sqrt((bulk + 4.0 * shear / 3.0) / m.density);
}

double nominal_length(const SampleConfig& sample, const LatticeConfig& lattice) {
  switch (sample.shape) {
    case SampleShape::n1: return lattice.height;
    case SampleShape::disc: return sample.disc_diameter;
    case SampleShape::block: return sample.block_y_max - sample.block_y_min;
    case SampleShape::rectangle: return sample.rectangle_height;
  }
  return lattice.height;
}

double effective_ramp_time(const LoadingConfig& loading, double nominal_length,
                           double max_sound_speed) {
  if (loading.ramp_time > 0.0) return loading.ramp_time;
  const double by_strain =
      0.1 * loading.reference_strain / loading.strain_rate;  // docs/engine.md §5.3
  const double by_transit = loading.ramp_transit_times * nominal_length / max_sound_speed;
  return std::max(by_strain, by_transit);
}

}  // namespace rockfrac
