#include "app/cli/cli.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <ostream>

#include "app/config/calibration_targets.h"
#include "app/config/memory_estimate.h"
#include "app/config/scenario_summary.h"
#include "app/sys/resources.h"
#include "app/cli/options.h"

#ifndef ROCKFRAC_VERSION
#define ROCKFRAC_VERSION "unknown"
#endif

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace {

using Args = ParsedArgs;  // app/cli/options.h

struct Context {
  const CommandHooks& hooks;
  std::ostream& out;
  std::ostream& err;
};

struct Command {
  std::string name;
  std::string operands;  // usage of the positional arguments, e.g. "SCENARIO"
  std::string summary;
  std::vector<OptionSpec> options;
  int (*handler)(const Command&, const Args&, Context&) = nullptr;
  bool passthrough = false;  // parses its own arguments (diff, material-point)
};

const OptionSpec set_option{"--set", "KEY=VALUE",
                            "override a scenario key (repeatable); see docs/scenarios.md"};
const OptionSpec help_option{"--help", "", "show this help"};

void print_help(const Command& c, std::ostream& out) {
  print_command_help(out, c.name, c.operands, c.summary, c.options);
}

// Splits argv into operands and options of `c` (app/cli/options.h).
Args parse_args(const Command& c, const std::vector<std::string>& argv) {
  return parse_options(c.options, argv, nearest_name);
}

const std::string& single_operand(const Command& c, const Args& args) {
  if (args.positionals.size() != 1)
    throw UsageError{
        "expected one " + c.operands + ", got " + std::to_string(args.positionals.size()) +
        (args.positionals.empty() ? "" : " (" + join(args.positionals, " ") + ")")};
  return args.positionals.front();
}

std::vector<Override> overrides_of(const Args& args) {
  std::vector<Override> overrides;
  for (const std::string& s : args.values("--set")) overrides.push_back(parse_override(s));
  return overrides;
}

const OptionSpec serve_option{"--serve", "[HOST:]PORT",
                              "live web view on http://HOST:PORT/ (HOST default 127.0.0.1; "
                              "PORT 0: any free port)"};

std::optional<ServeAddress> serve_address_of(const Args& args) {
  const auto text = args.value("--serve");
  if (!text) return std::nullopt;
  const auto address = parse_serve_address(*text);
  if (!address)
    throw UsageError{"--serve " + *text +
                     ": expected [HOST:]PORT with PORT from 0 to 65535, e.g. 8080 or "
                     "0.0.0.0:8080"};
  return address;
}

// --out DIR, or runs/<name>; DIR must not be an existing file.
fs::path out_dir(const Args& args, const std::string& name) {
  const fs::path dir =
      args.value("--out") ? fs::path(*args.value("--out")) : fs::path("runs") / name;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw UsageError{"--out " + dir.string() + " exists and is not a folder"};
  return dir;
}

int not_wired(const Context& ctx, const std::string& command, const std::string& what) {
  ctx.err << "rockfrac " << command << ": " << what
          << "; this command is not wired into this build yet (exit code " << exit_not_available
          << ")\n";
  return exit_not_available;
}

// Passes a validated request to its hook, or says what is missing when it is not wired.
template <class Request>
int hand_over(const std::function<int(const Request&)>& hook, const Request& request,
              const Context& ctx, const std::string& command, const std::string& what) {
  if (!hook) return not_wired(ctx, command, what);
  return hook(request);
}

// load_scenario, then the memory the run would need against what this machine has
// (app/resources.h): a run too large for it is a configuration error before any allocation.
LoadedScenario load_within_memory(const fs::path& file, const std::vector<Override>& overrides) {
  LoadedScenario scenario = load_scenario(file, overrides);
  require_available_memory(scenario);
  return scenario;
}

int run_command(const Command& c, const Args& args, Context& ctx) {
  RunRequest request;
  request.scenario_file = single_operand(c, args);
  request.overrides = overrides_of(args);
  request.scenario = load_scenario(request.scenario_file, request.overrides);
  if (!args.has("--dump-config")) require_available_memory(request.scenario);
  if (args.has("--dump-config")) {
    std::vector<std::string> header = {version_text() + ": resolved configuration of " +
                                       request.scenario_file.string()};
    for (const Override& o : request.overrides) header.push_back("--set " + o.argument);
    ctx.out << dump_config(request.scenario.config, header);
    return exit_ok;
  }
  if (args.has("--resume")) {
    if (args.has("--out")) throw UsageError{"--resume DIR writes into DIR; do not give --out too"};
    const fs::path dir = *args.value("--resume");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
      throw UsageError{"--resume " + dir.string() + ": no such run folder"};
    request.resume_dir = dir;
    request.out_dir = dir;
  } else {
    request.out_dir = out_dir(args, request.scenario.config.scenario.name);
  }
  request.watch = args.has("--watch");
  request.render = !args.has("--no-render");
  request.serve = serve_address_of(args);
  return hand_over(ctx.hooks.run, request, ctx, c.name,
                   "scenario '" + request.scenario.config.scenario.name + "' (" +
                       request.scenario_file.string() + ") is valid, output would go to " +
                       request.out_dir.string() + ", but the game loop is missing");
}

int specimen_command(const Command& c, const Args& args, Context& ctx) {
  SpecimenRequest request;
  request.scenario = load_within_memory(single_operand(c, args), overrides_of(args));
  request.out_dir = out_dir(args, request.scenario.config.scenario.name);
  return hand_over(ctx.hooks.specimen, request, ctx, c.name,
                   "scenario '" + request.scenario.config.scenario.name +
                       "' is valid, but specimen output is missing");
}

int sweep_command(const Command& c, const Args& args, Context& ctx) {
  SweepRequest request;
  request.plan = load_sweep(single_operand(c, args), overrides_of(args));
  request.jobs = static_cast<int>(positive_integer_option(args, "--jobs", 1));
  request.out_dir = out_dir(args, request.plan.name);
  request.serve = serve_address_of(args);
  if (args.has("--list")) {
    ctx.out << sweep_summary(request.plan);
    return exit_ok;
  }
  return hand_over(ctx.hooks.sweep, request, ctx, c.name,
                   "sweep '" + request.plan.name + "' with " +
                       std::to_string(request.plan.runs.size()) +
                       " runs is valid, but the sweep runner is missing");
}

int calibrate_command(const Command& c, const Args& args, Context& ctx) {
  CalibrateRequest request;
  request.plan = load_calibration(single_operand(c, args));
  request.jobs = static_cast<int>(positive_integer_option(args, "--jobs", request.jobs));
  request.out_dir = out_dir(args, "calibrate_" + request.plan.name);
  return hand_over(ctx.hooks.calibrate, request, ctx, c.name,
                   "target file '" + request.plan.name + "' with " +
                       std::to_string(request.plan.levers.size()) +
                       " parameters is valid, but the calibration runner is missing");
}

int bench_command(const Command& c, const Args& args, Context& ctx) {
  BenchRequest request;
  request.scenario = load_within_memory(single_operand(c, args), overrides_of(args));
  request.steps = positive_integer_option(args, "--steps", request.steps);
  return hand_over(ctx.hooks.bench, request, ctx, c.name,
                   "scenario '" + request.scenario.config.scenario.name +
                       "' is valid, but the benchmark driver is missing");
}

int report_command(const Command& c, const Args& args, Context& ctx) {
  ReportRequest request;
  request.runs_dir = single_operand(c, args);
  if (!fs::is_directory(request.runs_dir))
    throw UsageError{request.runs_dir.string() + ": no such folder (give the folder of the runs, "
                     "e.g. runs/reproduction)"};
  request.out_dir = args.value("--out") ? fs::path(*args.value("--out")) : request.runs_dir / "report";
  request.experiments_csv = args.value("--experiments")
                                ? fs::path(*args.value("--experiments"))
                                : fs::path("data/experiments/granite_dynamic_tensile.csv");
  if (args.value("--experiments") && !fs::is_regular_file(request.experiments_csv))
    throw UsageError{"--experiments " + request.experiments_csv.string() + ": no such file"};
  if (!fs::is_regular_file(request.experiments_csv)) request.experiments_csv.clear();
  return hand_over(ctx.hooks.report, request, ctx, c.name,
                   "the runs in " + request.runs_dir.string() + " are there, but the report "
                   "writer is missing");
}

int check_command(const Command& c, const Args& args, Context& ctx) {
  const std::string& file = single_operand(c, args);
  if (is_calibration_file(file)) {
    if (!overrides_of(args).empty())
      throw UsageError{"check: a target file takes its scenario keys from its [set], not --set"};
    ctx.out << calibration_summary(load_calibration(file));
  } else if (is_sweep_file(file)) {
    const SweepPlan plan = load_sweep(file, overrides_of(args));
    ctx.out << sweep_summary(plan);
    for (const SweepRun& run : plan.runs) require_available_memory(run.scenario);
  } else {
    const LoadedScenario scenario = load_scenario(file, overrides_of(args));
    ctx.out << scenario_summary(scenario);
    require_available_memory(scenario);
  }
  ctx.out << file << ": valid\n";
  return exit_ok;
}

int schema_command(const Command&, const Args& args, Context& ctx) {
  if (args.has("--markdown")) {
    ctx.out << schema_markdown();
    return exit_ok;
  }
  const ScenarioConfig defaults;
  for (const Param& p : schema())
    ctx.out << p.key << " = " << format_plain_value(p, p.get(defaults)) << "  ("
            << reload_name(p.reload) << ", " << p.provenance << ") " << describe_allowed(p) << "\n";
  return exit_ok;
}

int passthrough_command(const std::function<int(int, char**)>& hook, const Command& c,
                        const std::vector<std::string>& argv, char** raw_argv, Context& ctx) {
  if (hook) return hook(static_cast<int>(argv.size()) + 1, raw_argv);
  if (argv.size() == 1 && argv[0] == "--help") {
    print_help(c, ctx.out);
    return exit_ok;
  }
  return not_wired(ctx, c.name, c.summary.substr(0, c.summary.find('.')));
}

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"run",
       "SCENARIO",
       "Run a scenario: the game loop steps the solver and writes frames, curves and a summary.",
       {{"--out", "DIR", "output folder (default runs/<scenario.name>)"},
        set_option,
        {"--watch", "", "hot-reload the scenario files while running"},
        {"--no-render", "", "no frames (curves and summary only)"},
        serve_option,
        {"--resume", "DIR", "continue the checkpointed run in DIR"},
        {"--dump-config", "", "print the resolved configuration as TOML and exit"},
        help_option},
       run_command},
      {"specimen",
       "SCENARIO",
       "Build the specimen of a scenario (grains, minerals, Weibull strengths) and write its "
       "images and statistics.",
       {{"--out", "DIR", "output folder (default runs/<scenario.name>)"}, set_option, help_option},
       specimen_command},
      {"sweep",
       "SWEEP",
       "Run every run of a sweep file (a base scenario times lists of values).",
       {{"--out", "DIR", "output folder (default runs/<sweep name>)"},
        {"--jobs", "N", "runs at the same time (default 1)"},
        {"--list", "", "print the runs and exit"},
        serve_option,
        set_option,
        help_option},
       sweep_command},
      {"calibrate",
       "TARGETS",
       "Fit the minerals' strengths, stiffness and G_f (common factors, so the minerals' order "
       "and mix stay) and the shear tension factor to the UCS, BTS and E of a target file "
       "(e.g. scenarios/targets/lac_du_bonnet.toml), iteration by iteration; resumable.",
       {{"--out", "DIR", "output folder (default runs/calibrate_<name>)"},
        {"--jobs", "N", "runs at the same time (default 2: the two tests side by side)"},
        help_option},
       calibrate_command},
      {"diff",
       "A B ...",
       "Compare frames or runs image by image (provided by the renderer).",
       {},
       nullptr,
       true},
      {"material-point",
       "...",
       "Drive one material point of a constitutive model along a strain path (provided by the "
       "material models).",
       {},
       nullptr,
       true},
      {"bench",
       "SCENARIO",
       "Time the solver on a scenario.",
       {{"--steps", "N", "leap-frog steps to time (default 200)"}, set_option, help_option},
       bench_command},
      {"report",
       "DIR",
       "Figures and tables of the paper (force and stress curves, fracture sequences, failure "
       "patterns, DIF, Table 4) from the runs below DIR.",
       {{"--out", "DIR", "output folder (default DIR/report)"},
        {"--experiments", "CSV",
         "experimental DIF points (default data/experiments/granite_dynamic_tensile.csv)"},
        help_option},
       report_command},
      {"check",
       "SCENARIO",
       "Validate a scenario or sweep file and print what it resolves to; runs nothing.",
       {set_option, help_option},
       check_command},
      {"schema",
       "",
       "Print every scenario key with its default, allowed values, live/restart class and "
       "provenance.",
       {{"--markdown", "", "print docs/scenarios.md"}, help_option},
       schema_command},
  };
  return list;
}

