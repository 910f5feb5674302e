#include "render/format.h"

#include <charconv>
#include <cmath>

namespace rockfrac::render {

namespace {

// `digits` significant digits as printf "%.*g" (engine/format.h's format_significant, which
// render/ may not include).
std::string significant_digits(double v, int digits) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general,
                                    digits);
  return std::string(buffer, result.ptr);
}

}  // namespace

SiScale si_scale(double max_abs, std::string_view unit) {
  if (unit.empty() || !(max_abs > 0.0) || !std::isfinite(max_abs)) return {};
  const SiPrefix* chosen = &si_prefixes.front();  // nano for anything smaller
  for (const SiPrefix& p : si_prefixes)
    if (is_thousands_prefix(p) && max_abs >= p.factor * (1.0 - 1e-12)) chosen = &p;
  return {chosen->factor, chosen->symbol, chosen->letter};
}

std::string format_scaled(double value, const SiScale& scale, std::string_view unit,
                          int significant) {
  std::string text = significant_digits(value / scale.factor, significant);
  if (!unit.empty()) {
    text += ' ';
    text += scale.prefix;
    text += unit;
  }
  return text;
}

std::string format_si(double value, std::string_view unit, int significant) {
  return format_scaled(value, si_scale(std::fabs(value), unit), unit, significant);
}

}  // namespace rockfrac::render
