#include "app/config/units.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include "render/format.h"  // si_prefixes, the one SI prefix table

namespace rockfrac::app {

namespace {

struct NamedDimension {
  Dimension dimension;
  const char* name;
  const char* units;
  const char* si;
};

constexpr std::array<NamedDimension, 8> named_dimensions = {{
    {dim::none, "a dimensionless number", "", ""},
    {dim::length, "a length", "m, cm, mm, um", "m"},
    {dim::time, "a time", "s, ms, us, ns", "s"},
    {dim::rate, "a rate", "1/s, /s, Hz", "1/s"},
    {dim::velocity, "a velocity", "m/s, mm/s", "m/s"},
    {dim::density, "a density", "kg/m^3, g/cm^3", "kg/m^3"},
    {dim::stress, "a stress", "Pa, kPa, MPa, GPa", "Pa"},
    {dim::energy_per_area, "an energy per area", "N/m, J/m^2", "N/m"},
}};

const NamedDimension* find_named(Dimension d) {
  for (const auto& n : named_dimensions)
    if (n.dimension == d) return &n;
  return nullptr;
}

std::string power_text(const char* symbol, int power) {
  if (power == 0) return "";
  std::string s = symbol;
  if (power != 1) s.append("^").append(std::to_string(power));
  return s;
}

struct BaseUnit {
  std::string_view symbol;
  Dimension dimension;
  int decimal_exponent;  // of the SI value of one base unit (g = 1e-3 kg)
};

constexpr std::array<BaseUnit, 7> base_units = {{
    {"m", dim::length, 0},
    {"g", {0, 1, 0}, -3},
    {"s", dim::time, 0},
    {"Pa", dim::stress, 0},
    {"N", {1, 1, -2}, 0},
    {"J", {2, 1, -2}, 0},
    {"Hz", dim::rate, 0},
}};

const BaseUnit* find_base(std::string_view symbol) {
  for (const auto& b : base_units)
    if (b.symbol == symbol) return &b;
  return nullptr;
}

// One symbol such as "mm", "kPa", "kg": a base unit, or a one-letter prefix and a base.
Unit resolve_symbol(std::string_view symbol) {
  if (const BaseUnit* b = find_base(symbol)) return {b->dimension, b->decimal_exponent};
  if (symbol.size() > 1) {
    if (const BaseUnit* b = find_base(symbol.substr(1))) {
      for (const render::SiPrefix& p : render::si_prefixes)
        if (p.letter == symbol[0]) return {b->dimension, b->decimal_exponent + p.decimal_exponent};
    }
  }
  throw UnitError{"unknown unit '" + std::string(symbol) + "'"};
}

Unit power(Unit u, int p) {
  return {{u.dimension.length * p, u.dimension.mass * p, u.dimension.time * p},
          u.decimal_exponent * p};
}

Unit multiply(Unit a, Unit b) {
  return {{a.dimension.length + b.dimension.length, a.dimension.mass + b.dimension.mass,
           a.dimension.time + b.dimension.time},
          a.decimal_exponent + b.decimal_exponent};
}

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Both micro signs (U+00B5 and U+03BC) become 'u'.
std::string normalise_micro(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool micro = i + 1 < text.size() && ((text[i] == '\xC2' && text[i + 1] == '\xB5') ||
                                               (text[i] == '\xCE' && text[i + 1] == '\xBC'));
    if (micro) {
      out += 'u';
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

// Tokeniser of unit expressions: factor (('*' | '/' | ' ') factor)*, with an optional
// leading "/" or "1/" for reciprocals.
class UnitParser {
 public:
  explicit UnitParser(std::string_view text) : text_(text) {}

  Unit parse() {
    Unit result{dim::none, 0};
    skip_spaces();
    int sign = 1;
    if (peek() == '1') {
      ++pos_;
      skip_spaces();
      if (peek() != '/' && !at_end()) fail("expected '/' after '1'");
    }
    if (peek() == '/') {
      ++pos_;
      sign = -1;
    }
    skip_spaces();
    if (at_end()) {
      if (sign < 0) fail("expected a unit after '/'");
      return result;
    }
    while (true) {
      result = multiply(result, power(factor(), sign));
      skip_spaces();
      if (at_end()) break;
      if (peek() == '/') {
        ++pos_;
        sign = -1;
      } else if (peek() == '*') {
        ++pos_;
        sign = 1;
      } else if (is_letter(peek())) {
        sign = 1;  // "N m": juxtaposition multiplies
      } else {
        fail(std::string("unexpected '") + peek() + "'");
      }
      skip_spaces();
    }
    return result;
  }

 private:
  Unit factor() {
    const std::size_t start = pos_;
    while (!at_end() && is_letter(peek())) ++pos_;
    if (pos_ == start) fail("expected a unit symbol");
    Unit u = resolve_symbol(text_.substr(start, pos_ - start));
    if (peek() != '^') return u;
    ++pos_;
    int p = 0;
    const auto [end, ec] = std::from_chars(text_.data() + pos_, text_.data() + text_.size(), p);
    if (ec != std::errc() || p == 0) fail("expected a non-zero integer power after '^'");
    pos_ = static_cast<std::size_t>(end - text_.data());
    return power(u, p);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw UnitError{"bad unit '" + std::string(text_) + "': " + what};
  }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  void skip_spaces() {
    while (!at_end() && is_space(peek())) ++pos_;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

// A decimal number held as its text: value = mantissa * 10^exponent, with the mantissa
// written without an exponent ("-0.4", "69").
struct DecimalText {
  std::string mantissa;
  long exponent = 0;
};

// Splits "<number><rest>" and returns the number's length (0 if it does not start with one).
std::size_t scan_number(std::string_view s, DecimalText& out) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t int_start = i;
  while (i < s.size() && is_digit(s[i])) ++i;
  std::size_t digits = i - int_start;
  if (i < s.size() && s[i] == '.') {
    ++i;
    const std::size_t frac_start = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    digits += i - frac_start;
  }
  if (digits == 0) return 0;
  out.mantissa = std::string(s.substr(0, i));
  out.exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
    if (j < s.size() && is_digit(s[j])) {
      const std::size_t exp_start = (s[i + 1] == '+') ? i + 2 : i + 1;
      while (j < s.size() && is_digit(s[j])) ++j;
      const auto [p, ec] = std::from_chars(s.data() + exp_start, s.data() + j, out.exponent);
      (void)p;
      if (ec != std::errc()) throw UnitError{"exponent out of range in '" + std::string(s) + "'"};
      i = j;
    }
  }
  return i;
}

double to_double(const DecimalText& d, std::string_view original) {
  const std::string text = d.mantissa + "e" + std::to_string(d.exponent);
  double value = 0.0;
  const char* first = text.data();
  if (*first == '+') ++first;  // from_chars does not take a leading '+'
  const auto [p, ec] = std::from_chars(first, text.data() + text.size(), value);
  if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(value))
    throw UnitError{"'" + std::string(original) + "' is out of the range of a double"};
  return value;
}

// Shortest digits of v: v = digits * 10^exponent (digits without leading/trailing zeros).
}  // namespace

std::string dimension_name(Dimension d) {
  if (const NamedDimension* n = find_named(d)) return n->name;
  return "a quantity in " + si_unit(d);
}

std::string dimension_units(Dimension d) {
  if (const NamedDimension* n = find_named(d)) return n->units;
  return si_unit(d);
}

std::string si_unit(Dimension d) {
  if (const NamedDimension* n = find_named(d)) return n->si;
  std::string s;
  for (const std::string& part :
       {power_text("kg", d.mass), power_text("m", d.length), power_text("s", d.time)})
    if (!part.empty()) s += (s.empty() ? "" : " ") + part;
  return s;
}

Unit parse_unit(std::string_view text) {
  const std::string normalised = normalise_micro(text);
  return UnitParser(normalised).parse();
}

Quantity parse_quantity(std::string_view text) {
  const std::string_view trimmed = trim(text);
  DecimalText number;
  const std::size_t length = scan_number(trimmed, number);
  if (length == 0) throw UnitError{"'" + std::string(text) + "' does not start with a number"};
  const std::string_view unit_text = trim(trimmed.substr(length));
  const Unit unit = parse_unit(unit_text);
  number.exponent += unit.decimal_exponent;
  return {to_double(number, text), unit.dimension, !unit_text.empty()};
}

double parse_quantity_as(std::string_view text, Dimension expected) {
  const Quantity q = parse_quantity(text);
  if (q.has_unit && !(q.dimension == expected))
    throw UnitError{std::string("'").append(trim(text)) + "' is " + dimension_name(q.dimension) +
                    ", not " + dimension_name(expected)};
  return q.value_si;
}

std::string format_number_in(double value_si, std::string_view unit) {
  return format_number_scaled(value_si, parse_unit(unit).decimal_exponent);
}

std::string format_quantity(double value_si, std::string_view unit) {
  const std::string number = format_number_in(value_si, unit);
  return unit.empty() ? number : number + " " + std::string(unit);
}

}  // namespace rockfrac::app
