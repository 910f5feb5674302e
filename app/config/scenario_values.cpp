// What a TOML value means for a key of the schema (convert_value), the text of values, keys
// and whole configurations (toml_value_text, unknown_key_message, dump_config), and the
// difference of two configurations (diff_configs): app/config/scenario.h.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/config/scenario.h"

namespace rockfrac::app {

namespace {

std::size_t longest_key_length() {
  std::size_t longest = 0;
  for (const Param& p : schema()) longest = std::max(longest, p.key.size());
  return longest;
}

ConvertedValue convert_real(const Param& p, const TomlValue& v, ConvertedValue out) {
  switch (v.kind) {
    case TomlValue::Kind::integer:
      out.value = static_cast<double>(v.integer);
      return out;
    case TomlValue::Kind::floating:
      out.value = v.floating;
      return out;
    case TomlValue::Kind::string:
      try {
        out.value = parse_quantity_as(v.text, p.dimension);
      } catch (const UnitError& e) {
        out.error = e.message + "; " + p.key + " takes " + describe_allowed(p);
      }
      return out;
    default:
      out.error = "expected " + describe_allowed(p) + ", got " + toml_kind_name(v.kind);
      return out;
  }
}

ConvertedValue convert_list(const Param& p, const TomlValue& v, ConvertedValue out) {
  if (v.kind != TomlValue::Kind::array) {
    out.error = "expected " + describe_allowed(p) + ", got " + toml_kind_name(v.kind);
    return out;
  }
  std::vector<std::string> names;
  for (const TomlValue& item : v.items) {
    if (item.kind != TomlValue::Kind::string) {
      out.error = "every item must be a string (one of the names), got " +
                  toml_kind_name(item.kind) + " " + toml_value_text(item);
      out.position = item.position;
      return out;
    }
    names.push_back(item.text);
  }
  out.value = names;
  return out;
}

ConvertedValue convert_typed(const Param& p, const TomlValue& v) {
  ConvertedValue out;
  out.position = v.position;
  auto expect = [&](TomlValue::Kind kind) {
    if (v.kind != kind)
      out.error = "expected " + describe_allowed(p) + ", got " + toml_kind_name(v.kind);
    return v.kind == kind;
  };
  switch (p.type) {
    case ParamType::real:
      return convert_real(p, v, out);
    case ParamType::integer:
      if (expect(TomlValue::Kind::integer)) out.value = v.integer;
      return out;
    case ParamType::boolean:
      if (expect(TomlValue::Kind::boolean)) out.value = v.boolean;
      return out;
    case ParamType::choice:
    case ParamType::text:
      if (expect(TomlValue::Kind::string)) out.value = v.text;
      return out;
    case ParamType::choice_list:
      return convert_list(p, v, out);
  }
  return out;
}

}  // namespace

ConvertedValue convert_value(const Param& param, const TomlValue& value) {
  ConvertedValue out = convert_typed(param, value);
  if (out.error.empty()) {
    const std::string reason = check_value(param, out.value);
    if (!reason.empty()) out.error = reason;
  }
  if (!out.error.empty()) out.error = param.key + " = " + toml_value_text(value) + ": " + out.error;
  return out;
}

std::string unknown_key_message(std::string_view key) {
  // Far longer than every key of the table: no suggestion (the edit distance of a 1 MB key
  // to every name took minutes), and only its start in the message.
  constexpr std::size_t longest_suggested = 200;
  if (key.size() > longest_suggested)
    return "unknown key '" + std::string(key.substr(0, 60)) + "...' (" +
           std::to_string(key.size()) + " characters; the keys of the table are at most " +
           std::to_string(longest_key_length()) + ", docs/scenarios.md lists them)";
  const std::string message = "unknown key '" + std::string(key) + "'";
  const std::vector<std::string> names = all_key_names();
  // A mineral that is not in the table gets the list of minerals.
  if (key.rfind("minerals.", 0) == 0) {
    const std::string rest(key.substr(9));
    const std::string mineral = rest.substr(0, rest.find('.'));
    const std::vector<std::string> minerals = mineral_names();
    if (std::find(minerals.begin(), minerals.end(), mineral) == minerals.end()) {
      std::string m = message + ": '" + mineral + "' is not a mineral of the table (" +
                      join(minerals, ", ") + ")";
      if (const auto near = nearest_name(mineral, minerals)) m += "; did you mean '" + *near + "'?";
      return m;
    }
  }
  if (const auto near = nearest_name(key, names))
    return message + "; did you mean '" + *near + "'?";
  const std::string leaf = leaf_of(key);
  for (const std::string& n : names)
    if (leaf_of(n) == leaf) return message + "; did you mean '" + n + "'?";
  std::vector<std::string> siblings, sections;
  const std::string parent = parent_of(key);
  for (const std::string& n : names) {
    if (!parent.empty() && parent_of(n) == parent) siblings.push_back(leaf_of(n));
    const std::string section = n.substr(0, n.find('.'));
    if (std::find(sections.begin(), sections.end(), section) == sections.end())
      sections.push_back(section);
  }
  if (!siblings.empty())
    return message + "; the keys of [" + parent + "] are " + join(siblings, ", ");
  return message + "; the sections are " + join(sections, ", ") + " (docs/scenarios.md)";
}

std::string toml_value_text(const TomlValue& v) {
  switch (v.kind) {
    case TomlValue::Kind::boolean:
      return v.boolean ? "true" : "false";
    case TomlValue::Kind::integer:
      return std::to_string(v.integer);
    case TomlValue::Kind::floating:
      return format_number(v.floating);
    case TomlValue::Kind::string:
      return toml_quote(v.text);
    case TomlValue::Kind::array: {
      std::vector<std::string> items;
      for (const TomlValue& item : v.items) items.push_back(toml_value_text(item));
      return "[" + join(items, ", ") + "]";
    }
    case TomlValue::Kind::table:
      return "{...}";
    case TomlValue::Kind::date_time:
      return v.text;
  }
  return "";
}

std::string dump_config(const ScenarioConfig& config, const std::vector<std::string>& header) {
  std::ostringstream out;
  for (const std::string& line : header) out << "# " << line << "\n";
  out << "schema_version = " << scenario_schema_version << "\n";
  std::string section;
  for (const Param& p : schema()) {
    const std::string parent = parent_of(p.key);
    if (parent != section) {
      out << "\n[" << parent << "]\n";
      section = parent;
    }
    out << leaf_of(p.key) << " = " << format_toml_value(p, p.get(config)) << "  # "
        << reload_name(p.reload) << " " << p.provenance << "\n";
  }
  return out.str();
}

bool ConfigDiff::needs_restart() const {
  return std::any_of(changes.begin(), changes.end(),
                     [](const ConfigChange& c) { return c.reload == Reload::restart; });
}

std::vector<ConfigChange> ConfigDiff::live_changes() const {
  std::vector<ConfigChange> out;
  std::copy_if(changes.begin(), changes.end(), std::back_inserter(out),
               [](const ConfigChange& c) { return c.reload == Reload::live; });
  return out;
}

std::vector<ConfigChange> ConfigDiff::restart_changes() const {
  std::vector<ConfigChange> out;
  std::copy_if(changes.begin(), changes.end(), std::back_inserter(out),
               [](const ConfigChange& c) { return c.reload == Reload::restart; });
  return out;
}

ConfigDiff diff_configs(const ScenarioConfig& before, const ScenarioConfig& after) {
  ConfigDiff diff;
  for (const Param& p : schema()) {
    const ParamValue a = p.get(before), b = p.get(after);
    if (a != b)
      diff.changes.push_back({p.key, format_plain_value(p, a), format_plain_value(p, b), p.reload});
  }
  return diff;
}

}  // namespace rockfrac::app
