// Numbers with SI prefixes for labels: format_si(1.234e-5, "s") == "12.34 µs".
#pragma once

#include <string>
#include <string_view>

namespace rockfrac::render {

// A power of 1000 and its prefix, chosen so that the magnitude shown is in [1, 1000).
// The prefixes are those of common/format.h (si_prefixes).
struct SiScale {
  double factor = 1.0;      // shown value = value / factor
  const char* prefix = "";  // "n", "µ" (UTF-8), "m", "", "k", "M", "G"
  char letter = '\0';       // the same in ASCII ('u' for micro); '\0' for none
};
// The scale for values up to max_abs; an empty unit gets no prefix (factor 1).
SiScale si_scale(double max_abs, std::string_view unit);

// value / scale.factor with `significant` significant digits, then " prefix unit".
std::string format_scaled(double value, const SiScale& scale, std::string_view unit,
                          int significant = 4);
std::string format_si(double value, std::string_view unit, int significant = 4);

}  // namespace rockfrac::render
