// Quantities with units in scenario files: "0.4 mm", "69 GPa", "10 /s", "2e-5 s",
// "2630 kg/m^3", "30 N/m", "1.5 m/s", or plain numbers meaning SI.
//
// A unit is a product of powers of base symbols (m, g, s, Pa, N, J, Hz) with SI prefixes
// (G M k c m u/µ n). Every unit the tool knows is a power of ten times a coherent SI unit,
// so a value is converted by shifting its decimal exponent in the text before one
// correctly rounded conversion: "0.4 mm" gives exactly the double of 0.4e-3, and a value
// formatted by format_quantity() parses back to the identical double.
#pragma once

#include <string>
#include <string_view>

#include "engine/format.h"

namespace rockfrac::app {

// Physical dimension as exponents of length, mass and time (L^l M^m T^t).
struct Dimension {
  int length = 0;
  int mass = 0;
  int time = 0;
  bool operator==(const Dimension&) const = default;
};

namespace dim {
inline constexpr Dimension none{0, 0, 0};
inline constexpr Dimension length{1, 0, 0};
inline constexpr Dimension time{0, 0, 1};
inline constexpr Dimension rate{0, 0, -1};             // 1/s
inline constexpr Dimension velocity{1, 0, -1};         // m/s
inline constexpr Dimension density{-3, 1, 0};          // kg/m^3
inline constexpr Dimension stress{-1, 1, -2};          // Pa
inline constexpr Dimension energy_per_area{0, 1, -2};  // N/m = J/m^2
}  // namespace dim

// What a dimension is called in messages ("a length") and example units for it
// ("m, mm, um"); a generic description for dimensions without a name.
std::string dimension_name(Dimension d);
std::string dimension_units(Dimension d);
// The coherent SI unit of a dimension: "m", "Pa", "kg/m^3", "1/s", "" (dimensionless).
std::string si_unit(Dimension d);

// A unit: value_in_SI = number * 10^decimal_exponent.
struct Unit {
  Dimension dimension;
  int decimal_exponent = 0;
};

// A quantity parsed from text: the SI value and the dimension of the unit written (plain
// numbers are dimensionless, i.e. SI for whatever the key expects).
struct Quantity {
  double value_si = 0.0;
  Dimension dimension;
  bool has_unit = false;
};

// Thrown for text that is not "<number> [unit]" or names an unknown unit.
struct UnitError {
  std::string message;
};

// Parse a unit expression such as "mm", "kg/m^3", "/s", "1/s", "N/m", "J/m^2", "m*s^-1".
Unit parse_unit(std::string_view text);  // throws UnitError

// Parse "<number> [unit]". Throws UnitError. Non-finite numbers are rejected.
Quantity parse_quantity(std::string_view text);

// Parse text as a quantity of dimension `expected`: a plain number is taken as SI. Throws
// UnitError ("'0.4 GPa' is a stress, not a length") when the unit has another dimension.
double parse_quantity_as(std::string_view text, Dimension expected);

// The value `value_si` written in `unit` (e.g. "mm", "GPa", "/s") as "<number> <unit>",
// with the shortest digits that parse back to the identical double. Plain for
// dimensionless units (unit == "").
std::string format_quantity(double value_si, std::string_view unit);

// Just the number of format_quantity() (no unit), e.g. 0.4 for (4e-4, "mm").
std::string format_number_in(double value_si, std::string_view unit);

// format_number (the shortest text of a double that reads back to it: "0.0004", "6.9e10",
// "2e-5") is engine/format.h's, included here for the callers of format_quantity.

}  // namespace rockfrac::app
