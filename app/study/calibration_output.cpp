#include "app/study/calibration_output.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/config/units.h"
#include "engine/format.h"

namespace rockfrac::app {

const std::vector<std::string>& calibrated_minerals() {
  static const std::vector<std::string> names = {"feldspar", "quartz", "biotite"};
  return names;
}

namespace {

const Param& param_of(const std::string& key) {
  const Param* p = find_param(key);
  if (!p) throw std::logic_error("calibration: no scenario key " + key);
  return *p;
}

std::string flag(bool b) { return b ? "1" : "0"; }

// "200 MPa" style text of a stress [Pa] in MPa, or GPa for a modulus.
std::string mpa(double v) { return std::isfinite(v) ? format_number_in(v, "MPa") : "-"; }
std::string gpa(double v) { return std::isfinite(v) ? format_number_in(v, "GPa") : "-"; }
std::string short_number(double v) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

const CalibrationTarget* target_of(const CalibrationPlan& plan, TargetKind kind) {
  for (const CalibrationTarget& t : plan.targets)
    if (t.kind == kind) return &t;
  return nullptr;
}

// "", "1" or "0": whether target `kind` is met in `it` (empty when it is not fitted).
std::string within_text(const CalibrationPlan& plan, const FitIteration& it, TargetKind kind) {
  const CalibrationTarget* t = target_of(plan, kind);
  return t ? flag(within_tolerance(*t, it.measured[static_cast<std::size_t>(kind)])) : "";
}

std::string ratio_within_text(const CalibrationPlan& plan, const FitIteration& it) {
  return plan.min_ucs_over_brazilian > 0 ? flag(ucs_over_brazilian(it) >= plan.min_ucs_over_brazilian)
                                         : "";
}

// Largest |measured - value| / tolerance over the fitted targets (infinite when unmeasured).
double worst_miss(const CalibrationPlan& plan, const FitIteration& it) {
  double worst = 0.0;
  for (const CalibrationTarget& t : plan.targets) {
    const double m = it.measured[static_cast<std::size_t>(t.kind)];
    worst = std::max(worst, std::isfinite(m) ? std::abs(m - t.value) / t.tolerance : INFINITY);
  }
  return worst;
}

}  // namespace

std::vector<std::pair<std::string, double>> lever_settings(const CalibrationPlan& plan,
                                                           const ScenarioConfig& base,
                                                           const std::vector<double>& values) {
  std::vector<std::pair<std::string, double>> settings;
  for (std::size_t l = 0; l < plan.levers.size(); ++l) {
    const CalibrationLever& lever = plan.levers[l];
    if (lever.kind == LeverKind::shear_tension_factor) {
      settings.emplace_back("solver.crack.shear_tension_factor", values[l]);
      continue;
    }
    for (const std::string& mineral : calibrated_minerals()) {
      const std::string key = "minerals." + mineral + "." + lever_mineral_key(lever.kind);
      settings.emplace_back(key, std::get<double>(param_of(key).get(base)) * values[l]);
    }
  }
  return settings;
}

std::vector<Override> lever_overrides(const CalibrationPlan& plan, const ScenarioConfig& base,
                                      const std::vector<double>& values) {
  std::vector<Override> overrides;
  for (const auto& [key, value] : lever_settings(plan, base, values)) {
    const std::string text = format_toml_value(param_of(key), value);
    overrides.push_back({key + "=" + text, key, text});
  }
  return overrides;
}

std::size_t best_iteration(const CalibrationPlan& plan, const std::vector<FitIteration>& history) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < history.size(); ++k)
    if (worst_miss(plan, history[k]) < worst_miss(plan, history[best]) &&
        worst_miss(plan, history[best]) > 1.0)
      best = k;
  return best;
}

