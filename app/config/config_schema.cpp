// The checks and texts over the parameter table of scenario files (config_schema.h); the table
// itself is app/config/schema_table.cpp.
#include "app/config/config_schema.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <utility>

#include "app/config/schema_table.h"
#include "app/config/toml_document.h"
#include "engine/limits.h"

namespace rockfrac::app {

namespace {
std::string format_bound(const Param& p, double v) {
  if (p.type == ParamType::integer) return std::to_string(static_cast<std::int64_t>(v));
  return format_quantity(v, p.unit);
}

std::string interval_text(const Param& p) {
  const Interval& r = p.range;
  if (!r.min && !r.max) return "";
  std::string s;
  if (r.min) s += format_bound(p, *r.min) + (r.min_open ? " < " : " <= ");
  s += "value";
  if (r.max) s += (r.max_open ? " < " : " <= ") + format_bound(p, *r.max);
  return s;
}

bool inside(const Interval& r, double v) {
  if (r.min && (r.min_open ? !(v > *r.min) : !(v >= *r.min))) return false;
  if (r.max && (r.max_open ? !(v < *r.max) : !(v <= *r.max))) return false;
  return true;
}

std::string choice_error(const Param& p, const std::string& value) {
  std::string message = "'" + value + "' is not one of " + join_text(p.choices, ", ");
  if (const auto near = nearest_name(value, p.choices))
    message += "; did you mean '" + *near + "'?";
  return message;
}

}  // namespace

std::string join_text(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : separator) + s;
  return out;
}

std::string_view reload_name(Reload r) { return r == Reload::live ? "live" : "restart"; }

const std::vector<Param>& schema() {
  static const std::vector<Param> table = build_schema();
  return table;
}

const Param* find_param(std::string_view key) {
  for (const Param& p : schema())
    if (p.key == key) return &p;
  return nullptr;
}

std::vector<std::string> all_key_names() {
  std::vector<std::string> names = {"schema_version", "include"};
  for (const Param& p : schema()) names.push_back(p.key);
  return names;
}

std::string check_value(const Param& p, const ParamValue& value) {
  switch (p.type) {
    case ParamType::real: {
      const double v = std::get<double>(value);
      if (!std::isfinite(v)) return "must be a finite number";
      if (!inside(p.range, v)) return "out of range; allowed " + interval_text(p);
      return "";
    }
    case ParamType::integer: {
      const auto v = std::get<std::int64_t>(value);
      if (!inside(p.range, static_cast<double>(v)))
        return "out of range; allowed " + interval_text(p);
      if (v % p.multiple_of != 0)
        return p.multiple_of == 2 ? "must be an even number"
                                  : "must be a multiple of " + std::to_string(p.multiple_of);
      return "";
    }
    case ParamType::boolean:
      return "";
    case ParamType::choice: {
      const auto& v = std::get<std::string>(value);
      if (std::find(p.choices.begin(), p.choices.end(), v) == p.choices.end())
        return choice_error(p, v);
      return "";
    }
    case ParamType::text: {
      const auto& text = std::get<std::string>(value);
      if (std::string problem = check_toml_text(text); !problem.empty()) return problem;
      return p.check_text ? p.check_text(text) : "";
    }
    case ParamType::choice_list: {
      const auto& items = std::get<std::vector<std::string>>(value);
      if (items.empty()) return "must list at least one of " + join_text(p.choices, ", ");
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (std::find(p.choices.begin(), p.choices.end(), items[i]) == p.choices.end())
          return choice_error(p, items[i]);
        if (std::find(items.begin(), items.begin() + static_cast<long>(i), items[i]) !=
            items.begin() + static_cast<long>(i))
          return "'" + items[i] + "' is listed twice";
      }
      return "";
    }
  }
  return "";
}

std::string describe_allowed(const Param& p) {
  switch (p.type) {
    case ParamType::real: {
      std::string s = p.unit.empty() ? std::string("a number")
                                     : dimension_name(p.dimension) + " (units " +
                                           dimension_units(p.dimension) +
                                           "; a plain number is in " + si_unit(p.dimension) + ")";
      const std::string range = interval_text(p);
      return range.empty() ? s : s + ", " + range;
    }
    case ParamType::integer: {
      std::string s = p.multiple_of == 2 ? "an even integer" : "an integer";
      const std::string range = interval_text(p);
      return range.empty() ? s : s + ", " + range;
    }
    case ParamType::boolean:
      return "true or false";
    case ParamType::choice:
      return "one of " + join_text(p.choices, ", ");
    case ParamType::text:
      return "a string";
    case ParamType::choice_list:
      return "an array of distinct names from " + join_text(p.choices, ", ");
  }
  return "";
}

std::string describe_range(const Param& p) {
  switch (p.type) {
    case ParamType::real:
    case ParamType::integer: {
      std::string range = interval_text(p);
      if (range.empty()) range = "any";
      return p.multiple_of == 2 ? "even, " + range : range;
    }
    case ParamType::boolean:
      return "true, false";
    case ParamType::choice:
      return join_text(p.choices, ", ");
    case ParamType::text:
      return "text";
    case ParamType::choice_list:
      return "list of " + join_text(p.choices, ", ");
  }
  return "";
}

std::string format_toml_value(const Param& p, const ParamValue& value) {
  switch (p.type) {
    case ParamType::real: {
      const double v = std::get<double>(value);
      if (!p.unit.empty()) return toml_quote(format_quantity(v, p.unit));
      std::string s = format_number(v);
      if (s.find_first_of(".e") == std::string::npos) s += ".0";
      return s;
    }
    case ParamType::integer:
      return std::to_string(std::get<std::int64_t>(value));
    case ParamType::boolean:
      return std::get<bool>(value) ? "true" : "false";
    case ParamType::choice:
    case ParamType::text:
      return toml_quote(std::get<std::string>(value));
    case ParamType::choice_list: {
      std::vector<std::string> quoted;
      for (const std::string& s : std::get<std::vector<std::string>>(value))
        quoted.push_back(toml_quote(s));
      return std::string("[").append(join_text(quoted, ", ")).append("]");
    }
  }
  return "";
}

std::string format_plain_value(const Param& p, const ParamValue& value) {
  switch (p.type) {
    case ParamType::real:
      return format_quantity(std::get<double>(value), p.unit);
    case ParamType::choice:
    case ParamType::text:
      return std::get<std::string>(value);
    case ParamType::choice_list:
      return join_text(std::get<std::vector<std::string>>(value), ", ");
    default:
      return format_toml_value(p, value);
  }
}

std::string format_bare_value(const Param& p, const ParamValue& value) {
  if (p.type == ParamType::real) return format_number_in(std::get<double>(value), p.unit);
  if (p.type == ParamType::choice_list)
    return join_text(std::get<std::vector<std::string>>(value), "-");
  return format_plain_value(p, value);
}

std::optional<std::string> nearest_name(std::string_view name,
                                        const std::vector<std::string>& candidates) {
  // Optimal string alignment distance: insertions, deletions, substitutions and adjacent
  // transpositions each cost 1.
  auto distance = [](std::string_view a, std::string_view b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
      for (std::size_t j = 1; j <= m; ++j) {
        const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
          d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    return d[n][m];
  };
  // Up to one edit per five characters (at least 1, at most 3) reads as a misspelling.
  const std::size_t allowed = std::clamp<std::size_t>(name.size() / 5, 1, 3);
  std::optional<std::string> best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = distance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace rockfrac::app
