// Material-point driver (see material_point.h for the equations).
#include "engine/materials/material_point.h"

#include <array>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "engine/format.h"
#include "engine/limits.h"
#include "engine/material.h"
#include "engine/materials/utss.h"
#include "engine/state.h"

namespace rockfrac {

namespace {

// Plane-stress Hooke's law and its inverse for tensor shear strain.
struct PlaneStressElasticity {
  double E;
  double nu;

  utss::PlaneStress stress(const PlaneStrain& e) const {
    const double c11 = E / (1.0 - nu * nu);
    return {c11 * (e.xx + nu * e.yy), c11 * (e.yy + nu * e.xx), E / (1.0 + nu) * e.xy};
  }
  PlaneStrain strain(const utss::PlaneStress& s) const {
    return {(s.sxx - nu * s.syy) / E, (s.syy - nu * s.sxx) / E, (1.0 + nu) / E * s.sxy};
  }
};

constexpr std::array<std::pair<MaterialPointPath, std::string_view>, 7> kPathNames = {{
    {MaterialPointPath::uniaxial_tension, "uniaxial_tension"},
    {MaterialPointPath::uniaxial_compression, "uniaxial_compression"},
    {MaterialPointPath::biaxial_compression, "biaxial_compression"},
    {MaterialPointPath::biaxial_tension, "biaxial_tension"},
    {MaterialPointPath::pure_shear, "pure_shear"},
    {MaterialPointPath::strain_increments, "strain_increments"},
    {MaterialPointPath::total_strains, "total_strains"},
}};

bool is_table_path(MaterialPointPath path) {
  return path == MaterialPointPath::strain_increments || path == MaterialPointPath::total_strains;
}

// The strain increment of every step of the path.
std::vector<PlaneStrain> strain_increments(const MaterialPointConfig& c) {
  if (c.path == MaterialPointPath::strain_increments) return c.table;
  std::vector<PlaneStrain> steps;
  if (c.path == MaterialPointPath::total_strains) {
    PlaneStrain previous;
    for (const PlaneStrain& total : c.table) {
      steps.push_back({total.xx - previous.xx, total.yy - previous.yy, total.xy - previous.xy});
      previous = total;
    }
    return steps;
  }
  const PlaneStrain d = path_strain_direction(c.path, c.mineral.poisson_ratio);
  const double size = c.final_strain / c.increments;
  steps.assign(c.increments, PlaneStrain{d.xx * size, d.yy * size, d.xy * size});
  return steps;
}

void validate(const MaterialPointConfig& c) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("material point: " + what);
  };
  require(c.mineral.youngs_modulus > 0.0, "youngs_modulus must be > 0");
  require(c.mineral.poisson_ratio > limits::min_poisson_ratio &&
              c.mineral.poisson_ratio < limits::max_poisson_ratio,
          "poisson_ratio must lie in (" + format_number(limits::min_poisson_ratio) + ", " +
              format_number(limits::max_poisson_ratio) + ")");
  require(c.initial_damage >= 0.0 && c.initial_damage <= 1.0, "initial_damage must lie in [0, 1]");
  require(!c.free_lateral || c.path == MaterialPointPath::uniaxial_tension ||
              c.path == MaterialPointPath::uniaxial_compression,
          "free_lateral needs the uniaxial_tension or uniaxial_compression path");
  if (is_table_path(c.path)) {
    require(!c.table.empty(), "a table path needs at least one row");
  } else {
    require(c.increments >= 1, "increments must be >= 1");
    require(std::isfinite(c.final_strain), "final_strain must be finite");
  }
}

MaterialPointRow make_row(int increment, const PlaneStrain& strain, const State& s) {
  MaterialPointRow row;
  row.increment = increment;
  row.strain = strain;
  row.sxx = s.sxx[0];
  row.syy = s.syy[0];
  row.sxy = s.sxy[0];
  const utss::PrincipalStresses principal = utss::principal_stresses({row.sxx, row.syy, row.sxy});
  row.pressure = utss::pressure(principal);
  row.sqrt_j2 = std::sqrt(utss::second_invariant(principal));
  row.damage = s.damage[0];
  row.tensile_damage = s.tensile_damage[0];
  row.crack_normal_x = s.crack_normal_x[0];
  row.crack_normal_y = s.crack_normal_y[0];
  row.plastic_strain = s.plastic_strain[0];
  return row;
}

}  // namespace

