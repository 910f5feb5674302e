#include "app/config/scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace rockfrac::app {

namespace fs = std::filesystem;

std::string parent_of(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? "" : std::string(key.substr(0, dot));
}

std::string leaf_of(std::string_view key) {
  const auto dot = key.rfind('.');
  return std::string(dot == std::string_view::npos ? key : key.substr(dot + 1));
}

namespace {

// Why `file` is not something a scenario may be read from ("" when it is): only regular
// files (an include of /dev/zero, /dev/urandom or a FIFO would read for ever or block), and
// only up to max_toml_bytes.
std::string unreadable_reason(const fs::path& file) {
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);  // follows symbolic links
  if (!fs::exists(status)) return "does not exist";
  if (fs::is_directory(status)) return "is a directory, not a file";
  if (!fs::is_regular_file(status))
    return "is not a regular file (a device, FIFO or socket); scenarios are read only from "
           "regular files";
  const std::uintmax_t size = fs::file_size(file, ec);
  if (!ec && size > max_toml_bytes)
    return "holds " + std::to_string(size) + " bytes; at most " + std::to_string(max_toml_bytes) +
           " (1 MiB) are read";
  return "";
}

// Reads a whole file; on failure returns false with the reason in `error`.
bool read_text(const fs::path& file, std::string& text, std::string& error) {
  error = unreadable_reason(file);
  if (!error.empty()) return false;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    error = "cannot be read";
    return false;
  }
  // At most one byte more than the cap, in case the file grew since it was measured.
  text.assign(max_toml_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) {
    error = "cannot be read";
    return false;
  }
  return true;
}

// Value of an override: TOML when it parses as one; for string-typed keys the raw text
// unless it is a quoted TOML string; lists of names may be written "a,b".
TomlValue override_value(const Param& p, const std::string& raw) {
  TomlValue v;
  bool is_toml = true;
  try {
    v = parse_toml_value(raw);
  } catch (const TomlSyntaxError& e) {
    if (e.limit) throw;  // too large or too deep to be read as a string either
    is_toml = false;
  }
  const bool wants_string = p.type == ParamType::text || p.type == ParamType::choice;
  if (!is_toml || (wants_string && v.kind != TomlValue::Kind::string)) {
    v = TomlValue{};
    v.kind = TomlValue::Kind::string;
    v.text = raw;
  }
  if (p.type == ParamType::choice_list && v.kind == TomlValue::Kind::string) {
    TomlValue list;
    list.kind = TomlValue::Kind::array;
    std::stringstream items(v.text);
    for (std::string item; std::getline(items, item, ',');) {
      TomlValue s;
      s.kind = TomlValue::Kind::string;
      s.text = item;
      list.items.push_back(s);
    }
    v = list;
  }
  return v;
}

std::string toml_error_message(const TomlSyntaxError& e) {
  return e.limit ? e.message : "TOML syntax error: " + e.message;
}

// The longest leading part of `key` ("loading.strain_rate" of "loading.strain_rate.a") that
// is a key of the table or a file directive, or "".
std::string value_key_prefix(const std::string& key) {
  for (std::string head = parent_of(key); !head.empty(); head = parent_of(head))
    if (find_param(head) || head == "include" || head == "schema_version") return head;
  return "";
}

class Loader {
 public:
  void load_top(const fs::path& file) {
    top_label_ = file.string();
    load_file(file, top_label_, {});
  }

  // A scenario held in memory; `label` names it in messages and includes are relative to
  // its folder.
  void load_top_text(std::string_view text, const std::string& label) {
    top_label_ = label;
    try {
      load_entries(parse_toml(text, label), fs::path(label), label, {});
    } catch (const TomlSyntaxError& e) {
      error({label, e.position, "", toml_error_message(e), {}});
    }
  }

  void apply(const Override& o) { apply_override(result_, o, errors_); }

