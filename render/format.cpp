#include "render/format.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace rockfrac::render {

SiScale si_scale(double max_abs, std::string_view unit) {
  static constexpr std::array<SiScale, 7> kScales = {{
      {1e-9, "n"}, {1e-6, "\u00b5"}, {1e-3, "m"}, {1.0, ""}, {1e3, "k"}, {1e6, "M"}, {1e9, "G"},
  }};
  if (unit.empty() || !(max_abs > 0.0) || !std::isfinite(max_abs)) return {};
  SiScale chosen = kScales.front();
  for (const SiScale& scale : kScales) {
    if (max_abs >= scale.factor * (1.0 - 1e-12)) chosen = scale;
  }
  return chosen;
}

std::string format_scaled(double value, const SiScale& scale, std::string_view unit,
                          int significant) {
  char number[64];
  std::snprintf(number, sizeof number, "%.*g", significant, value / scale.factor);
  std::string text = number;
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
