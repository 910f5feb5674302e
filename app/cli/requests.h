// What the command line hands to the other rooms of app/: one request struct per command
// whose work lives outside app/cli/, the exit codes, and the version text.
//
// This is the only header of app/cli/ that other rooms may include (docs/architecture.md):
// app/run/, app/study/ and app/live/ take a request and return an exit code, and never see
// the parser (app/cli/cli.h) itself.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/config/calibration_targets.h"
#include "app/config/scenario.h"
#include "app/config/sweep.h"

namespace rockfrac::app {

// Exit codes of rockfrac.
inline constexpr int exit_ok = 0;
inline constexpr int exit_run_failed = 1;     // a run, sweep or benchmark failed
inline constexpr int exit_usage = 2;          // bad arguments or invalid configuration
inline constexpr int exit_not_available = 3;  // the command is not wired into this build
inline constexpr int exit_interrupted = 130;  // stopped by SIGINT/SIGTERM (128 + SIGINT)

// --serve [HOST:]PORT: where the live web view listens (app/live/live_server.h).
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

// `rockfrac calibrate TARGETS ...`
struct CalibrateRequest {
  CalibrationPlan plan;
  std::filesystem::path out_dir;  // --out, default runs/calibrate_<plan name>
  int jobs = 2;                   // --jobs: the two tests of an iteration side by side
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

// "rockfrac 0.1.0 (scenario schema_version 1)"
std::string version_text();

}  // namespace rockfrac::app