void print_usage(std::ostream& out) {
  out << "usage: rockfrac COMMAND [options]    (rockfrac COMMAND --help for its options)\n\n"
      << "commands:\n";
  for (const Command& c : commands()) {
    std::string head = c.name;
    head.resize(16, ' ');
    out << "  " << head << c.summary << "\n";
  }
  out << "\nexit codes: " << exit_ok << " ok, " << exit_run_failed << " run failed, " << exit_usage
      << " usage or configuration error, " << exit_not_available
      << " command not available in this build, " << exit_interrupted
      << " interrupted (continue with rockfrac run SCENARIO --resume DIR)\n"
      << "docs/usage.md describes every command and output file.\n";
}

int dispatch(const Command& c, const std::vector<std::string>& rest, char** raw_argv,
             Context& ctx) {
  if (c.passthrough)
    return passthrough_command(c.name == "diff" ? ctx.hooks.diff : ctx.hooks.material_point, c,
                               rest, raw_argv, ctx);
  try {
    const Args args = parse_args(c, rest);
    if (args.has("--help")) {
      print_help(c, ctx.out);
      return exit_ok;
    }
    return c.handler(c, args, ctx);
  } catch (const UsageError& e) {
    ctx.err << "rockfrac " << c.name << ": " << e.message << " (see rockfrac " << c.name
            << " --help)\n";
    return exit_usage;
  } catch (const ConfigError& e) {
    for (const Diagnostic& d : e.diagnostics()) ctx.err << d.format() << "\n";
    return exit_usage;
  }
}

}  // namespace

