// Acceptance 8 (issue 2): particle counts of N1 and its two cut samples (docs/specimen.md §1, §7).
#include <gtest/gtest.h>

#include "engine/specimen/lattice.h"
#include "engine/specimen/specimen.h"

namespace rockfrac {
namespace {

std::size_t count_for(SampleShape shape) {
  SimulationConfig c;
  c.polycrystal.enabled = false;
  c.sample.shape = shape;
  return build_specimen(c).size();
}

TEST(SpecimenCounts, N1DiscAndBlockHaveThePapersParticleCounts) {
  EXPECT_EQ(count_for(SampleShape::n1), 31250u);     // 125 x 250 [P]
  EXPECT_EQ(count_for(SampleShape::disc), 12281u);   // centre (25.0, 50.2) mm [P count]
  EXPECT_EQ(count_for(SampleShape::block), 9375u);   // 125 x 75 [P count]
}

TEST(SpecimenCounts, DiscCentredOnTheN1MidpointWouldGive12270) {
  SimulationConfig c;
  c.polycrystal.enabled = false;
  c.sample.disc_centre = {25.0e-3, 50.0e-3};  // docs/specimen.md §7: why (25.0, 50.2) is used
  EXPECT_EQ(build_specimen(c).size(), 12270u);
}

}  // namespace
}  // namespace rockfrac
