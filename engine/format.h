// Locale-independent number formatting for messages and CSV output.
#pragma once

#include <charconv>
#include <string>

namespace rockfrac {

// The shortest decimal text that reads back as exactly v (std::to_chars), e.g. "0.003".
inline std::string format_number(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

// v rounded to `digits` significant digits, e.g. format_significant(0.6 + 0.3 + 0.2, 12) = "1.1".
inline std::string format_significant(double v, int digits) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, digits);
  return std::string(buffer, result.ptr);
}

// v with exactly `decimals` digits after the point, e.g. format_fixed(0.6, 4) = "0.6000".
inline std::string format_fixed(double v, int decimals) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, decimals);
  return std::string(buffer, result.ptr);
}

}  // namespace rockfrac
