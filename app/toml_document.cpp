// The one translation unit that includes toml++ (Debian libtomlplusplus 3.3, linked as its
// shared library, so this file compiles in seconds).
#include "app/toml_document.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <utility>

namespace rockfrac::app {

namespace {

SourcePosition position_of(const toml::source_region& region) {
  return {static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

template <class T>
std::string stream_text(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

TomlValue convert(const toml::node& node) {
  TomlValue v;
  v.position = position_of(node.source());
  switch (node.type()) {
    case toml::node_type::boolean:
      v.kind = TomlValue::Kind::boolean;
      v.boolean = node.as_boolean()->get();
      break;
    case toml::node_type::integer:
      v.kind = TomlValue::Kind::integer;
      v.integer = node.as_integer()->get();
      break;
    case toml::node_type::floating_point:
      v.kind = TomlValue::Kind::floating;
      v.floating = node.as_floating_point()->get();
      break;
    case toml::node_type::string:
      v.kind = TomlValue::Kind::string;
      v.text = node.as_string()->get();
      break;
    case toml::node_type::array:
      v.kind = TomlValue::Kind::array;
      for (const toml::node& item : *node.as_array()) v.items.push_back(convert(item));
      break;
    case toml::node_type::table:
      v.kind = TomlValue::Kind::table;
      break;
    case toml::node_type::date:
      v.kind = TomlValue::Kind::date_time;
      v.text = stream_text(node.as_date()->get());
      break;
    case toml::node_type::time:
      v.kind = TomlValue::Kind::date_time;
      v.text = stream_text(node.as_time()->get());
      break;
    case toml::node_type::date_time:
      v.kind = TomlValue::Kind::date_time;
      v.text = stream_text(node.as_date_time()->get());
      break;
    case toml::node_type::none:
      break;
  }
  return v;
}

void flatten(const toml::table& table, const std::string& prefix, std::vector<TomlEntry>& out) {
  for (auto&& [key, node] : table) {
    const std::string path =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const toml::table* sub = node.as_table()) {
      flatten(*sub, path, out);
    } else {
      out.push_back({path, position_of(key.source()), convert(node)});
    }
  }
}

toml::table parse_or_throw(std::string_view text, std::string_view source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw TomlSyntaxError{position_of(e.source()), std::string(e.description())};
  }
}

}  // namespace

std::string toml_kind_name(TomlValue::Kind kind) {
  switch (kind) {
    case TomlValue::Kind::boolean:
      return "a boolean";
    case TomlValue::Kind::integer:
      return "an integer";
    case TomlValue::Kind::floating:
      return "a floating-point number";
    case TomlValue::Kind::string:
      return "a string";
    case TomlValue::Kind::array:
      return "an array";
    case TomlValue::Kind::table:
      return "a table";
    case TomlValue::Kind::date_time:
      return "a date/time";
  }
  return "a value";
}

std::vector<TomlEntry> parse_toml(std::string_view text, std::string_view source_name) {
  const toml::table table = parse_or_throw(text, source_name);
  std::vector<TomlEntry> entries;
  flatten(table, "", entries);
  // toml++ iterates tables in key order; report in the order of the file.
  std::stable_sort(entries.begin(), entries.end(), [](const TomlEntry& a, const TomlEntry& b) {
    return std::pair(a.key_position.line, a.key_position.column) <
           std::pair(b.key_position.line, b.key_position.column);
  });
  return entries;
}

TomlValue parse_toml_value(std::string_view text) {
  const std::string document = "value = " + std::string(text);
  const toml::table table = parse_or_throw(document, "");
  if (table.size() != 1 || !table.contains("value"))
    throw TomlSyntaxError{{1, 1}, "not a single TOML value"};
  return convert(*table.get("value"));
}

std::string toml_quote(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace rockfrac::app
