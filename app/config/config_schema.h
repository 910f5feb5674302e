// The one parameter table of rockfrac scenarios. Each row is a dotted TOML key with its
// type, unit, allowed values, live/restart class, provenance tag and a one-line doc, plus
// accessors into ScenarioConfig. Parsing, validation, --set, --dump-config, the config diff
// of hot reload and docs/scenarios.md are all driven by this table (style-anchors R7).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "app/config/scenario_config.h"
#include "app/config/units.h"

namespace rockfrac::app {

// Version of the scenario file format; every file states it as `schema_version = 1`.
inline constexpr int scenario_schema_version = 1;

// What a change to a key needs while a run is going on (hot reload):
//   live    : applied between two steps of the running model (what is drawn, frame
//             interval, platen speed, viscosity and smoothing coefficients, stop criteria);
//   restart : the specimen, resolution or material changes, so the run starts again.
enum class Reload { live, restart };
std::string_view reload_name(Reload r);  // "live", "restart"

enum class ParamType {
  real,  // a number, with a unit when `unit` is not empty
  integer,
  boolean,
  choice,       // one string of `choices`
  text,         // free string (checked by Param::check)
  choice_list,  // array of distinct strings from `choices`, at least one
};

using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<std::string>>;

// Allowed interval of a real or integer key, in SI; open ends exclude the bound.
struct Interval {
  std::optional<double> min;
  std::optional<double> max;
  bool min_open = false;
  bool max_open = false;
};

struct Param {
  std::string key;  // dotted TOML path, e.g. "solver.av_alpha"
  ParamType type = ParamType::real;
  std::string unit;              // real: unit used to write the value ("mm", "GPa", ""), SI-scaled
  Dimension dimension;           // real: the dimension of `unit`
  Interval range;                // real, integer
  std::int64_t multiple_of = 1;  // integer: the value must be a multiple of this
  std::vector<std::string> choices;  // choice, choice_list
  Reload reload = Reload::restart;
  std::string provenance;  // [P], [D], [L:...], [DEFAULT] (docs/engine.md §0)
  std::string doc;         // one line
  std::function<ParamValue(const ScenarioConfig&)> get;
  std::function<void(ScenarioConfig&, const ParamValue&)> set;
  // Extra check of text values: empty when the value is fine, else what is wrong.
  std::function<std::string(const std::string&)> check_text;
};

// The table, in documentation and dump order. Built once, immutable.
const std::vector<Param>& schema();
const Param* find_param(std::string_view key);
// Every key of the table plus the file directives (schema_version, include).
std::vector<std::string> all_key_names();

// "" when `value` (of the param's type) is allowed, else the reason ("out of range: ...").
std::string check_value(const Param& p, const ParamValue& value);
// What a key accepts, for messages and docs: "a length, 0 < value <= 10 mm",
// "one of n1, disc, block, rectangle", "true or false".
std::string describe_allowed(const Param& p);

// The allowed values alone, for the docs table: "0 mm < value <= 10 mm", "n1, disc, ...",
// "even, 16 <= value <= 8192", "any" (no bounds).
std::string describe_range(const Param& p);

// The value as TOML (right-hand side, loads back to the same value: "\"0.4 mm\"", "0.3",
// "true", "[\"damage\", \"mineral\"]") and as plain text for messages and summaries
// ("0.4 mm", "0.3", "true", "damage, mineral").
std::string format_toml_value(const Param& p, const ParamValue& value);
std::string format_plain_value(const Param& p, const ParamValue& value);
// The value without its unit in the param's unit ("0.4" for 0.4 mm): sweep run names.
std::string format_bare_value(const Param& p, const ParamValue& value);

// A rule across keys that the per-key checks cannot see (e.g. a disc that does not fit
// the N1 lattice). `keys` are the keys involved; the first is where the error is shown.
struct ConstraintViolation {
  std::vector<std::string> keys;
  std::string message;
};
std::vector<ConstraintViolation> check_constraints(const ScenarioConfig& config);

// The nearest of `candidates` to `name` by edit distance (optimal string alignment), if
// it is close enough to be a likely misspelling.
std::optional<std::string> nearest_name(std::string_view name,
                                        const std::vector<std::string>& candidates);

// "a, b, c" from {"a", "b", "c"} with separator ", " (messages and docs).
std::string join_text(const std::vector<std::string>& items, const std::string& separator);

// docs/scenarios.md: the file format and every key (what `rockfrac schema --markdown` prints).
std::string schema_markdown();

}  // namespace rockfrac::app
