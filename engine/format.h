// Locale-independent text of numbers for engine/ and app/ (render/ may not include engine/: its
// labels have render/format.h, which also holds the one SI prefix table; docs/architecture.md).
//
// One formatter per purpose:
//   format_number(v)           the shortest text that reads back as exactly v: "0.0004", "6.9e10"
//   format_number_scaled(v, k) the same for v / 10^k, digits shifted, not divided: (4e-4, -3) "0.4"
//   format_significant(v, n)   n significant digits, printf "%.*g": "1.1", "3.48e+15"
//   format_fixed(v, n)         n decimals, printf "%.*f": "0.6000"
//   format_c_shortest(v)       the shortest text in std::to_chars' notation: "1e-05", "9500000"
//                              (only the VTK files, written so before format_number was one)
//   join(parts, separator)
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

namespace rockfrac {

namespace format_detail {

// v = (negative ? -1 : 1) * digits * 10^exponent with the fewest digits that read back as v.
struct ShortestDigits {
  bool negative = false;
  std::string digits;
  int exponent = 0;
};

inline ShortestDigits shortest_digits(double v) {
  std::array<char, 64> buf{};
  const auto result =
      std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::scientific);
  std::string_view s(buf.data(), static_cast<std::size_t>(result.ptr - buf.data()));
  ShortestDigits out;
  if (!s.empty() && s[0] == '-') {
    out.negative = true;
    s.remove_prefix(1);
  }
  const std::size_t e = s.find('e');
  for (char c : s.substr(0, e))
    if (c != '.') out.digits += c;
  const int sci = std::atoi(std::string(s.substr(e + 1)).c_str());
  out.exponent = sci - static_cast<int>(out.digits.size()) + 1;
  while (out.digits.size() > 1 && out.digits.back() == '0') {
    out.digits.pop_back();
    ++out.exponent;
  }
  if (out.digits == "0") out.exponent = 0;
  return out;
}

// digits * 10^exponent in plain notation when its magnitude is 1e-4 .. 1e6 (exclusive),
// else scientific ("2e-5", "6.9e10").
inline std::string write_decimal(const ShortestDigits& d, int exponent) {
  const int n = static_cast<int>(d.digits.size());
  const int sci = exponent + n - 1;
  std::string out = d.negative ? "-" : "";
  if (d.digits == "0") return "0";
  if (sci < -4 || sci > 5) {
    out += d.digits[0];
    if (n > 1) out.append(".").append(d.digits, 1);
    return out + "e" + std::to_string(sci);
  }
  if (exponent >= 0) return out + d.digits + std::string(static_cast<std::size_t>(exponent), '0');
  const int point = n + exponent;  // digits before the decimal point
  if (point > 0)
    return out + d.digits.substr(0, static_cast<std::size_t>(point)) + "." +
           d.digits.substr(static_cast<std::size_t>(point));
  return out + "0." + std::string(static_cast<std::size_t>(-point), '0') + d.digits;
}

template <class... Format>
std::string to_chars_text(double v, Format... format) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, format...);
  return std::string(buffer, result.ptr);
}

}  // namespace format_detail

// v / 10^decimal_exponent in the notation of format_number, its digits exact: the shortest
// digits of v with the decimal point moved (format_number_scaled(4e-4, -3) == "0.4", the
// value of 4e-4 m in mm). "nan", "inf", "-inf" for the non-finite.
inline std::string format_number_scaled(double v, int decimal_exponent) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  const format_detail::ShortestDigits d = format_detail::shortest_digits(v);
  return format_detail::write_decimal(d, d.exponent - decimal_exponent);
}

// The shortest decimal text that reads back as exactly v, plain for magnitudes 1e-4 .. 1e6,
// else scientific without '+' or leading zeros: "0.003", "0.0004", "6.9e10", "2e-5".
inline std::string format_number(double v) { return format_number_scaled(v, 0); }

// v rounded to `digits` significant digits as printf "%.*g" writes it, e.g.
// format_significant(0.6 + 0.3 + 0.2, 12) = "1.1", format_significant(3.48e15, 3) = "3.48e+15".
inline std::string format_significant(double v, int digits) {
  return format_detail::to_chars_text(v, std::chars_format::general, digits);
}

// v with exactly `decimals` digits after the point, as printf "%.*f": format_fixed(0.6, 4) =
// "0.6000".
inline std::string format_fixed(double v, int decimals) {
  return format_detail::to_chars_text(v, std::chars_format::fixed, decimals);
}

// The shortest text that reads back as v in std::to_chars' choice and notation ("1e-05",
// "9500000"). Only the VTK files use it: they were written so, and ParaView's readers and the
// tests read them so.
inline std::string format_c_shortest(double v) { return format_detail::to_chars_text(v); }

// parts[0] + separator + parts[1] + ...
inline std::string join(const std::vector<std::string>& parts, std::string_view separator) {
  std::string text;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (k) text.append(separator);
    text.append(parts[k]);
  }
  return text;
}

}  // namespace rockfrac
