// `rockfrac material-point`: engine/materials/material_point.h from the command line.
#include <fstream>
#include <ostream>
#include <sstream>

#include "app/cli/commands.h"
#include "app/config/config_schema.h"
#include "app/config/scenario.h"
#include "app/sys/atomic_file.h"
#include "app/cli/options.h"
#include "engine/format.h"
#include "engine/materials/material_point.h"

namespace rockfrac::app {

namespace {

const std::vector<OptionSpec>& material_point_options() {
  static const std::vector<OptionSpec> options = {
      {"--mineral", "NAME", "feldspar, quartz or biotite (default feldspar)"},
      {"--scenario", "FILE", "take the minerals (and --set overrides) from a scenario file"},
      {"--set", "KEY=VALUE", "override a scenario key (with or without --scenario)"},
      {"--material", "NAME", "registered material (default utss_damage; utss_tensile_damage "
       "takes solver.crack.* from the scenario or --set)"},
      {"--path", "NAME",
       "uniaxial_tension, uniaxial_compression (default), biaxial_compression, "
       "biaxial_tension, pure_shear, strain_increments, total_strains"},
      {"--free-lateral", "", "uniaxial paths: solve the lateral strain so that syy = 0"},
      {"--final-strain", "X",
       "leading strain component at the end of a standard path (default 0.01)"},
      {"--increments", "N", "equal increments of a standard path (default 2000)"},
      {"--table", "FILE", "rows \"exx eyy exy\" for the strain_increments / total_strains paths"},
      {"--initial-damage", "X", "D at the start, in [0, 1] (default 0)"},
      {"--strength-scale", "W", "Weibull w of the particle (default 1)"},
      {"--smoothing-length", "H", "h in metres (crack band; default 0.4e-3 = the paper's h)"},
      {"--out", "FILE", "write the CSV to FILE (atomically) instead of stdout"},
      {"--help", "", "show this help"},
  };
  return options;
}

void print_usage(std::ostream& out) {
  print_command_help(
      out, "material-point", "",
      "Drive one material point of a constitutive model along a plane-stress strain path (no\n"
      "neighbours; engine/materials/material_point.h) and print one CSV row per increment.",
      material_point_options(),
      "columns: increment, exx, eyy, exy, sxx_Pa, syy_Pa, sxy_Pa, pressure_Pa, sqrt_j2_Pa, "
      "damage,\nplastic_strain, dissipation_increment_J_per_m3, dissipation_J_per_m3, "
      "tensile_damage,\ncrack_normal_x, crack_normal_y (docs/materials.md).\n");
}

// The driver's configuration from the parsed options.
MaterialPointConfig config_of(const ParsedArgs& args) {
  MaterialPointConfig config;
  if (const auto v = args.value("--material")) config.material = *v;
  if (const auto v = args.value("--path")) config.path = parse_material_point_path(*v);
  config.final_strain = real_option(args, "--final-strain", config.final_strain);
  if (args.has("--increments"))
    config.increments = static_cast<int>(positive_integer_option(args, "--increments", 1));
  config.initial_damage = real_option(args, "--initial-damage", config.initial_damage);
  config.strength_scale = real_option(args, "--strength-scale", config.strength_scale);
  config.smoothing_length = real_option(args, "--smoothing-length", config.smoothing_length);
  config.free_lateral = args.has("--free-lateral");
  return config;
}

}  // namespace

int material_point_command(int argc, char** argv, std::ostream& out, std::ostream& err) {
  const std::vector<std::string> argv_words(argv + std::min(argc, 1), argv + argc);
  try {
    const ParsedArgs args = parse_options(material_point_options(), argv_words, nearest_name);
    if (args.has("--help")) {
      print_usage(out);
      return exit_ok;
    }
    if (!args.positionals.empty())
      throw UsageError{"unexpected argument '" + args.positionals.front() + "'"};
    MaterialPointConfig config = config_of(args);
    const std::string mineral = args.value("--mineral").value_or("feldspar");
    const std::string out_file = args.value("--out").value_or("");
    const std::string table_file = args.value("--table").value_or("");
    const std::string scenario_file = args.value("--scenario").value_or("");
    std::vector<Override> overrides;
    for (const std::string& o : args.values("--set")) overrides.push_back(parse_override(o));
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
      throw UsageError{"--mineral " + mineral + ": not a mineral of the table"};
    config.mineral = *found;
    config.crack = scenario.simulation.solver.crack;
    if (!table_file.empty()) {
      std::ifstream in(table_file);
      if (!in) throw UsageError{"--table " + table_file + ": cannot read the file"};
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
  } catch (const UsageError& p) {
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