PlaneStrain path_stress_direction(MaterialPointPath path) {
  switch (path) {
    case MaterialPointPath::uniaxial_tension:
      return {1.0, 0.0, 0.0};
    case MaterialPointPath::uniaxial_compression:
      return {-1.0, 0.0, 0.0};
    case MaterialPointPath::biaxial_compression:
      return {-1.0, -1.0, 0.0};
    case MaterialPointPath::biaxial_tension:
      return {1.0, 1.0, 0.0};
    case MaterialPointPath::pure_shear:
      return {0.0, 0.0, 1.0};
    case MaterialPointPath::strain_increments:
    case MaterialPointPath::total_strains:
      break;
  }
  throw std::invalid_argument("material point: a table path has no stress direction");
}

PlaneStrain path_strain_direction(MaterialPointPath path, double poisson_ratio) {
  const PlaneStrain d = path_stress_direction(path);
  const PlaneStrain e = PlaneStressElasticity{1.0, poisson_ratio}.strain({d.xx, d.yy, d.xy});
  const double leading = path == MaterialPointPath::pure_shear ? e.xy : std::abs(e.xx);
  return {e.xx / leading, e.yy / leading, e.xy / leading};
}

namespace {

// One increment: the Hooke trial from `before` plus the material's update, into `after`.
void apply_increment(const Material& material, const PlaneStressElasticity& elasticity,
                     const State& before, const PlaneStrain& de, State& after) {
  after = before;
  const utss::PlaneStress increment = elasticity.stress(de);
  after.sxx[0] += increment.sxx;
  after.syy[0] += increment.syy;
  after.sxy[0] += increment.sxy;
  material.update(after, Range{0, 1});
}

// free_lateral: the secant method on syy(deyy) = 0 from the elastic guess de.yy; `de` is
// updated to the increment found.
void apply_free_lateral_increment(const Material& material,
                                  const PlaneStressElasticity& elasticity, const State& before,
                                  PlaneStrain& de, State& after) {
  const double plane_modulus = elasticity.E / (1.0 - elasticity.nu * elasticity.nu);
  apply_increment(material, elasticity, before, de, after);
  double previous_eyy = de.yy, previous_syy = after.syy[0];
  de.yy -= previous_syy / plane_modulus;  // first correction on the elastic slope
  for (int iteration = 0; iteration < 100; ++iteration) {
    apply_increment(material, elasticity, before, de, after);
    const double syy = after.syy[0];
    if (std::abs(syy) <= 1e-9 * std::abs(after.sxx[0]) + 1e-3) return;
    const double slope = (syy - previous_syy) / (de.yy - previous_eyy);
    previous_eyy = de.yy;
    previous_syy = syy;
    de.yy -= syy / (std::isfinite(slope) && slope > 0.0 ? slope : plane_modulus);
  }
  throw std::runtime_error("material point: the free lateral strain did not converge (syy = " +
                           format_number(after.syy[0]) + " Pa)");
}

}  // namespace

