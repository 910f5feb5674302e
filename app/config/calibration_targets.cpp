#include "app/config/calibration_targets.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <sstream>

#include "engine/format.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

std::string lever_name(LeverKind kind) {
  switch (kind) {
    case LeverKind::youngs_modulus_scale: return "youngs_modulus_scale";
    case LeverKind::compressive_strength_scale: return "compressive_strength_scale";
    case LeverKind::tensile_strength_scale: return "tensile_strength_scale";
    case LeverKind::fracture_energy_scale: return "fracture_energy_scale";
    case LeverKind::shear_tension_factor: return "shear_tension_factor";
  }
  return "";
}

std::string lever_mineral_key(LeverKind kind) {
  const std::string name = lever_name(kind);
  return kind == LeverKind::shear_tension_factor ? "" : name.substr(0, name.size() - 6);
}

const std::vector<LeverKind>& all_levers() {
  static const std::vector<LeverKind> list = {
      LeverKind::youngs_modulus_scale, LeverKind::compressive_strength_scale,
      LeverKind::tensile_strength_scale, LeverKind::fracture_energy_scale,
      LeverKind::shear_tension_factor};
  return list;
}

std::string target_name(TargetKind kind) {
  switch (kind) {
    case TargetKind::ucs: return "ucs";
    case TargetKind::brazilian: return "brazilian";
    case TargetKind::youngs_modulus: return "youngs_modulus";
  }
  return "";
}

namespace {

// One [parameters.NAME] or [targets.NAME] table as it was read: its fields with positions.
struct Table {
  SourcePosition position;  // of its first field
  std::map<std::string, TomlValue> fields;
};

const std::vector<std::string> target_fields = {"value", "tolerance", "relative_tolerance",
                                                "source", "min"};
const std::vector<std::string> lever_fields = {"target", "start", "min", "max", "exponent"};

class CalibrationLoader {
 public:
  explicit CalibrationLoader(const fs::path& file) : file_(file), label_(file.string()) {}

  CalibrationPlan load() {
    const auto entries = read_toml_file(file_, label_, {}, errors_);
    if (!entries) throw ConfigError(std::move(errors_));
    check_schema_version(*entries, label_, {}, errors_);
    for (const TomlEntry& e : *entries) classify(e);
    plan_.file = file_;
    if (plan_.name.empty()) plan_.name = file_.stem().string();
    read_targets();
    read_levers();
    check_required();
    if (!errors_.empty()) throw ConfigError(std::move(errors_));
    check_scenarios();
    if (!errors_.empty()) throw ConfigError(std::move(errors_));
    return plan_;
  }

 private:
  void error(SourcePosition p, std::string key, std::string message) {
    errors_.push_back({label_, p, std::move(key), std::move(message), {}});
  }

  void classify(const TomlEntry& e) {
    if (e.key == "schema_version") return;
    if (e.value.kind == TomlValue::Kind::table &&
        (e.key == "calibration" || e.key == "set" || e.key == "targets" || e.key == "parameters"))
      return;
    if (e.key.rfind("set.", 0) == 0) return add_setting(e, e.key.substr(4));
    for (const char* group : {"targets.", "parameters."}) {
      if (e.key.rfind(group, 0) != 0) continue;
      const std::string rest = e.key.substr(std::strlen(group));
      const std::size_t dot = rest.find('.');
      // targets.poisson_ratio = 0.31 is short for [targets.poisson_ratio] value = 0.31
      const std::string name = rest.substr(0, dot);
      const std::string field = dot == std::string::npos ? "value" : rest.substr(dot + 1);
      Table& table = (group[0] == 't' ? targets_ : levers_)[name];
      if (table.fields.empty()) table.position = e.key_position;
      table.fields[field] = e.value;
      table.fields[field].position = e.value.position;
      if (group[0] == 'p') lever_order_.push_back(name);
      return;
    }
    if (e.key.rfind("calibration.", 0) == 0) return add_calibration_key(e);
    error(e.key_position, e.key,
          "unknown key '" + e.key +
              "' in a calibration file; it has [calibration] name, ucs, brazilian, "
              "max_iterations, damping, max_step, and the tables [set], [targets.NAME] and "
              "[parameters.NAME]");
  }