  // The scenario name defaults to the file stem of the top-level file.
  void default_name(const fs::path& file) {
    if (result_.origins.count("scenario.name")) return;
    result_.config.scenario.name = file.stem().string();
    const Param* p = find_param("scenario.name");
    const std::string reason = check_value(*p, result_.config.scenario.name);
    if (!reason.empty())
      error({top_label_,
             {},
             "scenario.name",
             "scenario.name defaults to the file name '" + result_.config.scenario.name +
                 "', which " + reason + "; set scenario.name",
             {}});
  }

  LoadedScenario finish() {
    if (errors_.empty()) {
      for (Diagnostic& d : constraint_diagnostics(result_.config, result_.origins, top_label_))
        errors_.push_back(std::move(d));
    }
    if (unreported_ > 0)
      errors_.push_back({top_label_, {}, "",
                         std::to_string(unreported_) + " more errors not shown (the first " +
                             std::to_string(max_reported_errors) + " are)",
                         {}});
    if (!errors_.empty()) throw ConfigError(std::move(errors_));
    return std::move(result_);
  }

 private:
  // At most max_reported_errors diagnostics: 90,000 unknown keys took 14 s to describe.
  static constexpr std::size_t max_reported_errors = 100;
  bool errors_full() const { return errors_.size() >= max_reported_errors; }
  void error(Diagnostic d) {
    if (errors_full())
      ++unreported_;
    else
      errors_.push_back(std::move(d));
  }

  void load_file(const fs::path& file, const std::string& label,
                 const std::vector<std::string>& notes) {
    const auto entries = read_toml_file(file, label, notes, errors_);
    if (!entries) return;
    if (std::find(result_.files.begin(), result_.files.end(), file) == result_.files.end())
      result_.files.push_back(file);
    load_entries(*entries, file, label, notes);
  }

  void load_entries(const std::vector<TomlEntry>& entries, const fs::path& file,
                    const std::string& label, const std::vector<std::string>& notes) {
    std::error_code ec;
    stack_.push_back(fs::weakly_canonical(file, ec));
    check_schema_version(entries, label, notes, errors_);
    for (const TomlEntry& e : entries)
      if (e.key == "include") load_includes(e, file, label, notes);
    for (const TomlEntry& e : entries) apply_entry(e, label, notes);
    stack_.pop_back();
  }

  void load_includes(const TomlEntry& e, const fs::path& file, const std::string& label,
                     const std::vector<std::string>& notes) {
    std::vector<TomlValue> names;
    if (e.value.kind == TomlValue::Kind::string) names.push_back(e.value);
    if (e.value.kind == TomlValue::Kind::array) names = e.value.items;
    const bool all_strings =
        !names.empty() && std::all_of(names.begin(), names.end(), [](const TomlValue& v) {
          return v.kind == TomlValue::Kind::string && !v.text.empty();
        });
    if (!all_strings) {
      error({label, e.value.position, "include",
             "include = " + toml_value_text(e.value) +
                 ": expected a file name or an array of file names (relative to this file)",
             notes});
      return;
    }
    for (const TomlValue& name : names) {
      const fs::path target = (file.parent_path() / name.text).lexically_normal();
      const std::string target_label = target.string();
      std::error_code ec;
      const fs::path canonical = fs::weakly_canonical(target, ec);
      if (std::find(stack_.begin(), stack_.end(), canonical) != stack_.end()) {
        std::vector<std::string> chain;
        for (const fs::path& f : stack_) chain.push_back(f.filename().string());
        chain.push_back(target.filename().string());
        error({label, name.position, "include",
               "include cycle: " + join(chain, " -> ") + " (" + target_label +
                   " is already being loaded)",
               notes});
        continue;
      }
      if (!include_allowed(label, name.position, notes)) return;
      std::vector<std::string> inner = {"included from " + source_location(label, name.position)};
      inner.insert(inner.end(), notes.begin(), notes.end());
      load_file(target, target_label, inner);
    }
  }

