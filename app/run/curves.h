// curves.csv: the measured curves of a run, one row per sample (docs/usage.md "curves.csv").
//
// The first ten columns and their names are fixed (scripts read them); columns are only
// ever appended after them. Units are SI; forces are per unit thickness (2D plane stress).
// The platen columns (time, displacement, strain, forces, stress) are the engine's platen
// reading of the last step, taken at that step's start time t_n (engine/probes.h); the field
// columns (mean pressure, damage, energies) are of the state after the step.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/scratch.h"
#include "engine/state.h"

namespace rockfrac::app {

struct CurveRow {
  double time = 0.0;                 // t_n of the platen reading [s]
  double platen_displacement = 0.0;  // closure of the platens [m]
  double nominal_strain = 0.0;       // closure / L [-]
  double force_top = 0.0;            // P_top, compressive positive [N/m]
  double force_bottom = 0.0;         // P_bot [N/m]
  double force_average = 0.0;        // P_avg [N/m]
  double stress_average = 0.0;       // 2 P/(pi D) or P / W [Pa]
  double mean_pressure = 0.0;        // volume-weighted p_c (docs/engine.md §5.7) [Pa]
  double damaged_fraction = 0.0;     // fraction of particles with D >= probes.crack_damage [-]
  double kinetic_energy = 0.0;       // sum m v^2 / 2 [J/m]
  // appended columns
  std::int64_t step = 0;             // steps taken
  double internal_energy = 0.0;      // sum m e [J/m]
  double any_damage_fraction = 0.0;  // fraction of particles with D > 0 [-]
  bool operator==(const CurveRow&) const = default;
};

// The column names, in order: the ten fixed ones, then step, internal_energy_J_per_m,
// any_damage_fraction.
const std::vector<std::string>& curve_columns();
inline constexpr int fixed_curve_columns = 10;

std::string curves_header();                        // the names joined by ',' and a newline
std::string format_curve_row(const CurveRow& row);  // shortest exact decimals, newline

// One row from the state after a step and the platen reading of that step. O(n).
CurveRow sample_curve_row(const Model& model, const State& state, const Scratch& scratch,
                          double crack_damage);

}  // namespace rockfrac::app
