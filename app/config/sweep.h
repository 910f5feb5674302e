// Sweep files: one base scenario and lists of values whose product (or zip) gives the runs
// of a study, e.g. every default strain rate times three seeds.
//
//   schema_version = 1
//   [sweep]
//   name = "brazilian_rates"             # default: the file name without .toml
//   base = "../brazilian.toml"           # required; relative to this file
//   mode = "product"                     # or "zip" (all lists of equal length)
//   run_name = "brazilian_{loading.strain_rate}"   # {key}: the run's value in the key's
//                                        # unit without the unit; {index}: 1, 2, ...
//   [set]                                # overrides applied to every run
//   output.fields = ["damage"]
//   [vary]                               # one array of values per key
//   loading.strain_rate = ["1 /s", "10 /s", "50 /s", "100 /s", "200 /s"]
//
// `set` and `vary` keys and values go through the scenario table (same checks, same
// messages); each run is validated as a whole scenario.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/config/scenario.h"

namespace rockfrac::app {

struct SweepAxis {
  std::string key;
  std::vector<ParamValue> values;
};

struct SweepRun {
  std::string name;         // unique within the sweep; also its scenario.name
  LoadedScenario scenario;  // the run's resolved, validated configuration
  std::vector<std::pair<std::string, std::string>> varied;  // key, plain value of this run
};

struct SweepPlan {
  std::string name;
  std::filesystem::path file;
  std::filesystem::path base;  // the base scenario, resolved relative to the sweep file
  bool zip = false;            // false: cartesian product, first axis slowest
  std::vector<SweepAxis> axes;
  std::vector<SweepRun> runs;
};

// Load and validate a sweep; `overrides` (--set) apply to every run, after the sweep's
// own values. Throws ConfigError.
SweepPlan load_sweep(const std::filesystem::path& file,
                     const std::vector<Override>& overrides = {});

// Whether a TOML file is a sweep (has a [sweep] table). False for unreadable or invalid
// files, so that the scenario loader reports what is wrong with them.
bool is_sweep_file(const std::filesystem::path& file);

// One line per run: its name and varied values.
std::string sweep_summary(const SweepPlan& plan);

}  // namespace rockfrac::app
