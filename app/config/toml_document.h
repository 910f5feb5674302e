// A TOML document read into flat entries: every leaf value with its dotted key and its
// position in the file. The only interface to toml++ (app/config/toml_document.cpp is the one
// translation unit that includes it), so the scenario and sweep loaders work on plain data.
#pragma once

#include <cstddef>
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

// Limits checked on the raw text before toml++ sees it (docs/usage.md, "Limits"). toml++
// recurses once per dotted key part while it parses, so a key or table header of about 50,000
// parts overflows the stack (SIGSEGV); the longest key of the schema has 3 parts, 5 in a
// sweep's [set] and [vary] tables.
inline constexpr std::size_t max_toml_bytes = 1 << 20;  // 1 MiB; scenario files are ~1 kB
inline constexpr int max_toml_key_parts = 64;           // parts of one dotted key or header
// Characters of one text value (scenario.description, a name): a dumped configuration of
// every key stays far below max_toml_bytes, so the checkpoint that holds it reads back.
inline constexpr std::size_t max_toml_text_bytes = 4096;
inline constexpr int max_toml_nesting = 32;             // '[' and '{' open at once

// Thrown when the text is not valid TOML (syntax, duplicate keys, invalid UTF-8), or when it
// breaks one of the limits above (`limit` true; the message says which and by how much).
struct TomlSyntaxError {
  SourcePosition position;
  std::string message;
  bool limit = false;
};

// Throws TomlSyntaxError (limit = true) when `text` is larger than max_toml_bytes, holds a
// dotted key of more than max_toml_key_parts parts or nests brackets deeper than
// max_toml_nesting. A light scan: strings and comments are skipped, nothing else is checked.
void check_toml_limits(std::string_view text);

// Parse TOML text into its leaf entries in document order, after check_toml_limits. Tables
// are flattened into dotted keys; an empty table (`key = {}`, a `[section]` header with no
// keys) gives an entry of kind table, so that the loaders can tell a section from a value
// of the wrong type. `source_name` only labels toml++ messages.
std::vector<TomlEntry> parse_toml(std::string_view text, std::string_view source_name);

// Parse the right-hand side of "key = <value>" (a TOML value on its own), after
// check_toml_limits. Throws TomlSyntaxError when the text is not one TOML value.
TomlValue parse_toml_value(std::string_view text);

// Empty when `text` is a string TOML can hold (valid UTF-8, at most max_toml_text_bytes),
// else what is wrong. A `--set` value that is not TOML is taken as a string as it is, so it
// has to be checked here: toml_quote would write invalid UTF-8 into the dumped
// configuration, and the checkpoint holding it could not be resumed.
std::string check_toml_text(std::string_view text);

// TOML text of a string value, with quotes and escapes: "a \"b\"".
std::string toml_quote(std::string_view text);

}  // namespace rockfrac::app