std::string iterations_csv(const CalibrationPlan& plan, const std::vector<FitIteration>& history) {
  std::string csv = "iteration";
  for (const CalibrationLever& l : plan.levers) csv += "," + lever_name(l.kind);
  csv += ",ucs_Pa,brazilian_Pa,ucs_over_brazilian,youngs_modulus_Pa,ucs_within,brazilian_within,"
         "youngs_modulus_within,ratio_within\n";
  for (std::size_t k = 0; k < history.size(); ++k) {
    const FitIteration& it = history[k];
    csv += std::to_string(k + 1);
    for (double v : it.levers) csv += "," + format_number(v);
    auto number = [](double v) { return std::isfinite(v) ? format_number(v) : std::string(); };
    csv += "," + number(it.measured[0]) + "," + number(it.measured[1]) + "," +
           number(ucs_over_brazilian(it)) + "," + number(it.measured[2]);
    csv += "," + within_text(plan, it, TargetKind::ucs) + "," +
           within_text(plan, it, TargetKind::brazilian) + "," +
           within_text(plan, it, TargetKind::youngs_modulus) + "," + ratio_within_text(plan, it) +
           "\n";
  }
  return csv;
}

std::string calibration_markdown(const CalibrationPlan& plan,
                                 const std::vector<FitIteration>& history,
                                 const std::string& outcome) {
  std::ostringstream md;
  md << "# Calibration " << plan.name << "\n\n"
     << "Target file `" << plan.file.string() << "`; tests `" << plan.ucs_scenario.string()
     << "` and `" << plan.brazilian_scenario.string() << "`";
  for (const Override& o : plan.set) md << ", `" << o.argument << "`";
  md << ".\n\n| target | value | tolerance | source |\n|---|---|---|---|\n";
  for (const CalibrationTarget& t : plan.targets) {
    const bool modulus = t.kind == TargetKind::youngs_modulus;
    md << "| " << target_name(t.kind) << " | " << (modulus ? gpa(t.value) + " GPa" : mpa(t.value) + " MPa")
       << " | " << (modulus ? gpa(t.tolerance) + " GPa" : mpa(t.tolerance) + " MPa") << " | "
       << t.source << " |\n";
  }
  if (plan.min_ucs_over_brazilian > 0)
    md << "| ucs_over_brazilian | >= " << format_number(plan.min_ucs_over_brazilian)
       << " | - | " << plan.ratio_source << " |\n";
  if (std::isfinite(plan.poisson_ratio))
    md << "| poisson_ratio (reported, not fitted) | " << format_number(plan.poisson_ratio)
       << " | - | " << plan.poisson_source << " |\n";
  md << "\n| iteration |";
  for (const CalibrationLever& l : plan.levers) md << " " << lever_name(l.kind) << " |";
  md << " UCS [MPa] | BTS [MPa] | UCS / BTS | E [GPa] | within (UCS, BTS, E, ratio) |\n|---|";
  for (std::size_t l = 0; l < plan.levers.size(); ++l) md << "---|";
  md << "---|---|---|---|---|\n";
  for (std::size_t k = 0; k < history.size(); ++k) {
    const FitIteration& it = history[k];
    md << "| " << k + 1 << " |";
    for (double v : it.levers) md << " " << short_number(v) << " |";
    md << " " << short_number(it.measured[0] * 1e-6) << " | " << short_number(it.measured[1] * 1e-6)
       << " | " << short_number(ucs_over_brazilian(it)) << " | "
       << short_number(it.measured[2] * 1e-9) << " | ";
    for (const std::string& w :
         {within_text(plan, it, TargetKind::ucs), within_text(plan, it, TargetKind::brazilian),
          within_text(plan, it, TargetKind::youngs_modulus), ratio_within_text(plan, it)})
      md << (w.empty() ? "-" : w == "1" ? "yes" : "no") << " ";
    md << "|\n";
  }
  md << "\n" << outcome << "\n";
  return md.str();
}

std::string granite_include(const CalibrationPlan& plan, const ScenarioConfig& base,
                            const std::vector<double>& values,
                            const std::vector<std::string>& header) {
  std::string text;
  for (const std::string& line : header) text += "# " + line + "\n";
  text += "schema_version = 1\n";
  for (const auto& [key, value] : lever_settings(plan, base, values))
    text += key + " = " + format_toml_value(param_of(key), value) + "\n";
  return text;
}

}  // namespace rockfrac::app
