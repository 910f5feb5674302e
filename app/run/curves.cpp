#include "app/run/curves.h"

#include "engine/format.h"
#include "engine/probes.h"

namespace rockfrac::app {

const std::vector<std::string>& curve_columns() {
  static const std::vector<std::string> names = {"time_s",
                                                 "platen_displacement_m",
                                                 "nominal_strain",
                                                 "force_top_N_per_m",
                                                 "force_bottom_N_per_m",
                                                 "force_avg_N_per_m",
                                                 "stress_avg_Pa",
                                                 "mean_pressure_Pa",
                                                 "damaged_fraction",
                                                 "kinetic_energy_J_per_m",
                                                 "step",
                                                 "internal_energy_J_per_m",
                                                 "any_damage_fraction"};
  return names;
}

std::string curves_header() {
  std::string line;
  for (const std::string& name : curve_columns()) line += (line.empty() ? "" : ",") + name;
  return line + "\n";
}

std::string format_curve_row(const CurveRow& r) {
  std::string line;
  for (const double v :
       {r.time, r.platen_displacement, r.nominal_strain, r.force_top, r.force_bottom,
        r.force_average, r.stress_average, r.mean_pressure, r.damaged_fraction, r.kinetic_energy})
    line += format_number(v + 0.0) + ",";  // + 0.0: -0 is written as 0
  line += std::to_string(r.step) + "," + format_number(r.internal_energy + 0.0) + "," +
          format_number(r.any_damage_fraction) + "\n";
  return line;
}

CurveRow sample_curve_row(const Model& m, const State& s, const Scratch& w, double crack_damage) {
  const PlatenReading p = read_platens(m, w);
  CurveRow r;
  r.time = p.time;
  r.platen_displacement = p.displacement;
  r.nominal_strain = p.nominal_strain;
  r.force_top = p.force_top;
  r.force_bottom = p.force_bottom;
  r.force_average = p.force_average;
  r.stress_average = p.stress;
  r.mean_pressure = mean_pressure(m, s);
  r.damaged_fraction = damaged_fraction(s, crack_damage);
  r.kinetic_energy = kinetic_energy(m, s);
  r.step = s.step;
  r.internal_energy = internal_energy(m, s);
  std::size_t damaged = 0;
  for (const double d : s.damage) damaged += d > 0.0;
  r.any_damage_fraction =
      s.size() ? static_cast<double>(damaged) / static_cast<double>(s.size()) : 0;
  return r;
}

}  // namespace rockfrac::app
