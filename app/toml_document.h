// A TOML document read into flat entries: every leaf value with its dotted key and its
// position in the file. The only interface to toml++ (app/toml_document.cpp is the one
// translation unit that includes it), so the scenario and sweep loaders work on plain data.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rockfrac::app {

// 1-based line and column in a text (0 = unknown).
struct SourcePosition {
  int line = 0;
  int column = 0;
};

struct TomlValue {
  enum class Kind { boolean, integer, floating, string, array, table, date_time };
  Kind kind = Kind::string;
  bool boolean = false;
  std::int64_t integer = 0;
  double floating = 0.0;
  std::string text;              // string values; the TOML text of dates and times
  std::vector<TomlValue> items;  // arrays (tables inside arrays are kept as kind table)
  SourcePosition position;
};

// What a TOML value is called in messages: "a string", "an integer", ...
std::string toml_kind_name(TomlValue::Kind kind);

struct TomlEntry {
  std::string key;              // dotted path, e.g. "minerals.quartz.density"
  SourcePosition key_position;  // of the last key segment
  TomlValue value;
};

// Thrown when the text is not valid TOML (syntax, duplicate keys, invalid UTF-8).
struct TomlSyntaxError {
  SourcePosition position;
  std::string message;
};

// Parse TOML text into its leaf entries in document order. Tables are flattened into
// dotted keys; an empty table gives no entry. `source_name` only labels toml++ messages.
std::vector<TomlEntry> parse_toml(std::string_view text, std::string_view source_name);

// Parse the right-hand side of "key = <value>" (a TOML value on its own). Throws
// TomlSyntaxError when the text is not one TOML value.
TomlValue parse_toml_value(std::string_view text);

// TOML text of a string value, with quotes and escapes: "a \"b\"".
std::string toml_quote(std::string_view text);

}  // namespace rockfrac::app
