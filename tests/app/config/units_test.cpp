// Quantities with units: parsing, dimensions, and the exact round trip of formatting.
#include "app/config/units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rockfrac::app {
namespace {

// Units are powers of ten applied to the decimal text, so a value with a unit is the same
// double as the SI literal: the tolerance is zero (bitwise equality).
TEST(Units, ParsesTheQuantitiesOfScenarioFilesExactly) {
  struct Case {
    const char* text;
    double si;
    Dimension dimension;
  };
  const Case cases[] = {
      {"0.4 mm", 0.4e-3, dim::length},
      {"69 GPa", 69.0e9, dim::stress},
      {"10 /s", 10.0, dim::rate},
      {"2e-5 s", 2.0e-5, dim::time},
      {"2630 kg/m^3", 2630.0, dim::density},
      {"30 N/m", 30.0, dim::energy_per_area},
      {"160 MPa", 160.0e6, dim::stress},
      {"1.5 m/s", 1.5, dim::velocity},
      {"50.2 mm", 50.2e-3, dim::length},
      {"0.348", 0.348, dim::none},
      {"2.65 g/cm^3", 2650.0, dim::density},
      {"30 J/m^2", 30.0, dim::energy_per_area},
      {"20 us", 20.0e-6, dim::time},
      {"20 \xC2\xB5s", 20.0e-6, dim::time},
      {"3 1/s", 3.0, dim::rate},
      {"4 Hz", 4.0, dim::rate},
      {"5 m*s^-1", 5.0, dim::velocity},
      {"-3.5mm", -3.5e-3, dim::length},
      {"1e3 kPa", 1.0e6, dim::stress},
      {"+7 N m^-1", 7.0, dim::energy_per_area},
  };
  for (const Case& c : cases) {
    const Quantity q = parse_quantity(c.text);
    EXPECT_EQ(q.value_si, c.si) << c.text;
    EXPECT_EQ(q.dimension, c.dimension) << c.text;
  }
}

TEST(Units, PlainNumbersAreSiForTheExpectedDimension) {
  EXPECT_EQ(parse_quantity_as("0.0004", dim::length), 0.4e-3);
  EXPECT_EQ(parse_quantity_as("0.4 mm", dim::length), 0.4e-3);
  EXPECT_FALSE(parse_quantity("0.0004").has_unit);
}

TEST(Units, RejectsAWrongDimensionNamingBoth) {
  try {
    parse_quantity_as("0.4 GPa", dim::length);
    FAIL() << "a stress was accepted as a length";
  } catch (const UnitError& e) {
    EXPECT_EQ(e.message, "'0.4 GPa' is a stress, not a length");
  }
  EXPECT_THROW(parse_quantity_as("3 mm", dim::none), UnitError);
  EXPECT_THROW(parse_quantity_as("10 s", dim::rate), UnitError);
}

TEST(Units, RejectsMalformedText) {
  for (const char* bad : {"0.4 mmm", "abc", "mm", "", "1e999 m", "5 m^", "5 m^0", "5 /", "1 2 m",
                          "5 m/s/", "nan", "inf m", "0.4 Mm2"}) {
    EXPECT_THROW(parse_quantity(bad), UnitError) << "'" << bad << "'";
  }
  try {
    parse_quantity("0.4 mmm");
  } catch (const UnitError& e) {
    EXPECT_EQ(e.message, "unknown unit 'mmm'");
  }
}

TEST(Units, DescribesDimensionsWithTheirUnits) {
  EXPECT_EQ(dimension_name(dim::stress), "a stress");
  EXPECT_EQ(dimension_units(dim::length), "m, cm, mm, um");
  EXPECT_EQ(si_unit(dim::density), "kg/m^3");
  EXPECT_EQ(si_unit(Dimension{2, 1, -3}), "kg m^2 s^-3");  // a power per metre: unnamed
}

TEST(Units, FormatsCanonicalStrings) {
  EXPECT_EQ(format_quantity(0.4e-3, "mm"), "0.4 mm");
  EXPECT_EQ(format_quantity(69.0e9, "GPa"), "69 GPa");
  EXPECT_EQ(format_quantity(2.0e-5, "s"), "2e-5 s");
  EXPECT_EQ(format_quantity(2630.0, "kg/m^3"), "2630 kg/m^3");
  EXPECT_EQ(format_quantity(10.0, "/s"), "10 /s");
  EXPECT_EQ(format_quantity(-200.0e6, "MPa"), "-200 MPa");
  EXPECT_EQ(format_quantity(0.0, "mm"), "0 mm");
  EXPECT_EQ(format_number(1.0e-4), "0.0001");
  EXPECT_EQ(format_number(1.0e6), "1e6");
  EXPECT_EQ(format_number(0.6), "0.6");
  EXPECT_EQ(format_number_in(50.2e-3, "mm"), "50.2");
}

// The dump of a configuration must load back bit for bit: format then parse returns the
// identical double for random values in every unit the schema writes (zero mismatches
// out of 20000 draws spanning 1e-12 .. 1e12).
TEST(Units, FormattedValuesParseBackToTheIdenticalDouble) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  int mismatches = 0;
  for (const char* unit : {"", "mm", "GPa", "MPa", "kg/m^3", "/s", "s", "m/s", "N/m"}) {
    const Dimension d = parse_unit(unit).dimension;
    for (int i = 0; i < 2000; ++i) {
      const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
      const std::string text = format_quantity(v, unit);
      if (parse_quantity_as(text, d) != v) ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace rockfrac::app