MaterialPointResult run_material_point(const MaterialPointConfig& config) {
  validate(config);
  const std::vector<MineralProperties> minerals = {config.mineral};
  const std::vector<int> mineral = {0};
  const std::vector<double> strength_scale = {config.strength_scale};
  const std::vector<double> youngs_modulus = {config.mineral.youngs_modulus};
  const std::vector<double> poisson_ratio = {config.mineral.poisson_ratio};
  const MaterialInputs inputs{&minerals,      &mineral,
                              &strength_scale, &youngs_modulus,
                              config.smoothing_length, &poisson_ratio,
                              config.crack};
  const std::shared_ptr<const Material> material = make_material(config.material, inputs);
  const PlaneStressElasticity elasticity{config.mineral.youngs_modulus,
                                         config.mineral.poisson_ratio};

  State state;
  state.resize(1);
  state.damage[0] = config.initial_damage;
  State next = state;
  const std::vector<PlaneStrain> steps = strain_increments(config);

  MaterialPointResult result;
  result.rows.reserve(steps.size() + 1);
  PlaneStrain strain;
  result.rows.push_back(make_row(0, strain, state));
  for (std::size_t n = 0; n < steps.size(); ++n) {
    PlaneStrain de = steps[n];
    if (config.free_lateral)
      apply_free_lateral_increment(*material, elasticity, state, de, next);
    else
      apply_increment(*material, elasticity, state, de, next);
    strain = {strain.xx + de.xx, strain.yy + de.yy, strain.xy + de.xy};
    const utss::PlaneStress increment = elasticity.stress(de);
    const utss::PlaneStress trial{state.sxx[0] + increment.sxx, state.syy[0] + increment.syy,
                                  state.sxy[0] + increment.sxy};
    std::swap(state, next);

    const PlaneStrain plastic = elasticity.strain(
        {trial.sxx - state.sxx[0], trial.syy - state.syy[0], trial.sxy - state.sxy[0]});
    MaterialPointRow row = make_row(static_cast<int>(n + 1), strain, state);
    row.dissipation_increment =
        row.sxx * plastic.xx + row.syy * plastic.yy + 2.0 * row.sxy * plastic.xy;
    row.dissipation = result.rows.back().dissipation + row.dissipation_increment;
    result.rows.push_back(row);
  }
  return result;
}

void write_material_point_csv(std::ostream& out, const MaterialPointResult& result) {
  out << "increment,exx,eyy,exy,sxx_Pa,syy_Pa,sxy_Pa,pressure_Pa,sqrt_j2_Pa,damage,"
         "plastic_strain,dissipation_increment_J_per_m3,dissipation_J_per_m3,tensile_damage,"
         "crack_normal_x,crack_normal_y\n";
  const auto old_precision = out.precision(10);
  for (const MaterialPointRow& r : result.rows) {
    out << r.increment << ',' << r.strain.xx << ',' << r.strain.yy << ',' << r.strain.xy << ','
        << r.sxx << ',' << r.syy << ',' << r.sxy << ',' << r.pressure << ',' << r.sqrt_j2 << ','
        << r.damage << ',' << r.plastic_strain << ',' << r.dissipation_increment << ','
        << r.dissipation << ',' << r.tensile_damage << ',' << r.crack_normal_x << ','
        << r.crack_normal_y << '\n';
  }
  out.precision(old_precision);
}

std::string_view material_point_path_name(MaterialPointPath path) {
  for (const auto& [value, name] : kPathNames)
    if (value == path) return name;
  return "unknown";
}

MaterialPointPath parse_material_point_path(std::string_view name) {
  std::string known;
  for (const auto& [value, candidate] : kPathNames) {
    if (candidate == name) return value;
    known += (known.empty() ? "" : ", ") + std::string(candidate);
  }
  throw std::invalid_argument("unknown material-point path '" + std::string(name) +
                              "' (known: " + known + ")");
}

std::vector<PlaneStrain> read_strain_table(std::istream& in) {
  std::vector<PlaneStrain> rows;
  std::string line;
  int line_number = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    for (char& ch : line)
      if (ch == ',') ch = ' ';
    std::istringstream fields(line);
    std::string first;
    if (!(fields >> first)) continue;  // blank or comment only
    std::istringstream all(line);
    PlaneStrain e;
    std::string rest;
    if (all >> e.xx >> e.yy >> e.xy && !(all >> rest)) {
      rows.push_back(e);
      header_allowed = false;
      continue;
    }
    if (header_allowed) {
      header_allowed = false;
      continue;
    }
    throw std::runtime_error("strain table line " + std::to_string(line_number) +
                             ": expected three numbers 'exx eyy exy', got '" + line + "'");
  }
  return rows;
}

}  // namespace rockfrac
