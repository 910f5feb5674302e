#include "engine/config.h"

namespace rockfrac {

std::vector<MineralProperties> default_granite_minerals() {
  // physics.md section 2.7. Elastic constants from single-mineral aggregate moduli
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

double nominal_length(const SampleConfig& sample, const LatticeConfig& lattice) {
  switch (sample.shape) {
    case SampleShape::n1: return lattice.height;
    case SampleShape::disc: return sample.disc_diameter;
    case SampleShape::block: return sample.block_y_max - sample.block_y_min;
    case SampleShape::rectangle: return sample.rectangle_height;
  }
  return lattice.height;
}

double effective_ramp_time(const LoadingConfig& loading) {
  if (loading.ramp_time > 0.0) return loading.ramp_time;
  return 0.1 * loading.reference_strain / loading.strain_rate;  // physics.md 5.3 [DEFAULT]
}

}  // namespace rockfrac
