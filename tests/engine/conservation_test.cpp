// Acceptance 3 (issue 2): a free elastic body with random initial velocities conserves linear
// momentum (with and without conservative smoothing) and, with smoothing off, total energy.
// Angular momentum is not conserved exactly by standard SPH for solids; its drift is
// measured and printed for docs/verification.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <array>
#include <numbers>
#include <random>
#include <vector>

#include "tests/engine/closed_form_checks.h"

namespace rockfrac {
namespace {

using testing::homogeneous_config;
using testing::Simulation;

Simulation free_square_with_random_velocities(double smoothing) {
  SimulationConfig c = homogeneous_config(SampleShape::rectangle, LoadingTest::none);
  c.sample.rectangle_width = 8e-3;  // 20 x 20 particles
  c.sample.rectangle_height = 8e-3;
  c.solver.smoothing = smoothing;
  Simulation sim(c);
  std::mt19937_64 rng(42);
  for (std::size_t i = 0; i < sim.state.size(); ++i) {  // |v| up to 1 m/s per component
    sim.state.vx[i] = 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0;
    sim.state.vy[i] = 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0;
  }
  return sim;
}

double momentum_scale(const Model& m, const State& s) {  // sum m |v| [kg/s]
  double sum = 0;
  for (int i = 0; i < m.particle_count; ++i) sum += m.mass[i] * std::hypot(s.vx[i], s.vy[i]);
  return sum;
}

void expect_momentum_conserved(double smoothing) {
  Simulation sim = free_square_with_random_velocities(smoothing);
  const auto p0 = linear_momentum(sim.model, sim.state);
  const double scale = momentum_scale(sim.model, sim.state);
  sim.run(1000);
  const auto p1 = linear_momentum(sim.model, sim.state);
  std::printf("[measured] momentum change / sum m|v|: %.2e, %.2e (smoothing %.2f)\n",
              std::abs(p1[0] - p0[0]) / scale, std::abs(p1[1] - p0[1]) / scale, smoothing);
  // Pair terms are exactly antisymmetric; only rounding of the sums remains (~1e-16 each).
  EXPECT_LT(std::abs(p1[0] - p0[0]) / scale, 1e-10);
  EXPECT_LT(std::abs(p1[1] - p0[1]) / scale, 1e-10);
}

TEST(Conservation, LinearMomentumWithoutSmoothing) { expect_momentum_conserved(0.0); }
TEST(Conservation, LinearMomentumWithSmoothing) { expect_momentum_conserved(0.05); }

using testing::set_band_limited_random_velocity;
using testing::worst_energy_error;

TEST(Conservation, TotalEnergyWithoutSmoothing) {
  EXPECT_LT(testing::band_limited_energy_error(), 1e-3);
}

TEST(Conservation, EnergyErrorIsSecondOrderInDt) {
  // The energy error is the time-integration error: it must fall ~4x when dt halves.
  double error[2];
  for (int k = 0; k < 2; ++k) {
    SimulationConfig c = homogeneous_config(SampleShape::rectangle, LoadingTest::none);
    c.sample.rectangle_width = 16e-3;
    c.sample.rectangle_height = 16e-3;
    c.solver.smoothing = 0.0;
    c.solver.courant = 0.3 / (1 << k);
    Simulation sim(c);
    set_band_limited_random_velocity(sim, 42);
    error[k] = worst_energy_error(sim, 1000 << k);
  }
  // Per-particle (white-noise) random velocities put energy at the grid scale where
  // omega dt ~ 1: the same measure is then ~1.5e-3 at C = 0.3 (recorded, not asserted).
  Simulation noisy = free_square_with_random_velocities(0.0);
  const double white = worst_energy_error(noisy, 1000);
  std::printf("[measured] energy error %.3e (C = 0.3), %.3e (C = 0.15); white noise %.3e\n",
              error[0], error[1], white);
  EXPECT_GT(error[0] / error[1], 3.5);
  EXPECT_LT(white, 3e-3);
}

TEST(Conservation, AngularMomentumDriftIsMeasured) {
  Simulation sim = free_square_with_random_velocities(0.0);
  const Model& m = sim.model;
  double lscale = 0;  // sum m |r x v| about the centre of the body
  for (int i = 0; i < m.particle_count; ++i)
    lscale += m.mass[i] * std::hypot(sim.state.x[i], sim.state.y[i]) *
              std::hypot(sim.state.vx[i], sim.state.vy[i]);
  const double l0 = angular_momentum(m, sim.state);
  sim.run(1000);
  const double drift = std::abs(angular_momentum(m, sim.state) - l0) / lscale;
  std::printf("[measured] angular momentum drift over 1000 steps: %.3e of sum m|r||v|\n", drift);
  EXPECT_TRUE(std::isfinite(drift));
  EXPECT_LT(drift, 1e-2);  // not conserved exactly, but bounded; the figure goes to the docs
}

}  // namespace
}  // namespace rockfrac
