// Numbers with SI prefixes for labels: format_si(1.234e-5, "s") == "12.34 µs"; and the one SI
// prefix table of rockfrac (si_prefixes), which the unit parser of app/config/ and the progress
// line of app/run/ read too (render/ includes only itself, so the table lives here).
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace rockfrac::render {

// One SI prefix: its letter in unit text ('u' for micro, which the unit parser also reads
// as "µ"; '\0' for none), the symbol labels show (UTF-8 "µ"), its power of ten and that
// power as a double (the literal, not a computed pow).
struct SiPrefix {
  char letter;
  const char* symbol;
  int decimal_exponent;
  double factor;
};

// The prefixes rockfrac reads (app/config/units.cpp) and writes (these labels, the progress
// line), by increasing power, with the empty prefix among them; centi only for reading ("cm"):
// labels and the progress line use the powers of 1000 (is_thousands_prefix).
inline constexpr std::array<SiPrefix, 8> si_prefixes = {{
    {'n', "n", -9, 1e-9},
    {'u', "\u00b5", -6, 1e-6},
    {'m', "m", -3, 1e-3},
    {'c', "c", -2, 1e-2},
    {'\0', "", 0, 1.0},
    {'k', "k", 3, 1e3},
    {'M', "M", 6, 1e6},
    {'G', "G", 9, 1e9},
}};

inline constexpr bool is_thousands_prefix(const SiPrefix& p) { return p.decimal_exponent % 3 == 0; }

// A power of 1000 and its prefix, chosen so that the magnitude shown is in [1, 1000).
// The prefixes are those of si_prefixes with a power of 1000.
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