  void add_setting(const TomlEntry& e, const std::string& key) {
    if (e.value.kind == TomlValue::Kind::table && is_section_name(key)) return;
    const Param* p = find_param(key);
    if (!p) return error(e.key_position, key, "[set] " + unknown_key_message(key));
    const ConvertedValue cv = convert_value(*p, e.value);
    if (!cv.error.empty()) return error(cv.position, key, "[set] " + cv.error);
    const std::string value = format_toml_value(*p, cv.value);
    plan_.set.push_back({key + "=" + value, key, value});
  }

  void add_calibration_key(const TomlEntry& e) {
    const std::string key = e.key.substr(std::strlen("calibration."));
    if (key == "name" || key == "ucs" || key == "brazilian") {
      if (e.value.kind != TomlValue::Kind::string || e.value.text.empty())
        return error(e.value.position, e.key,
                     e.key + " = " + toml_value_text(e.value) + ": expected a non-empty string");
      if (key == "name") plan_.name = e.value.text;
      const fs::path path = (file_.parent_path() / e.value.text).lexically_normal();
      if (key == "ucs") plan_.ucs_scenario = path;
      if (key == "brazilian") plan_.brazilian_scenario = path;
      scenario_positions_[key] = e.value.position;
      return;
    }
    if (key == "max_iterations") {
      if (e.value.kind != TomlValue::Kind::integer || e.value.integer < 1 || e.value.integer > 100)
        return error(e.value.position, e.key,
                     e.key + " = " + toml_value_text(e.value) +
                         ": expected an integer, 1 <= value <= 100");
      plan_.max_iterations = static_cast<int>(e.value.integer);
      return;
    }
    if (key == "damping") {
      read_number(e.value, e.key, 0.0, true, 1.0, plan_.damping);
      return;
    }
    if (key == "max_step") {
      read_number(e.value, e.key, 1.0, true, 100.0, plan_.max_step);
      return;
    }
    error(e.key_position, e.key,
          "unknown key '" + e.key + "'; [calibration] has name, ucs, brazilian, max_iterations, "
          "damping, max_step");
  }

  // A plain number min < value <= max (min <= value when !open); false and an error otherwise.
  bool read_number(const TomlValue& v, const std::string& key, double min, bool open, double max,
                   double& out) {
    const bool number = v.kind == TomlValue::Kind::integer || v.kind == TomlValue::Kind::floating;
    const double x = v.kind == TomlValue::Kind::integer ? static_cast<double>(v.integer) : v.floating;
    if (!number || (open ? !(x > min) : !(x >= min)) || !(x <= max)) {
      error(v.position, key,
            key + " = " + toml_value_text(v) + ": expected a number, " + format_number(min) +
                (open ? " < " : " <= ") + "value <= " + format_number(max));
      return false;
    }
    out = x;
    return true;
  }

  // A quantity of dimension `d` ("200 MPa", or a plain number in SI), > 0.
  bool read_quantity(const TomlValue& v, const std::string& key, Dimension d, double& out) {
    try {
      if (v.kind == TomlValue::Kind::string) out = parse_quantity_as(v.text, d);
      else if (v.kind == TomlValue::Kind::integer) out = static_cast<double>(v.integer);
      else if (v.kind == TomlValue::Kind::floating) out = v.floating;
      else throw UnitError{"expected a quantity such as \"200 MPa\""};
      if (!(out > 0.0)) throw UnitError{"must be > 0"};
      return true;
    } catch (const UnitError& u) {
      error(v.position, key, key + " = " + toml_value_text(v) + ": " + u.message + " (" +
                                 dimension_name(d) + " > 0, e.g. in " + dimension_units(d) + ")");
      return false;
    }
  }

  void check_fields(const std::string& prefix, const Table& t, const std::vector<std::string>& allowed) {
    for (const auto& [field, value] : t.fields)
      if (std::find(allowed.begin(), allowed.end(), field) == allowed.end())
        error(value.position, prefix + "." + field,
              "unknown key '" + prefix + "." + field + "'; allowed: " + join_text(allowed, ", "));
  }

  std::string source_of(const Table& t, const std::string& key) {
    const auto it = t.fields.find("source");
    if (it == t.fields.end()) return "";
    if (it->second.kind != TomlValue::Kind::string)
      error(it->second.position, key + ".source", key + ".source: expected a string");
    return it->second.text;
  }