  // Includes nested deeper than max_include_depth, or more than max_included_files file
  // reads in all (a chain of files each including the next twice reads 2^n files without a
  // cycle), are refused; the project's scenarios nest 3 deep and read 4 files.
  bool include_allowed(const std::string& label, SourcePosition where,
                       const std::vector<std::string>& notes) {
    constexpr std::size_t max_include_depth = 16, max_included_files = 256;
    const bool too_deep = stack_.size() >= max_include_depth;
    if (too_deep || ++included_files_ > max_included_files) {
      error({label, where, "include",
             too_deep ? "includes nested more than " + std::to_string(max_include_depth) +
                            " deep"
                      : "more than " + std::to_string(max_included_files) +
                            " included files in all",
             notes});
      return false;
    }
    return true;
  }

  void apply_entry(const TomlEntry& e, const std::string& label,
                   const std::vector<std::string>& notes) {
    if (e.key == "schema_version" || e.key == "include") return;
    if (errors_full()) return error({});  // counted, not described
    const Param* p = find_param(e.key);
    if (!p) {
      const std::string problem = misplaced_key_message(e);
      if (!problem.empty()) error({label, e.key_position, e.key, problem, notes});
      return;
    }
    const ConvertedValue cv = convert_value(*p, e.value);
    if (!cv.error.empty()) {
      error({label, cv.position, e.key, cv.error, notes});
      return;
    }
    p->set(result_.config, cv.value);
    result_.origins[e.key] = {label, e.key_position};
  }

  // An entry whose key is not a key of the table: an empty section (`[loading]` with no keys,
  // `loading = {}`) is fine; a section given a value, a value given a table or an unknown key
  // is an error.
  std::string misplaced_key_message(const TomlEntry& e) const {
    const bool empty_table = e.value.kind == TomlValue::Kind::table;
    if (is_section_name(e.key))
      return empty_table ? ""
                         : e.key + " = " + toml_value_text(e.value) + ": [" + e.key +
                               "] is a table of keys, not a value";
    const std::string head = value_key_prefix(e.key);
    if (!head.empty())
      return head + " = {...}: expected " +
             (find_param(head)
                  ? describe_allowed(*find_param(head))
                  : std::string(head == "include" ? "a file name or an array of file names"
                                                  : "an integer")) +
             ", got a table";
    return unknown_key_message(e.key);
  }

  LoadedScenario result_;
  std::string top_label_;
  std::vector<fs::path> stack_;  // canonical paths of the files being loaded (cycle check)
  std::size_t included_files_ = 0;
  std::size_t unreported_ = 0;  // errors past max_reported_errors
  std::vector<Diagnostic> errors_;
};

}  // namespace

bool is_section_name(std::string_view key) {
  const std::string prefix = std::string(key) + ".";
  return std::any_of(schema().begin(), schema().end(),
                     [&](const Param& p) { return p.key.rfind(prefix, 0) == 0; });
}

std::string source_location(const std::string& file, SourcePosition p) {
  if (p.line <= 0) return file;
  return file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
}

std::optional<std::vector<TomlEntry>> read_toml_file(const fs::path& file, const std::string& label,
                                                     const std::vector<std::string>& notes,
                                                     std::vector<Diagnostic>& errors) {
  std::string text, reason;
  if (!read_text(file, text, reason)) {
    errors.push_back({label, {}, "", "cannot read " + label + ": it " + reason, notes});
    return std::nullopt;
  }
  try {
    return parse_toml(text, label);
  } catch (const TomlSyntaxError& e) {
    errors.push_back({label, e.position, "", toml_error_message(e), notes});
    return std::nullopt;
  }
}

void check_schema_version(const std::vector<TomlEntry>& entries, const std::string& label,
                          const std::vector<std::string>& notes, std::vector<Diagnostic>& errors) {
  const auto it = std::find_if(entries.begin(), entries.end(),
                               [](const TomlEntry& e) { return e.key == "schema_version"; });
  const std::string expected = "schema_version = " + std::to_string(scenario_schema_version);
  if (it == entries.end()) {
    errors.push_back(
        {label,
         {},
         "schema_version",
         "missing required key 'schema_version'; every scenario file states " + expected,
         notes});
    return;
  }
  if (it->value.kind != TomlValue::Kind::integer || it->value.integer != scenario_schema_version)
    errors.push_back({label, it->value.position, "schema_version",
                      "schema_version = " + toml_value_text(it->value) +
                          " is not supported; this rockfrac reads " + expected,
                      notes});
}

