// `rockfrac material-point`: engine/materials/material_point.h from the command line.
#include <fstream>
#include <ostream>
#include <sstream>

#include "app/atomic_file.h"
#include "app/commands.h"
#include "app/scenario.h"
#include "common/format.h"
#include "engine/materials/material_point.h"

namespace rockfrac::app {

namespace {

constexpr const char* usage = R"(usage: rockfrac material-point [options]

Drive one material point of a constitutive model along a plane-stress strain path (no
neighbours; engine/materials/material_point.h) and print one CSV row per increment.

options:
  --mineral NAME        feldspar, quartz or biotite (default feldspar)
  --scenario FILE       take the minerals (and --set overrides) from a scenario file
  --set KEY=VALUE       override a scenario key (with or without --scenario)
  --material NAME       registered material (default utss_damage)
  --path NAME           uniaxial_tension, uniaxial_compression (default), biaxial_compression,
                        pure_shear, strain_increments, total_strains
  --final-strain X      leading strain component at the end of a standard path (default 0.01)
  --increments N        equal increments of a standard path (default 2000)
  --table FILE          rows "exx eyy exy" for the strain_increments / total_strains paths
  --initial-damage X    D at the start, in [0, 1] (default 0)
  --strength-scale W    Weibull w of the particle (default 1)
  --smoothing-length H  h in metres (crack band; default 0.4e-3 = the paper's h)
  --out FILE            write the CSV to FILE (atomically) instead of stdout
  --help                show this help

columns: increment, exx, eyy, exy, sxx_Pa, syy_Pa, sxy_Pa, pressure_Pa, sqrt_j2_Pa, damage,
plastic_strain, dissipation_increment_J_per_m3, dissipation_J_per_m3 (docs/materials.md).
)";

struct Problem {
  std::string message;
};

double real_value(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw Problem{option + " " + text + ": expected a number"};
  return v;
}

int integer_value(const std::string& option, const std::string& text) {
  const double v = real_value(option, text);
  if (v != static_cast<int>(v) || v < 1)
    throw Problem{option + " " + text + ": expected a positive integer"};
  return static_cast<int>(v);
}

}  // namespace

int material_point_command(int argc, char** argv, std::ostream& out, std::ostream& err) {
  const std::vector<std::string> args(argv + std::min(argc, 1), argv + argc);
  MaterialPointConfig config;
  std::string mineral = "feldspar", out_file, table_file, scenario_file;
  std::vector<Override> overrides;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a == "--help" || a == "-h") {
        out << usage;
        return exit_ok;
      }
      if (i + 1 >= args.size())
        throw Problem{a.rfind("--", 0) == 0 ? a + " needs a value"
                                            : "unexpected argument '" + a + "'"};
      const std::string& v = args[++i];
      if (a == "--mineral")
        mineral = v;
      else if (a == "--scenario")
        scenario_file = v;
      else if (a == "--set")
        overrides.push_back(parse_override(v));
      else if (a == "--material")
        config.material = v;
      else if (a == "--path")
        config.path = parse_material_point_path(v);
      else if (a == "--final-strain")
        config.final_strain = real_value(a, v);
      else if (a == "--increments")
        config.increments = integer_value(a, v);
      else if (a == "--table")
        table_file = v;
      else if (a == "--initial-damage")
        config.initial_damage = real_value(a, v);
      else if (a == "--strength-scale")
        config.strength_scale = real_value(a, v);
      else if (a == "--smoothing-length")
        config.smoothing_length = real_value(a, v);
      else if (a == "--out")
        out_file = v;
      else
        throw Problem{"unknown option '" + a + "'"};
    }
    ScenarioConfig scenario;
    if (!scenario_file.empty()) {
      scenario = load_scenario(scenario_file, overrides).config;
    } else if (!overrides.empty()) {
      scenario =
          load_scenario_text("schema_version = 1\n", "material-point.toml", overrides).config;
    }
    const auto& minerals = scenario.simulation.minerals;
    const auto found = std::find_if(minerals.begin(), minerals.end(),
                                    [&](const MineralProperties& m) { return m.name == mineral; });
    if (found == minerals.end())
      throw Problem{"--mineral " + mineral + ": not a mineral of the table"};
    config.mineral = *found;
    if (!table_file.empty()) {
      std::ifstream in(table_file);
      if (!in) throw Problem{"--table " + table_file + ": cannot read the file"};
      config.table = read_strain_table(in);
    }
    const MaterialPointResult result = run_material_point(config);
    if (out_file.empty()) {
      write_material_point_csv(out, result);
    } else {
      write_file_atomically(out_file,
                            [&](std::ostream& o) { write_material_point_csv(o, result); });
      err << "rockfrac material-point: " << result.rows.size() << " rows in " << out_file << "\n";
    }
    return exit_ok;
  } catch (const Problem& p) {
    err << "rockfrac material-point: " << p.message << " (see rockfrac material-point --help)\n";
    return exit_usage;
  } catch (const ConfigError& e) {
    for (const Diagnostic& d : e.diagnostics()) err << d.format() << "\n";
    return exit_usage;
  } catch (const std::invalid_argument& e) {
    err << "rockfrac material-point: " << e.what() << "\n";
    return exit_usage;
  } catch (const std::exception& e) {
    err << "rockfrac material-point: " << e.what() << "\n";
    return exit_run_failed;
  }
}

}  // namespace rockfrac::app
