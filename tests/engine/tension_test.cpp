// loading.test = tension (docs/discretisation.md): the platens move outwards and their mirror
// ghosts hold the end faces like glued grips with free lateral slip. The elastic slope of a
// homogeneous plate is Young's modulus, the load and the opening are positive; the first
// crack is at the tip of an edge notch (sample.notch_length); one weak particle
// (sample.weak_particle_strength_factor) is the first to damage.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/engine/engine_fixtures.h"

namespace rockfrac {
namespace {

// A homogeneous feldspar plate 16 mm wide, rows 7..27 mm of a 16 x 34 mm N1 (20 mm long,
// 1600 particles at dx = 0.4 mm), pulled at 50 /s.
SimulationConfig tension_plate(double rotation_degrees) {
  SimulationConfig c = testing::homogeneous_config(SampleShape::block, LoadingTest::tension);
  c.lattice.width = 16e-3;
  c.lattice.height = 34e-3;
  c.lattice.rotation_degrees = rotation_degrees;
  c.sample.block_y_min = 7e-3;
  c.sample.block_y_max = 27e-3;
  c.loading.strain_rate = 50.0;
  c.loading.ramp_time = 0.0;  // derived: two wave transits
  return c;
}

TEST(Tension, ElasticSlopeOfThePlateIsYoungsModulus) {
  for (const double degrees : {0.0, 30.0}) {
    testing::Simulation sim(tension_plate(degrees));
    const double slope = testing::stress_strain_slope(sim, 2e-4, 1e-3);
    const PlatenReading r = read_platens(sim.model, sim.scratch);
    const double E = sim.model.youngs_modulus[0];
    std::printf(
        "[measured] tension plate 16 x 20 mm, rotated %.0f deg: slope %.2f GPa, "
        "E = %.2f GPa, error %.2f%%\n",
        degrees, slope / 1e9, E / 1e9, 100 * (slope / E - 1));
    EXPECT_NEAR(slope / E, 1.0, 0.05) << degrees;  // measured +0.87 % and -4.38 %
    EXPECT_GT(r.force_top, 0.0);                   // the tensile load, positive at both grips
    EXPECT_GT(r.force_bottom, 0.0);
    EXPECT_GT(r.displacement, 0.0);  // the grips open
    EXPECT_NEAR(r.force_top / r.force_bottom, 1.0, 0.05);
  }
}

// Steps the damaging plate until a particle reaches D >= 0.99; returns its distance from
// (x, y) [m] (infinity if none cracked within max_steps).
double first_crack_distance_from(testing::Simulation& sim, double x, double y, int max_steps) {
  for (int n = 0; n < max_steps; ++n) {
    sim.run(1);
    for (int i = 0; i < sim.model.particle_count; ++i)
      if (sim.state.damage[i] >= 0.99) return std::hypot(sim.model.x0[i] - x, sim.model.y0[i] - y);
  }
  return INFINITY;
}

// A 2 mm edge notch from the left face at y = 15 mm: the first D >= 0.99 is at its tip, on the
// square lattice and rotated by 30 degrees (measured: 0.2 mm from the tip at 0 degrees).
TEST(Tension, CrackStartsAtTheNotchTip) {
  for (const double degrees : {0.0, 30.0}) {
    SimulationConfig c = tension_plate(degrees);
    c.solver.material = "utss_damage";
    c.sample.weak_particle_position = {5e-3, 15e-3};  // the notch height is its y
    c.sample.notch_length = 2e-3;
    testing::Simulation sim(c);
    const double distance = first_crack_distance_from(sim, 2e-3, 15e-3, 5000);
    std::printf(
        "[measured] notched tension plate rotated %.0f deg: first D >= 0.99 at %.2f mm "
        "from the notch tip, step %lld\n",
        degrees, distance * 1e3, static_cast<long long>(sim.state.step));
    EXPECT_LE(distance, 2.0 * c.lattice.spacing) << degrees;
  }
}

// One particle at half strength is the first to damage (D > 0), but in this homogeneous
// plate without scatter it only yields: the whole plate reaches sigma_t and the first
// D >= 0.99 comes at a grip row, 12 mm away (measured; docs/discretisation.md), which is why
// the tension scenarios use the notch.
TEST(Tension, WeakParticleIsTheFirstToDamage) {
  SimulationConfig c = tension_plate(0.0);
  c.solver.material = "utss_damage";
  c.sample.weak_particle_strength_factor = 0.5;
  c.sample.weak_particle_position = {5e-3, 15e-3};
  testing::Simulation sim(c);
  for (int n = 0; n < 2000; ++n) {
    sim.run(1);
    int damaged = -1;
    for (int i = 0; i < sim.model.particle_count && damaged < 0; ++i)
      if (sim.state.damage[i] > 0.0) damaged = i;
    if (damaged < 0) continue;
    EXPECT_NEAR(sim.model.x0[damaged], 5e-3, 0.5 * c.lattice.spacing);
    EXPECT_NEAR(sim.model.y0[damaged], 15e-3, 0.5 * c.lattice.spacing);
    return;
  }
  FAIL() << "no particle damaged in 2000 steps";
}

}  // namespace
}  // namespace rockfrac