void apply_override(LoadedScenario& scenario, const Override& o, std::vector<Diagnostic>& errors) {
  const std::string label = "--set " + o.argument;
  const Param* p = find_param(o.key);
  if (!p) {
    errors.push_back({label, {}, o.key, unknown_key_message(o.key), {}});
    return;
  }
  TomlValue value;
  try {
    value = override_value(*p, o.value);
  } catch (const TomlSyntaxError& e) {
    errors.push_back({label, {}, o.key, o.key + " = ...: " + e.message, {}});
    return;
  }
  const ConvertedValue cv = convert_value(*p, value);
  if (!cv.error.empty()) {
    errors.push_back({label, {}, o.key, cv.error, {}});
    return;
  }
  p->set(scenario.config, cv.value);
  scenario.origins[o.key] = {label, {}};
}

std::string Diagnostic::format() const {
  const std::string where = source_location(file, position);
  std::string out = (where.empty() ? "" : where + ": ") + "error: " + message;
  for (const std::string& n : notes) out += "\n  note: " + n;
  return out;
}

namespace {
std::string format_all(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += (out.empty() ? "" : "\n") + d.format();
  return out;
}
}  // namespace

ConfigError::ConfigError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(format_all(diagnostics)), diagnostics_(std::move(diagnostics)) {}

Override parse_override(std::string_view argument) {
  const std::string arg(argument);
  const auto eq = arg.find('=');
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  const std::string key = eq == std::string::npos ? "" : trim(arg.substr(0, eq));
  const std::string value = eq == std::string::npos ? "" : trim(arg.substr(eq + 1));
  if (eq == std::string::npos || key.empty() || value.empty())
    throw ConfigError({{"--set " + arg,
                        {},
                        key,
                        "expected --set key=value (e.g. --set loading.strain_rate=\"50 /s\"), "
                        "got '" +
                            arg + "'",
                        {}}});
  return {arg, key, value};
}

LoadedScenario load_scenario(const fs::path& file, const std::vector<Override>& overrides) {
  Loader loader;
  loader.load_top(file);
  for (const Override& o : overrides) loader.apply(o);
  loader.default_name(file);
  return loader.finish();
}

LoadedScenario load_scenario_text(std::string_view text, const std::string& label,
                                  const std::vector<Override>& overrides) {
  Loader loader;
  loader.load_top_text(text, label);
  for (const Override& o : overrides) loader.apply(o);
  loader.default_name(fs::path(label));
  return loader.finish();
}

std::vector<Diagnostic> constraint_diagnostics(const ScenarioConfig& config,
                                               const std::map<std::string, ValueOrigin>& origins,
                                               const std::string& fallback_file) {
  return violation_diagnostics(check_constraints(config), origins, fallback_file);
}

std::vector<Diagnostic> violation_diagnostics(const std::vector<ConstraintViolation>& violations,
                                              const std::map<std::string, ValueOrigin>& origins,
                                              const std::string& fallback_file) {
  std::vector<Diagnostic> out;
  for (const ConstraintViolation& v : violations) {
    Diagnostic d{fallback_file, {}, v.keys.front(), v.message, {}};
    bool placed = false;
    for (const std::string& key : v.keys) {
      const auto it = origins.find(key);
      if (it == origins.end()) continue;
      if (!placed) {
        d.file = it->second.file;
        d.position = it->second.position;
        d.key = key;
        placed = true;
      } else {
        d.notes.push_back(key + " is set at " +
                          source_location(it->second.file, it->second.position));
      }
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace rockfrac::app
