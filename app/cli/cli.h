// The rockfrac command line: subcommands, their options and --help (the requests they
// produce and the exit codes are in app/cli/requests.h).
//
// The CLI parses arguments and loads and validates every input; the work itself (the game
// loop of `run`, specimen generation, sweeps, benchmarks, image diffs, the material-point
// driver) is reached through CommandHooks, which main.cpp fills in. A command whose hook is
// empty reports that it is not available in this build and exits with
// exit_not_available, after all its arguments and inputs were checked.
#pragma once

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

#include "app/cli/requests.h"

namespace rockfrac::app {

// What the commands do once their inputs are valid. Each returns an exit code.
struct CommandHooks {
  std::function<int(const RunRequest&)> run;            // the game loop (lead)
  std::function<int(const SpecimenRequest&)> specimen;  // specimen generation and images
  std::function<int(const SweepRequest&)> sweep;
  std::function<int(const CalibrateRequest&)> calibrate;  // app/study/calibration.h
  std::function<int(const BenchRequest&)> bench;
  std::function<int(const ReportRequest&)> report;  // app/study/report.h
  // Commands that parse their own arguments: argv[0] is the command name ("diff").
  std::function<int(int, char**)> diff;            // rockfrac::app::diff_command (app/cli/diff_command.h)
  std::function<int(int, char**)> material_point;  // the damage model's material-point driver
};

// Run the command line. Messages go to `out` (results, --help) and `err` (errors).
int run_cli(int argc, char** argv, const CommandHooks& hooks, std::ostream& out, std::ostream& err);

// Parses "[HOST:]PORT" (PORT 0 to 65535); nullopt when it is not of that form.
std::optional<ServeAddress> parse_serve_address(const std::string& text);

}  // namespace rockfrac::app
