// Material-point driver: one particle, no neighbours, a prescribed plane-stress strain path.
//
// Each increment adds the plane-stress Hooke increment (docs/engine.md §3.5 without rotation)
//   dsxx = E/(1-nu^2) (dexx + nu deyy),  dsyy = E/(1-nu^2) (deyy + nu dexx),  dsxy = E/(1+nu) dexy
// to the stress and calls the material's update (strength check, return, damage) on a
// one-particle State. It is how a mineral is calibrated without running SPH.
//
// Standard paths are defined by a stress direction d and strained along C^-1 d (C the
// plane-stress stiffness). The proportional return keeps the stress parallel to d, so a
// uniaxial path stays exactly uniaxial before and after the peak.
//
// With free_lateral, the yy strain increment of a uniaxial path is found by the secant method
// on syy(deyy) = 0 (to |syy| <= 1e-9 |sxx| + 1e-3 Pa), each try from the state before the increment.
//
// Dissipation per increment is sigma_{n+1} : d_eps_p with d_eps_p = C^-1 (sigma_trial -
// sigma_{n+1}) [J/m^3]: the work of the returned stress on the strain the return removed
// (backward-Euler plastic work; the tension cut at D = 1 is included).
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "engine/config.h"

namespace rockfrac {

// Small-strain tensor components [-]; xy is the tensor component, gamma_xy / 2.
struct PlaneStrain {
  double xx = 0.0;
  double yy = 0.0;
  double xy = 0.0;
};

enum class MaterialPointPath {
  uniaxial_tension,      // stress direction (sxx, syy, sxy) = (1, 0, 0)
  uniaxial_compression,  // (-1, 0, 0)
  biaxial_compression,   // (-1, -1, 0): equal biaxial
  biaxial_tension,       // (1, 1, 0): equal biaxial tension
  pure_shear,            // (0, 0, 1): principal (tau, 0, -tau)
  strain_increments,     // table rows are strain increments
  total_strains,         // table rows are total strains (from an unstrained start)
};

struct MaterialPointConfig {
  std::string material = "utss_damage";  // registered material name
  MineralProperties mineral;             // default: feldspar of docs/materials.md §3.1
  double strength_scale = 1.0;           // Weibull w of the particle [-]
  double smoothing_length = 0.4e-3;      // h [m] (crack band eps_f_min, utss.h) [P]
  double initial_damage = 0.0;           // D at the start, in [0, 1]
  CrackConfig crack;                     // options of utss_tensile_damage's tensile channel
  // Uniaxial paths only: the lateral (yy) strain increment is solved for, each increment, so
  // that syy = 0 after the update (free lateral extension, as at the free sides of a block or
  // across a crack band). false: the strain follows C^-1 d, which keeps syy = 0 only while the
  // return is proportional.
  bool free_lateral = false;
  MaterialPointPath path = MaterialPointPath::uniaxial_compression;
  // Standard paths: magnitude of the leading strain component (exx for the uniaxial and
  // biaxial paths, exy for pure shear) at the end of the path [-].
  double final_strain = 0.01;
  int increments = 2000;           // standard paths: equal increments
  std::vector<PlaneStrain> table;  // strain_increments / total_strains paths
};

struct MaterialPointRow {
  int increment = 0;                       // 0 = the initial state
  PlaneStrain strain;                      // total strain [-]
  double sxx = 0.0, syy = 0.0, sxy = 0.0;  // stress, tension positive [Pa]
  double pressure = 0.0;                   // p_c = -(sxx + syy)/3 [Pa]
  double sqrt_j2 = 0.0;                    // [Pa]
  double damage = 0.0;                     // D [-]
  double tensile_damage = 0.0;             // d_t of utss_tensile_damage [-]
  double crack_normal_x = 0.0, crack_normal_y = 0.0;  // its crack normal (0, 0 = none)
  double plastic_strain = 0.0;             // accumulated equivalent plastic strain [-]
  double dissipation_increment = 0.0;      // sigma_{n+1} : d_eps_p of this increment [J/m^3]
  double dissipation = 0.0;                // accumulated [J/m^3]
};

struct MaterialPointResult {
  std::vector<MaterialPointRow> rows;  // increments + 1 rows, starting with the initial state
};

// Throws std::invalid_argument on an invalid config or material parameters.
MaterialPointResult run_material_point(const MaterialPointConfig& config);

// One header line, then one line per row, SI units.
void write_material_point_csv(std::ostream& out, const MaterialPointResult& result);

// Stress direction d of a standard path (not of a table path).
PlaneStrain path_stress_direction(MaterialPointPath path);
// Strain-increment direction C^-1 d of a standard path, scaled so its leading component is
// +-1 [-]. Depends only on nu.
PlaneStrain path_strain_direction(MaterialPointPath path, double poisson_ratio);

// Names as in the enum ("uniaxial_tension", ...). parse throws std::invalid_argument listing
// the known names.
std::string_view material_point_path_name(MaterialPointPath path);
MaterialPointPath parse_material_point_path(std::string_view name);

// Rows of three numbers "exx eyy exy" (separated by commas and/or spaces); blank lines,
// '#' comments and a first non-numeric header line are skipped. Throws std::runtime_error
// naming the line on anything else.
std::vector<PlaneStrain> read_strain_table(std::istream& in);

}  // namespace rockfrac
