// Shared by the arrangement tests of tests/specimen and tests/engine (docs/discretisation.md).
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "engine/config.h"

namespace rockfrac::testing {

inline const char* arrangement_label(Arrangement a) { return rockfrac::arrangement_name(a); }

// For INSTANTIATE_TEST_SUITE_P: the arrangement's name as the test name's suffix.
inline std::string arrangement_name(const ::testing::TestParamInfo<Arrangement>& info) {
  return arrangement_label(info.param);
}

// Every arrangement, for the tests that run on each:
//   INSTANTIATE_TEST_SUITE_P(Arrangements, Suite, every_arrangement(), arrangement_name);
inline auto every_arrangement() {
  return ::testing::Values(Arrangement::square, Arrangement::hexagonal, Arrangement::blue_noise);
}

// A small polycrystalline N1 of width x height [m] on `arrangement`: grains of 2-3 mm (about
// 150 in 20 x 40 mm) and a 3 % fraction tolerance, which so few grains can meet.
inline SimulationConfig small_polycrystal(Arrangement arrangement, SampleShape shape,
                                          double width, double height) {
  SimulationConfig c;
  c.lattice.width = width;
  c.lattice.height = height;
  c.lattice.arrangement = arrangement;
  c.polycrystal.min_seed_distance = 2e-3;
  c.polycrystal.max_seed_distance = 3e-3;
  c.polycrystal.fraction_tolerance = 0.03;
  c.sample.shape = shape;
  return c;
}

}  // namespace rockfrac::testing