std::string version_text() {
  return std::string("rockfrac ") + ROCKFRAC_VERSION + " (scenario schema_version " +
         std::to_string(scenario_schema_version) + ")";
}

std::optional<ServeAddress> parse_serve_address(const std::string& text) {
  ServeAddress address;
  const auto colon = text.rfind(':');
  const std::string port = colon == std::string::npos ? text : text.substr(colon + 1);
  if (colon != std::string::npos) address.host = text.substr(0, colon);
  int value = -1;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value < 0 ||
      value > 65535 || address.host.empty())
    return std::nullopt;
  address.port = value;
  return address;
}

int run_cli(int argc, char** argv, const CommandHooks& hooks, std::ostream& out,
            std::ostream& err) {
  Context ctx{hooks, out, err};
  std::vector<std::string> args(argv + std::min(argc, 1), argv + argc);
  if (args.empty()) {
    print_usage(err);
    return exit_usage;
  }
  const std::string& first = args.front();
  if (first == "--help" || first == "-h" || first == "help") {
    if (first == "help" && args.size() > 1) {
      for (const Command& c : commands())
        if (c.name == args[1]) {
          print_help(c, out);
          return exit_ok;
        }
    } else {
      print_usage(out);
      return exit_ok;
    }
  }
  if (first == "--version") {
    out << version_text() << "\n";
    return exit_ok;
  }
  const std::string& name = first == "help" ? args[1] : first;
  for (const Command& c : commands())
    if (c.name == name) {
      try {
        return dispatch(c, std::vector<std::string>(args.begin() + 1, args.end()), argv + 1, ctx);
      } catch (const std::exception& e) {
        err << "rockfrac " << c.name << ": error: " << e.what() << "\n";
        return exit_run_failed;
      }
    }
  std::vector<std::string> names;
  for (const Command& c : commands()) names.push_back(c.name);
  err << "rockfrac: unknown command '" << name << "'";
  if (const auto near = nearest_name(name, names)) err << "; did you mean '" << *near << "'?";
  err << " (rockfrac --help lists the commands)\n";
  return exit_usage;
}

}  // namespace rockfrac::app
