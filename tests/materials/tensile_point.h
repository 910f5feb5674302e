// Material-point runs of the tensile crack channel shared by the tests of
// tests/materials/tensile_crack_test.cpp (the paper's table, every crack option) and
// tests/app/config/presets_test.cpp (the default granite): issue 11, acceptance 6.
#pragma once

#include <algorithm>

#include "engine/config.h"
#include "engine/materials/material_point.h"
#include "engine/materials/tensile_crack.h"

namespace rockfrac::testing {

// utss_tensile_damage on mineral `k` along `path`, free sides, 4000 increments, at h.
inline MaterialPointConfig tensile_point(const MineralProperties& k, MaterialPointPath path,
                                         double smoothing_length, const CrackConfig& crack) {
  MaterialPointConfig c;
  c.material = "utss_tensile_damage";
  c.mineral = k;
  c.path = path;
  c.smoothing_length = smoothing_length;
  c.crack = crack;
  c.free_lateral = true;
  c.increments = 4000;
  return c;
}

// Uniaxial tension with free sides to 1.2 x the crack's ultimate strain past the elastic one:
// past the end of the softening curve, so the last row has dissipated the whole G_f / (2h).
inline MaterialPointResult tension_past_softening(const MineralProperties& k, double h,
                                                  const CrackConfig& crack) {
  MaterialPointConfig c = tensile_point(k, MaterialPointPath::uniaxial_tension, h, crack);
  const double ultimate = crack::ultimate_crack_strain(k.fracture_energy, k.tensile_strength, h);
  c.final_strain = 1.2 * ultimate + k.tensile_strength / k.youngs_modulus;
  return run_material_point(c);
}

inline double peak_sxx(const MaterialPointResult& r) {
  double peak = 0.0;
  for (const MaterialPointRow& row : r.rows) peak = std::max(peak, row.sxx);
  return peak;
}

}  // namespace rockfrac::testing