  void read_targets() {
    for (const auto& [name, table] : targets_) {
      const std::string key = "targets." + name;
      check_fields(key, table, target_fields);
      const std::string source = source_of(table, key);
      const auto value = table.fields.find("value");
      const auto min = table.fields.find("min");
      if (name == "ucs_over_brazilian") {
        if (min == table.fields.end())
          error(table.position, key + ".min", key + ": expected min = N (a lower bound of UCS / BTS)");
        else if (read_number(min->second, key + ".min", 0.0, true, 1000.0, plan_.min_ucs_over_brazilian))
          plan_.ratio_source = source;
        continue;
      }
      if (name == "poisson_ratio") {
        if (value == table.fields.end()) error(table.position, key, key + ": expected value = nu");
        else if (read_number(value->second, key + ".value", -1.0, true, 0.5, plan_.poisson_ratio))
          plan_.poisson_source = source;
        continue;
      }
      std::optional<TargetKind> kind;
      for (TargetKind k : {TargetKind::ucs, TargetKind::brazilian, TargetKind::youngs_modulus})
        if (target_name(k) == name) kind = k;
      if (!kind) {
        error(table.position, key,
              "unknown target '" + name + "'; targets are ucs, brazilian, youngs_modulus (fitted), "
              "poisson_ratio (reported) and ucs_over_brazilian (min)");
        continue;
      }
      read_fitted_target(*kind, key, table, source);
    }
    std::sort(plan_.targets.begin(), plan_.targets.end(),
              [](const CalibrationTarget& a, const CalibrationTarget& b) { return a.kind < b.kind; });
  }

  void read_fitted_target(TargetKind kind, const std::string& key, const Table& table,
                          const std::string& source) {
    CalibrationTarget t{kind, 0.0, 0.0, source};
    const auto value = table.fields.find("value");
    if (value == table.fields.end())
      return error(table.position, key + ".value", key + ": missing value (a stress, e.g. \"200 MPa\")");
    if (!read_quantity(value->second, key + ".value", dim::stress, t.value)) return;
    const auto absolute = table.fields.find("tolerance");
    const auto relative = table.fields.find("relative_tolerance");
    if ((absolute == table.fields.end()) == (relative == table.fields.end()))
      return error(table.position, key,
                   key + ": give one of tolerance (a stress) or relative_tolerance (0 < value <= 1)");
    if (absolute != table.fields.end()) {
      if (!read_quantity(absolute->second, key + ".tolerance", dim::stress, t.tolerance)) return;
    } else {
      double fraction = 0.0;
      if (!read_number(relative->second, key + ".relative_tolerance", 0.0, true, 1.0, fraction)) return;
      t.tolerance = fraction * t.value;
    }
    plan_.targets.push_back(t);
  }

  void read_levers() {
    std::vector<std::string> seen;
    for (const std::string& name : lever_order_) {
      if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
      seen.push_back(name);
      read_lever(name, levers_.at(name));
    }
  }

  void read_lever(const std::string& name, const Table& table) {
    const std::string key = "parameters." + name;
    std::optional<LeverKind> kind;
    std::vector<std::string> names;
    for (LeverKind k : all_levers()) {
      names.push_back(lever_name(k));
      if (lever_name(k) == name) kind = k;
    }
    if (!kind)
      return error(table.position, key,
                   "unknown parameter '" + name + "'; allowed: " + join_text(names, ", "));
    check_fields(key, table, lever_fields);
    CalibrationLever lever;
    lever.kind = *kind;
    const auto target = table.fields.find("target");
    bool known_target = false;
    for (const CalibrationTarget& t : plan_.targets)
      if (target != table.fields.end() && target->second.kind == TomlValue::Kind::string &&
          target->second.text == target_name(t.kind)) {
        lever.target = t.kind;
        known_target = true;
      }
    if (!known_target)  // reported; the bounds below are still checked
      error(target == table.fields.end() ? table.position : target->second.position,
            key + ".target",
            key + ".target: expected the name of a fitted target of this file (ucs, "
            "brazilian or youngs_modulus with a [targets.NAME] table)");
    const bool factor = *kind == LeverKind::shear_tension_factor;
    const double low = factor ? 1.0 : 0.0, high = factor ? 100.0 : 1000.0;  // schema: [1, 100]
    for (auto [field, out] : {std::pair{"start", &lever.start}, std::pair{"min", &lever.min},
                              std::pair{"max", &lever.max}}) {
      const auto it = table.fields.find(field);
      if (it == table.fields.end())
        return error(table.position, key + "." + field, key + ": missing " + field);
      if (!read_number(it->second, key + "." + field, low, !factor, high, *out)) return;
    }
    if (!(lever.min <= lever.start && lever.start <= lever.max))
      return error(table.position, key,
                   key + ": expected min <= start <= max, got " + format_number(lever.min) +
                       ", " + format_number(lever.start) + ", " + format_number(lever.max));
    const auto exponent = table.fields.find("exponent");
    if (exponent != table.fields.end() &&
        read_number(exponent->second, key + ".exponent", -10.0, false, 10.0, lever.exponent) &&
        std::abs(lever.exponent) < 1e-3)
      error(exponent->second.position, key + ".exponent",
            key + ".exponent: expected |value| >= 0.001 (a first guess of d ln(target) / d ln(" +
                name + "))");
    if (known_target) plan_.levers.push_back(lever);
  }

