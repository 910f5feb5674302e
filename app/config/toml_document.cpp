// The one translation unit that includes toml++ (Debian libtomlplusplus 3.3, linked as its
// shared library, so this file compiles in seconds).
#include "app/config/toml_document.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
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
    const toml::table* sub = node.as_table();
    if (sub && !sub->empty()) {
      flatten(*sub, path, out);
    } else {
      out.push_back({path, position_of(key.source()), convert(node)});
    }
  }
}

// The scan of check_toml_limits: one pass over the text that skips strings and comments,
// counts the parts of each dotted chain (`a.b."c".d`, whitespace allowed around the dots)
// and the brackets open at once. It does not validate anything else: toml++ does.
class LimitScanner {
 public:
  explicit LimitScanner(std::string_view text) : text_(text) {}

  void run() {
    if (text_.size() > max_toml_bytes)
      fail({}, "the file holds " + std::to_string(text_.size()) + " bytes; at most " +
                   std::to_string(max_toml_bytes) + " (1 MiB) are read");
    while (i_ < text_.size()) step();
  }

 private:
  void fail(SourcePosition where, const std::string& message) {
    throw TomlSyntaxError{where, message, true};
  }
  SourcePosition here() const { return {line_, static_cast<int>(i_ - line_start_) + 1}; }
  bool starts_with(std::string_view s) const { return text_.substr(i_, s.size()) == s; }
  static bool is_bare(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+' ||
           c == ':';
  }

  // A key part (a bare word or a quoted string) begins here.
  void begin_part() {
    parts_ = dot_pending_ ? parts_ + 1 : 1;
    dot_pending_ = false;
    if (parts_ > max_toml_key_parts)
      fail(here(), "a dotted key or table header of more than " +
                       std::to_string(max_toml_key_parts) + " parts; at most " +
                       std::to_string(max_toml_key_parts) + " are allowed");
  }
  void break_chain() {
    parts_ = 0;
    dot_pending_ = false;
    in_word_ = false;
  }
  void newline() {
    ++line_;
    line_start_ = i_ + 1;
  }

  void step() {
    const char c = text_[i_];
    if (c == '"' || c == '\'') return string(c);
    if (c == '#') return comment();
    if (is_bare(c)) {
      if (!in_word_) begin_part();
      in_word_ = true;
    } else if (c == '.' && parts_ > 0) {
      dot_pending_ = true;
      in_word_ = false;
    } else if (c == ' ' || c == '\t') {
      in_word_ = false;
    } else {
      bracket(c);
      if (c == '\n') newline();
      break_chain();
    }
    ++i_;
  }

  void bracket(char c) {
    if (c == '[' || c == '{') {
      if (++depth_ > max_toml_nesting)
        fail(here(), "brackets nested " + std::to_string(depth_) + " deep; at most " +
                         std::to_string(max_toml_nesting) + " levels of '[' and '{' are allowed");
    } else if ((c == ']' || c == '}') && depth_ > 0) {
      --depth_;
    }
  }

  void comment() {
    while (i_ < text_.size() && text_[i_] != '\n') ++i_;
  }

  // A basic ("...") or literal ('...') string, single- or multi-line; a one-line string is a
  // key part when it stands in a key.
  void string(char quote) {
    const std::string triple(3, quote);
    const bool multi_line = starts_with(triple);
    if (multi_line) {
      break_chain();
      i_ += 3;
    } else {
      begin_part();
      ++i_;
    }
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '\\' && quote == '"') {  // the escaped character may be a line end
        if (++i_ < text_.size() && text_[i_] == '\n') newline();
        ++i_;
        continue;
      }
      if (c == '\n') {
        if (!multi_line) return;  // unterminated: toml++ reports it; step() counts the line
        newline();
      }
      if (multi_line ? starts_with(triple) : c == quote) {
        i_ += multi_line ? 3 : 1;
        while (multi_line && i_ < text_.size() && text_[i_] == quote) ++i_;  // """a"""""
        in_word_ = false;
        return;
      }
      ++i_;
    }
  }

  std::string_view text_;
  std::size_t i_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
  int parts_ = 0;             // parts of the dotted chain being read (0: none)
  bool dot_pending_ = false;  // a '.' follows the last part
  bool in_word_ = false;      // inside a bare key part
  int depth_ = 0;             // '[' and '{' open
};

toml::table parse_or_throw(std::string_view text, std::string_view source_name) {
  check_toml_limits(text);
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

void check_toml_limits(std::string_view text) { LimitScanner(text).run(); }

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

namespace {

// Length of the UTF-8 sequence starting at text[at] (RFC 3629: no overlong forms, no
// surrogates, at most U+10FFFF), or 0 when it is not one.
std::size_t utf8_sequence_length(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xbf;  // the range of the second byte
  if (lead >= 0xc2 && lead <= 0xdf) length = 2;
  else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    if (lead == 0xe0) low = 0xa0;
    if (lead == 0xed) high = 0x9f;
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    if (lead == 0xf0) low = 0x90;
    if (lead == 0xf4) high = 0x8f;
  } else return 0;
  if (at + length > text.size()) return 0;
  if (byte(at + 1) < low || byte(at + 1) > high) return 0;
  for (std::size_t i = 2; i < length; ++i)
    if (byte(at + i) < 0x80 || byte(at + i) > 0xbf) return 0;
  return length;
}

}  // namespace

std::string check_toml_text(std::string_view text) {
  if (text.size() > max_toml_text_bytes)
    return "is " + std::to_string(text.size()) + " bytes long; at most " +
           std::to_string(max_toml_text_bytes) + " are allowed";
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t n = utf8_sequence_length(text, at);
    if (n == 0) return "is not valid UTF-8 (byte " + std::to_string(at + 1) + ")";
    at += n;
  }
  return "";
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
