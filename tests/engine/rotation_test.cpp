// Acceptance 5 (issue 2): a pre-stressed square in rigid rotation keeps its principal
// stresses: the Jaumann terms of docs/engine.md §3.5 rotate the stress with the body.
//
// The kinematics are prescribed (rigid rotation about the centre, positions rotated exactly
// each step, velocities set to omega x r) and the solver's own stages compute the velocity
// gradient, the stress rate and the leap-frog update. A free dynamic body cannot be used:
// a uniform pre-stress is not in equilibrium with traction-free edges. Interior particles
// (more than 2h from the edge, where the kernel sums are complete) are checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/stages.h"
#include "tests/engine/engine_fixtures.h"

namespace rockfrac {
namespace {

struct Principal {
  double s1, s2;
};
Principal principal(double sxx, double syy, double sxy) {
  const double mean = 0.5 * (sxx + syy), r = std::hypot(0.5 * (sxx - syy), sxy);
  return {mean + r, mean - r};
}

TEST(JaumannRate, PrestressedSquareInRigidRotationKeepsItsPrincipalStresses) {
  SimulationConfig c = testing::homogeneous_config(SampleShape::rectangle, LoadingTest::none);
  c.sample.rectangle_width = 10e-3;
  c.sample.rectangle_height = 10e-3;
  c.solver.smoothing = 0.0;
  testing::Simulation sim(c);
  Model& m = sim.model;
  State& s = sim.state;
  const double xc = 0.5 * (m.sample_extent.x_min + m.sample_extent.x_max);
  const double yc = 0.5 * (m.sample_extent.y_min + m.sample_extent.y_max);
  // Principal stresses 10 MPa and -20 MPa with axes at 30 degrees.
  const double s1 = 10e6, s2 = -20e6, a = std::numbers::pi / 6;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.sxx[i] = s1 * std::cos(a) * std::cos(a) + s2 * std::sin(a) * std::sin(a);
    s.syy[i] = s1 * std::sin(a) * std::sin(a) + s2 * std::cos(a) * std::cos(a);
    s.sxy[i] = (s1 - s2) * std::sin(a) * std::cos(a);
  }
  const double omega = 1e5;  // [rad/s]: edge speed 500 m/s << c; a quarter turn in ~860 steps
  const int steps = static_cast<int>(std::ceil(0.5 * std::numbers::pi / omega / m.dt));
  auto set_rigid_velocity = [&](std::vector<double>& vx, std::vector<double>& vy) {
    for (int i = 0; i < m.particle_count; ++i) {
      vx[i] = -omega * (s.y[i] - yc);
      vy[i] = omega * (s.x[i] - xc);
    }
  };
  for (int k = 0; k < steps; ++k) {
    stages::predict_to_full_step(m, s, sim.scratch);
    set_rigid_velocity(sim.scratch.pair.vx, sim.scratch.pair.vy);
    stages::find_pair_neighbours(m, sim.scratch);
    stages::sum_pair_interactions(m, s, sim.scratch);
    stages::compute_stress_rate(m, s, sim.scratch);
    stages::correct_to_half_step(m, s);
    const double turn = omega * m.dt;  // exact rigid rotation of the positions
    for (int i = 0; i < m.particle_count; ++i) {
      const double dx = s.x[i] - xc, dy = s.y[i] - yc;
      s.x[i] = xc + std::cos(turn) * dx - std::sin(turn) * dy;
      s.y[i] = yc + std::sin(turn) * dx + std::cos(turn) * dy;
    }
    s.time += m.dt;
    ++s.step;
  }
  ASSERT_GE(omega * s.time, 0.5 * std::numbers::pi);
  int checked = 0;
  double worst = 0.0;
  for (int i = 0; i < m.particle_count; ++i) {
    if (std::abs(m.x0[i] - xc) > 5e-3 - 2.5 * m.smoothing_length ||
        std::abs(m.y0[i] - yc) > 5e-3 - 2.5 * m.smoothing_length)
      continue;  // incomplete kernel support near the edge
    const Principal p = principal(s.sxx[i], s.syy[i], s.sxy[i]);
    EXPECT_NEAR(p.s1 / s1, 1.0, 0.01);
    EXPECT_NEAR(p.s2 / s2, 1.0, 0.01);
    worst = std::max({worst, std::abs(p.s1 / s1 - 1), std::abs(p.s2 / s2 - 1)});
    ++checked;
  }
  std::printf("[measured] %d interior particles, largest principal-stress error %.3e\n",
              checked, worst);
  EXPECT_GT(checked, 200);
}

}  // namespace
}  // namespace rockfrac