  void check_required() {
    if (plan_.ucs_scenario.empty())
      error({}, "calibration.ucs", "missing required key 'calibration.ucs' (the compression test)");
    if (plan_.brazilian_scenario.empty())
      error({}, "calibration.brazilian",
            "missing required key 'calibration.brazilian' (the Brazilian disc)");
    if (plan_.targets.empty())
      error({}, "targets", "a calibration needs at least one of [targets.ucs], [targets.brazilian], "
                           "[targets.youngs_modulus]");
    for (const CalibrationTarget& t : plan_.targets)
      if (std::none_of(plan_.levers.begin(), plan_.levers.end(),
                       [&](const CalibrationLever& l) { return l.target == t.kind; }))
        error({}, "targets." + target_name(t.kind),
              "target " + target_name(t.kind) + " has no [parameters.NAME] with target = \"" +
                  target_name(t.kind) + "\" to move it");
  }

  // Both scenarios load with [set] applied (their errors noted as coming from this file).
  void check_scenarios() {
    for (const auto& [key, path] : {std::pair{"ucs", plan_.ucs_scenario},
                                    std::pair{"brazilian", plan_.brazilian_scenario}}) {
      try {
        load_scenario(path, plan_.set);
      } catch (const ConfigError& e) {
        for (Diagnostic d : e.diagnostics()) {
          d.notes.push_back("scenario calibration." + std::string(key) + " of " +
                            source_location(label_, scenario_positions_[key]));
          errors_.push_back(std::move(d));
        }
      }
    }
  }

  fs::path file_;
  std::string label_;
  CalibrationPlan plan_;
  std::map<std::string, Table> targets_, levers_;
  std::vector<std::string> lever_order_;
  std::map<std::string, SourcePosition> scenario_positions_;
  std::vector<Diagnostic> errors_;
};

}  // namespace

CalibrationPlan load_calibration(const fs::path& file) { return CalibrationLoader(file).load(); }

bool is_calibration_file(const fs::path& file) {
  std::vector<Diagnostic> ignored;
  const auto entries = read_toml_file(file, file.string(), {}, ignored);
  return entries && std::any_of(entries->begin(), entries->end(), [](const TomlEntry& e) {
           return e.key == "calibration" || e.key.rfind("calibration.", 0) == 0;
         });
}

std::string calibration_summary(const CalibrationPlan& plan) {
  std::ostringstream out;
  out << "calibration '" << plan.name << "': ucs " << plan.ucs_scenario.string() << ", brazilian "
      << plan.brazilian_scenario.string() << "\n";
  for (const Override& o : plan.set) out << "  set " << o.key << " = " << o.value << "\n";
  for (const CalibrationTarget& t : plan.targets) {
    const bool modulus = t.kind == TargetKind::youngs_modulus;
    const double unit = modulus ? 1e9 : 1e6;
    out << "  target " << target_name(t.kind) << " = " << t.value / unit << " +- "
        << t.tolerance / unit << (modulus ? " GPa" : " MPa") << " (" << t.source << ")\n";
  }
  if (!std::isnan(plan.min_ucs_over_brazilian))
    out << "  target ucs / brazilian >= " << plan.min_ucs_over_brazilian << "\n";
  for (const CalibrationLever& l : plan.levers)
    out << "  lever " << lever_name(l.kind) << " for " << target_name(l.target) << ": start "
        << l.start << ", in [" << l.min << ", " << l.max << "]\n";
  out << "  at most " << plan.max_iterations << " iterations, damping " << plan.damping
      << ", max step x " << plan.max_step << "\n";
  return out.str();
}

}  // namespace rockfrac::app
