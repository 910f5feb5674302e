// Scenario files: load a TOML scenario (with its includes and --set overrides) into a
// validated ScenarioConfig, write the resolved configuration back as TOML, and diff two
// configurations key by key for hot reload.
//
// File format (docs/scenarios.md has every key):
//   schema_version = 1                       # required in every file
//   include = ["base/brazilian_disc.toml"]   # optional: files applied first, in order,
//                                            # paths relative to this file; cycles are errors
//   [loading]
//   strain_rate = "10 /s"                    # quantities as "<number> <unit>" or plain SI
//
// Every key is checked against the table of app/config/config_schema.h. Errors are collected
// (all of them, not only the first) and thrown as one ConfigError; each names the file,
// line and column, the key, the value and what is allowed.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "app/config/config_schema.h"
#include "app/config/scenario_config.h"
#include "app/config/toml_document.h"

namespace rockfrac::app {

struct Diagnostic {
  std::string file;                // file as named by the user, or "--set <argument>"
  SourcePosition position;         // 0 = no line
  std::string key;                 // the key concerned ("" for file-level errors)
  std::string message;             // self-contained: names the key and value
  std::vector<std::string> notes;  // e.g. "included from scenarios/brazilian.toml:2:11"

  // "file:line:column: error: message" and one "  note: ..." line per note.
  std::string format() const;
};

class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// One `--set key=value` argument. The value is TOML ("0.5", "true", "\"50 /s\"",
// "[\"damage\"]"); text that is not TOML is taken as a string, so `--set
// loading.strain_rate='50 /s'` and `--set output.fields=damage,sxx` work from a shell.
struct Override {
  std::string argument;  // as given, for messages
  std::string key;
  std::string value;
};
// Throws ConfigError when `argument` is not key=value.
Override parse_override(std::string_view argument);

// Where a key's value came from.
struct ValueOrigin {
  std::string file;  // file name as given, or "--set <argument>"
  SourcePosition position;
};

struct LoadedScenario {
  ScenarioConfig config;
  std::map<std::string, ValueOrigin> origins;  // every key set by a file or an override
  std::vector<std::filesystem::path> files;    // every file read, the scenario first: what a
                                               // hot-reload watcher has to watch
};

// Load, resolve includes, apply overrides, validate. Throws ConfigError.
LoadedScenario load_scenario(const std::filesystem::path& file,
                             const std::vector<Override>& overrides = {});

// The same for a scenario held in memory (a checkpoint's configuration, a test's text).
// `label` names it in messages, gives the default scenario.name (its stem) and the folder
// includes are relative to. No file is recorded in LoadedScenario::files.
LoadedScenario load_scenario_text(std::string_view text, const std::string& label,
                                  const std::vector<Override>& overrides = {});

// Apply one override to a resolved scenario (records its origin). A bad key or value
// appends a diagnostic to `errors` and leaves the configuration as it was.
void apply_override(LoadedScenario& scenario, const Override& override_,
                    std::vector<Diagnostic>& errors);

// Building blocks shared with the sweep loader.
// Read and parse a TOML file; on failure append a diagnostic and return nullopt.
std::optional<std::vector<TomlEntry>> read_toml_file(const std::filesystem::path& file,
                                                     const std::string& label,
                                                     const std::vector<std::string>& notes,
                                                     std::vector<Diagnostic>& errors);
// Append a diagnostic unless `entries` hold schema_version = scenario_schema_version.
void check_schema_version(const std::vector<TomlEntry>& entries, const std::string& label,
                          const std::vector<std::string>& notes, std::vector<Diagnostic>& errors);
// The parent and the last part of a dotted key: "loading.strain_rate" -> "loading" and
// "strain_rate"; "" and the key itself for a key without a dot.
std::string parent_of(std::string_view key);
std::string leaf_of(std::string_view key);

// True when `key` names a table of scenario keys ("loading", "minerals.quartz"), which a
// file may leave empty (`[loading]` with no keys, `loading = {}`).
bool is_section_name(std::string_view key);
// "file:line:column" (or just "file" without a line).
std::string source_location(const std::string& file, SourcePosition position);

// Diagnostics of check_constraints(), each placed where its first key was set (or in
// `fallback_file` when every key involved has its default).
std::vector<Diagnostic> constraint_diagnostics(const ScenarioConfig& config,
                                               const std::map<std::string, ValueOrigin>& origins,
                                               const std::string& fallback_file);
// The same for any list of violations (the memory check of app/sys/resources.h).
std::vector<Diagnostic> violation_diagnostics(const std::vector<ConstraintViolation>& violations,
                                              const std::map<std::string, ValueOrigin>& origins,
                                              const std::string& fallback_file);

// Convert one TOML value to the type of `param` and check it. On failure `error` holds the
// whole message ("key = value: reason") and `position` where it points.
struct ConvertedValue {
  ParamValue value;
  std::string error;
  SourcePosition position;
};
ConvertedValue convert_value(const Param& param, const TomlValue& value);

// "unknown key 'x'; did you mean 'y'?" (or the list of sections when nothing is close).
std::string unknown_key_message(std::string_view key);

// The value as it was written in TOML, for messages: "\"0.4 GPa\"", "-1", "[1, 2]".
std::string toml_value_text(const TomlValue& value);

// The fully resolved configuration as a TOML scenario that loads back to an identical
// ScenarioConfig. `header` lines are written as comments at the top.
std::string dump_config(const ScenarioConfig& config, const std::vector<std::string>& header = {});

// Key-by-key difference of two configurations, in table order.
struct ConfigChange {
  std::string key;
  std::string before;  // plain text, e.g. "10 /s"
  std::string after;
  Reload reload;
};
struct ConfigDiff {
  std::vector<ConfigChange> changes;
  bool empty() const { return changes.empty(); }
  // True when any changed key is a restart key: the run must be built again.
  bool needs_restart() const;
  std::vector<ConfigChange> live_changes() const;
  std::vector<ConfigChange> restart_changes() const;
};
ConfigDiff diff_configs(const ScenarioConfig& before, const ScenarioConfig& after);

}  // namespace rockfrac::app
