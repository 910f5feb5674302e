// The three Brazilian contacts (docs/engine.md §5.9, issue 11): the flat platens on the round
// disc, the ISRM curved jaws and the flattened disc. Each builds, loads an elastic homogeneous
// disc with positive and equal forces on both jaws, and meets the disc over the designed contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/jaws.h"
#include "tests/engine/engine_fixtures.h"

namespace rockfrac {
namespace {

using testing::homogeneous_config;
using testing::Simulation;

constexpr double kPi = std::numbers::pi;

SimulationConfig disc_with(BrazilianContact contact) {
  SimulationConfig c = homogeneous_config(SampleShape::disc, LoadingTest::brazilian);
  c.loading.strain_rate = 10.0;
  c.loading.brazilian_contact = contact;
  return c;
}

// Steps until the nominal strain passes `strain`; returns the last platen reading.
PlatenReading load_to(Simulation& sim, double strain) {
  PlatenReading r;
  do {
    sim.run(1);
    r = read_platens(sim.model, sim.scratch);
  } while (r.nominal_strain < strain);
  return r;
}

// Width of the contact with platen `wall`: the x span of the particles that carry a share of
// its force, plus dx (each stands for a dx wide strip) [m].
double contact_width(const Simulation& sim, int wall) {
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < sim.model.particle_count; ++i)
    if (sim.scratch.wall_fy[wall][i] != 0.0) {
      lo = std::min(lo, sim.state.x[i]);
      hi = std::max(hi, sim.state.x[i]);
    }
  return hi >= lo ? hi - lo + sim.model.spacing : 0.0;
}

// Width of the contact with curved jaw `wall`: the x span of the particles whose ghost in it has
// a positive contact weight (engine/jaws.h contact_weight), plus dx [m].
double jaw_contact_width(const Simulation& sim, int wall) {
  const int n = sim.model.particle_count;
  double lo = INFINITY, hi = -INFINITY;
  for (const int g : sim.scratch.ghosts.active)
    if ((g - n) % 2 == wall && sim.scratch.pair.mass[g] > 0.0) {
      const int i = (g - n) / 2;
      lo = std::min(lo, sim.state.x[i]);
      hi = std::max(hi, sim.state.x[i]);
    }
  return hi >= lo ? hi - lo + sim.model.spacing : 0.0;
}

// Width of the outermost row of the reference disc at its top (y within dx/2 of y_max) [m].
double top_row_width(const Model& m) {
  int count = 0;
  for (int i = 0; i < m.particle_count; ++i)
    count += m.y0[i] > m.sample_extent.y_max - 0.5 * m.spacing;
  return count * m.spacing;
}

TEST(BrazilianContact, FlatPlatensTouchTheLatticeDiscAlongItsTopRow) {
  const SimulationConfig c = disc_with(BrazilianContact::flat);
  const Model m = build_model(c, build_specimen(c));
  EXPECT_FALSE(m.platens.curved);
  EXPECT_EQ(m.strength_factor, 1.0);
  // docs/reproduction.md: a top row of 15 particles, 5.6 mm between its outer centres and 6.0 mm
  // wide, a loading arc of 2 asin(3.0 / 25) = 13.8 degrees
  EXPECT_NEAR(top_row_width(m), 6.0e-3, 1e-9);
}

TEST(BrazilianContact, FlattenedDiscHasFlatsOfTheDesignedLoadingAngle) {
  for (const double design : {20.0, 30.0}) {
    SimulationConfig c = disc_with(BrazilianContact::flattened);
    c.loading.flat_loading_angle_degrees = design;
    const Model m = build_model(c, build_specimen(c));
    const double radius = 0.5 * c.sample.disc_diameter, alpha = 0.5 * design * kPi / 180;
    // the flat: 2 R sin(alpha) wide at R cos(alpha) from the centre, within one dx
    const double angle = 2 * std::asin(0.5 * top_row_width(m) / radius) * 180 / kPi;
    const double plane_offset = m.platens.start_y[0] - c.sample.disc_centre[1];
    std::printf(
        "[measured] 2 alpha = %.0f deg: flat %.2f mm (design %.2f), angle %.2f deg, "
        "plane %.2f mm from the centre (design %.2f), %d particles\n",
        design, 1e3 * top_row_width(m), 2e3 * radius * std::sin(alpha), angle, 1e3 * plane_offset,
        1e3 * radius * std::cos(alpha), m.particle_count);
    EXPECT_NEAR(top_row_width(m), 2 * radius * std::sin(alpha), m.spacing);
    EXPECT_NEAR(plane_offset, radius * std::cos(alpha), m.spacing);
    // the two flats are symmetric about the centre
    EXPECT_NEAR(c.sample.disc_centre[1] - m.platens.start_y[1], plane_offset, 1e-9);
  }
}

TEST(BrazilianContact, FlattenedDiscStrengthFactorIsWangEtAl) {
  SimulationConfig c = disc_with(BrazilianContact::flattened);
  const Model m = build_model(c, build_specimen(c));
  // k(10 degrees) = (2 cos^3 a + cos a + sin a / a)^2 / (8 (cos a + sin a / a)) a / sin a
  EXPECT_NEAR(m.strength_factor, 0.9603, 1e-4);
  c.loading.flat_loading_angle_degrees = 1e-3;  // k -> 1 for a vanishing flat
  EXPECT_NEAR(build_model(c, build_specimen(c)).strength_factor, 1.0, 1e-6);
}

TEST(BrazilianContact, CurvedJawsAndFlattenedNeedTheBrazilianDisc) {
  SimulationConfig c = homogeneous_config(SampleShape::block, LoadingTest::ucs);
  c.loading.brazilian_contact = BrazilianContact::curved_jaws;
  EXPECT_THROW(build_model(c, build_specimen(c)), std::invalid_argument);
}

TEST(BrazilianContact, JawGhostIsTheMirrorImageAcrossTheCircle) {
  const jaws::JawCircle jaw{0.0, 0.0, 1.0, 0};
  // a particle 0.1 inside the wall at 30 degrees from the apex, moving outwards at 1 m/s
  const double a = 30 * kPi / 180, nx = std::sin(a), ny = std::cos(a);
  const jaws::Mirror g =
      jaws::mirror_in_jaw(jaw, false, -0.5, 0.9 * nx, 0.9 * ny, nx, ny - 0.5, 1.0, 2.0, 0.0);
  EXPECT_NEAR(g.x, 1.1 * nx, 1e-12);
  EXPECT_NEAR(g.y, 1.1 * ny, 1e-12);
  // normal velocity relative to the jaw reversed, the jaw's own velocity kept
  EXPECT_NEAR(g.vx, -nx, 1e-12);
  EXPECT_NEAR(g.vy, -ny - 0.5, 1e-12);
  // a reflection keeps the invariants of the stress: trace and determinant
  EXPECT_NEAR(g.sxx + g.syy, 3.0, 1e-12);
  EXPECT_NEAR(g.sxx * g.syy - g.sxy * g.sxy, 2.0, 1e-12);
  // at the apex it is the flat platen's ghost (docs/engine.md §5.4): (sxx, syy, -sxy)
  const jaws::Mirror apex = jaws::mirror_in_jaw(jaw, false, 0.0, 0.0, 0.9, 0.3, 0.2, 1.0, 2.0, 0.5);
  EXPECT_NEAR(apex.y, 1.1, 1e-12);
  EXPECT_NEAR(apex.vx, 0.3, 1e-12);
  EXPECT_NEAR(apex.vy, -0.2, 1e-12);
  EXPECT_NEAR(apex.sxx, 1.0, 1e-12);
  EXPECT_NEAR(apex.syy, 2.0, 1e-12);
  EXPECT_NEAR(apex.sxy, -0.5, 1e-12);
}

// Loads each contact to the same nominal strain: both forces positive, equal within 5 %, the
// centre stress near the closed form, and the contact where it is designed to be.
TEST(BrazilianContact, EachContactLoadsTheDiscSymmetrically) {
  for (const BrazilianContact contact :
       {BrazilianContact::flat, BrazilianContact::curved_jaws, BrazilianContact::flattened}) {
    Simulation sim(disc_with(contact));
    const PlatenReading r = load_to(sim, 3e-4);  // 10 wave transits in, after the ramp
    const bool curved = contact == BrazilianContact::curved_jaws;
    const double top = curved ? jaw_contact_width(sim, 0) : contact_width(sim, 0);
    const double bottom = curved ? jaw_contact_width(sim, 1) : contact_width(sim, 1);
    std::printf(
        "[measured] contact %d: P_top %.4g N/m, P_bot %.4g N/m, ratio %.4f, contact "
        "width top %.2f mm, bottom %.2f mm\n",
        static_cast<int>(contact), r.force_top, r.force_bottom, r.force_top / r.force_bottom,
        1e3 * top, 1e3 * bottom);
    EXPECT_GT(r.force_top, 0.0);
    EXPECT_GT(r.force_bottom, 0.0);
    EXPECT_NEAR(r.force_top / r.force_bottom, 1.0, 0.05);
    EXPECT_NEAR(top, bottom, 0.1 * sim.model.spacing);
    if (curved) {
      // The jaws hold the particles whose dx/2 reaches them (engine/jaws.h contact_weight). At
      // least the Hertz width of a disc in a rigid concave groove (plane stress:
      // b = sqrt(4 P R* / (pi E)), R* = R R_j / (R_j - R) = 3 R), at most the ISRM arc at
      // failure (about 10 degrees; here 15: 2 R sin 7.5 = 6.5 mm). At dx = 0.4 mm the lattice
      // disc's top row is a 6 mm facet, and a 1.5 R jaw sinks only 0.12 mm over it, less than
      // dx/2: the whole facet touches.
      const double radius = 25e-3, r_star = 3 * radius, E = sim.model.youngs_modulus[0];
      const double b = std::sqrt(4 * r.force_average * r_star / (kPi * E));
      std::printf("[measured] curved jaws: contact %.2f mm, Hertz 2b = %.2f mm\n", 1e3 * top,
                  2e3 * b);
      EXPECT_GE(top, 2 * b);
      EXPECT_LE(top, 2 * radius * std::sin(7.5 * kPi / 180));
    } else {
      // the flat platens touch the top row of the disc (5.6 mm) or the flat (8.4 mm)
      EXPECT_NEAR(top, top_row_width(sim.model), 0.1 * sim.model.spacing);
    }
  }
}

}  // namespace
}  // namespace rockfrac
