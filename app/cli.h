// The rockfrac command line: subcommands, their options and --help, exit codes.
//
// The CLI parses arguments and loads and validates every input; the work itself (the game
// loop of `run`, specimen generation, sweeps, benchmarks, image diffs, the material-point
// driver) is reached through CommandHooks, which main.cpp fills in. A command whose hook is
// empty reports that it is not available in this build and exits with
// exit_not_available, after all its arguments and inputs were checked.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario.h"
#include "app/sweep.h"

namespace rockfrac::app {

// Exit codes of rockfrac.
inline constexpr int exit_ok = 0;
inline constexpr int exit_run_failed = 1;     // a run, sweep or benchmark failed
inline constexpr int exit_usage = 2;          // bad arguments or invalid configuration
inline constexpr int exit_not_available = 3;  // the command is not wired into this build
inline constexpr int exit_interrupted = 130;  // stopped by SIGINT/SIGTERM (128 + SIGINT)

// --serve [HOST:]PORT: where the live web view listens (app/live_server.h).
struct ServeAddress {
  std::string host = "127.0.0.1";  // loopback unless a host is named
  int port = 0;                    // 0: any free port (the URL is printed and in live.json)
};

// `rockfrac run SCENARIO ...`
struct RunRequest {
  std::filesystem::path scenario_file;
  std::vector<Override> overrides;  // re-apply these on every hot reload
  LoadedScenario scenario;          // loaded and validated, overrides applied
  std::filesystem::path out_dir;    // --out, default runs/<scenario.name>; the --resume dir
  bool watch = false;               // --watch: hot-reload the scenario files
  bool render = true;               // false with --no-render
  std::optional<std::filesystem::path> resume_dir;  // --resume DIR: continue a checkpoint
  std::optional<ServeAddress> serve;                // --serve [HOST:]PORT: live web view
};

// `rockfrac specimen SCENARIO ...`
struct SpecimenRequest {
  LoadedScenario scenario;
  std::filesystem::path out_dir;  // --out, default runs/<scenario.name>
};

// `rockfrac sweep SWEEP ...`
struct SweepRequest {
  SweepPlan plan;
  std::filesystem::path out_dir;  // --out, default runs/<sweep name>; run r in out_dir/<name>
  int jobs = 1;                   // --jobs: runs at the same time
  std::optional<ServeAddress> serve;  // --serve [HOST:]PORT: a web table of the runs
};

// `rockfrac bench SCENARIO ...`
struct BenchRequest {
  LoadedScenario scenario;
  std::int64_t steps = 200;  // --steps: leap-frog steps to time
};

// `rockfrac report DIR ...`
struct ReportRequest {
  std::filesystem::path runs_dir;         // the runs (two levels below it at most)
  std::filesystem::path out_dir;          // --out, default DIR/report
  std::filesystem::path experiments_csv;  // --experiments, default
                                          // data/experiments/granite_dynamic_tensile.csv
};

// What the commands do once their inputs are valid. Each returns an exit code.
struct CommandHooks {
  std::function<int(const RunRequest&)> run;            // the game loop (lead)
  std::function<int(const SpecimenRequest&)> specimen;  // specimen generation and images
  std::function<int(const SweepRequest&)> sweep;
  std::function<int(const BenchRequest&)> bench;
  std::function<int(const ReportRequest&)> report;  // app/report.h
  // Commands that parse their own arguments: argv[0] is the command name ("diff").
  std::function<int(int, char**)> diff;            // rockfrac::render::diff_command
  std::function<int(int, char**)> material_point;  // the damage model's material-point driver
};

// Run the command line. Messages go to `out` (results, --help) and `err` (errors).
int run_cli(int argc, char** argv, const CommandHooks& hooks, std::ostream& out, std::ostream& err);

// "rockfrac 0.1.0 (scenario schema_version 1)"
std::string version_text();

// Parses "[HOST:]PORT" (PORT 0 to 65535); nullopt when it is not of that form.
std::optional<ServeAddress> parse_serve_address(const std::string& text);

}  // namespace rockfrac::app
