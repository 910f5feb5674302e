// The kernel-gradient correction (solver.kernel_correction) and the artificial stress
// (solver.artificial_stress) of docs/discretisation.md: the correction matrix and its fallback
// where M is nearly singular, the conservation properties of each option's semi-discrete
// equations, and the tensile instability of a stretched plate with and without the artificial
// stress.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "engine/kernel_correction.h"
#include "engine/stages.h"
#include "tests/engine/engine_fixtures.h"

namespace rockfrac {
namespace {

const char* correction_label(KernelCorrection k) {
  switch (k) {
    case KernelCorrection::none:
      return "none";
    case KernelCorrection::randles_libersky:
      return "randles_libersky";
    case KernelCorrection::bonet_lok:
      return "bonet_lok";
  }
  return "?";
}

// --- The correction matrix alone.

TEST(KernelCorrection, CorrectionIsTheInverseTransposeOfAFullM) {
  const Matrix2 c = gradient_correction(1.2, 0.1, 0.3, 0.8);  // lambda_min ~ 0.7
  // M C^T = I
  EXPECT_NEAR(1.2 * c.xx + 0.1 * c.xy, 1.0, 1e-15);
  EXPECT_NEAR(1.2 * c.yx + 0.1 * c.yy, 0.0, 1e-15);
  EXPECT_NEAR(0.3 * c.xx + 0.8 * c.xy, 0.0, 1e-15);
  EXPECT_NEAR(0.3 * c.yx + 0.8 * c.yy, 1.0, 1e-15);
}

// A particle with no neighbours (M = 0), with neighbours on one line (rank 1: a one-particle
// ligament, two fragments) or with a non-finite M keeps the uncorrected gradient (C = I); just
// above the fallback the correction is blended, continuously, towards M^-T.
TEST(KernelCorrection, NearlySingularMFallsBackToTheIdentityContinuously) {
  auto is_identity = [](const Matrix2& c) {
    return c.xx == 1.0 && c.xy == 0.0 && c.yx == 0.0 && c.yy == 1.0;
  };
  EXPECT_TRUE(is_identity(gradient_correction(0, 0, 0, 0)));
  EXPECT_TRUE(is_identity(gradient_correction(0.6, 0.0, 0.0, 0.0)));  // neighbours along x only
  EXPECT_TRUE(is_identity(gradient_correction(0.3, 0.3, 0.3, 0.3)));  // along the diagonal
  EXPECT_TRUE(is_identity(gradient_correction(NAN, 0, 0, 1)));
  EXPECT_TRUE(is_identity(gradient_correction(1.0, 0.0, 0.0, 0.99 * kCorrectionNoneBelow)));
  // halfway between the thresholds: C_yy = 1 + (1/lambda - 1) / 2
  const double mid = 0.5 * (kCorrectionNoneBelow + kCorrectionFullFrom);
  EXPECT_NEAR(gradient_correction(1.0, 0.0, 0.0, mid).yy, 1.0 + 0.5 * (1.0 / mid - 1.0), 1e-12);
  // continuous at both thresholds
  const double e = 1e-9;
  EXPECT_NEAR(gradient_correction(1.0, 0.0, 0.0, kCorrectionNoneBelow + e).yy, 1.0, 1e-6);
  EXPECT_NEAR(gradient_correction(1.0, 0.0, 0.0, kCorrectionFullFrom - e).yy,
              1.0 / kCorrectionFullFrom, 1e-6);
  EXPECT_EQ(gradient_correction(1.0, 0.0, 0.0, kCorrectionFullFrom).yy,
            1.0 / kCorrectionFullFrom);
}

// The artificial stress is -epsilon times the tensile principal part of sigma / rho^2.
TEST(ArtificialStress, IsTheTensilePrincipalPartTimesMinusEpsilon) {
  double rxx, ryy, rxy;
  artificial_stress(0.3, 2.0, -1.0, 0.0, rxx, ryy, rxy);  // tension along x only
  EXPECT_DOUBLE_EQ(rxx, -0.6);
  EXPECT_DOUBLE_EQ(ryy, 0.0);
  EXPECT_DOUBLE_EQ(rxy, 0.0);
  artificial_stress(0.3, -2.0, -1.0, 0.5, rxx, ryy, rxy);  // all compressive: off
  EXPECT_EQ(rxx, 0.0);
  EXPECT_EQ(ryy, 0.0);
  EXPECT_EQ(rxy, 0.0);
  artificial_stress(0.5, 3.0, 3.0, 0.0, rxx, ryy, rxy);  // isotropic tension
  EXPECT_DOUBLE_EQ(rxx, -1.5);
  EXPECT_DOUBLE_EQ(ryy, -1.5);
  // pure shear s: principal values +-s on the diagonals, R = -eps s/2 (1 1; 1 1)
  artificial_stress(1.0, 0.0, 0.0, 2.0, rxx, ryy, rxy);
  EXPECT_NEAR(rxx, -1.0, 1e-15);
  EXPECT_NEAR(ryy, -1.0, 1e-15);
  EXPECT_NEAR(rxy, -1.0, 1e-15);
}

// --- The semi-discrete equations of each option.

// A free homogeneous elastic disc (D = 10 mm, h = 1.3 dx, dx = 0.4 mm: a round edge, no
// corner, so every M_i is far from singular) with random velocities and random stresses.
testing::Simulation random_free_disc(KernelCorrection k, double artificial_stress) {
  SimulationConfig c = testing::homogeneous_config(SampleShape::disc, LoadingTest::none);
  c.lattice.width = 12e-3;
  c.lattice.height = 12e-3;
  c.sample.disc_diameter = 10e-3;
  c.sample.disc_centre = {6e-3, 6e-3};
  c.solver.smoothing_length_ratio = 1.3;
  c.solver.kernel_correction = k;
  c.solver.artificial_stress = artificial_stress;
  c.solver.smoothing = 0.0;
  testing::Simulation sim(c);
  std::mt19937_64 rng(7);
  auto uniform = [&] { return 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0; };
  State& s = sim.state;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx[i] = uniform();
    s.vy[i] = uniform();
    s.sxx[i] = 50e6 * uniform();  // +-50 MPa: tension and compression
    s.syy[i] = 50e6 * uniform();
    s.sxy[i] = 20e6 * uniform();
  }
  return sim;
}

struct Balances {
  double force, torque, power;  // relative to sum |m a|, sum |x| |m a|, sum |m v . a| + |m de|
};

// The first step's rates (Q* = Q^0): net force, torque about the origin and power
// sum m (v . a + de/dt) of the pair sums, each relative to the sum of its terms' magnitudes.
Balances pair_sum_balances(testing::Simulation& sim) {
  const Model& m = sim.model;
  State& s = sim.state;
  Scratch& w = sim.scratch;
  stages::predict_to_full_step(m, s, w);
  stages::make_wall_ghosts(m, s, w);
  stages::find_pair_neighbours(m, w);
  stages::sum_pair_interactions(m, s, w);
  double fx = 0, fy = 0, fscale = 0, torque = 0, tscale = 0, power = 0, pscale = 0;
  for (int i = 0; i < m.particle_count; ++i) {
    const double ax = m.mass[i] * s.rate_vx[i], ay = m.mass[i] * s.rate_vy[i];
    fx += ax, fy += ay, fscale += std::hypot(ax, ay);
    torque += s.x[i] * ay - s.y[i] * ax;
    tscale += std::hypot(s.x[i], s.y[i]) * std::hypot(ax, ay);
    const double kinetic = s.vx[i] * ax + s.vy[i] * ay, internal = m.mass[i] * s.rate_e[i];
    power += kinetic + internal;
    pscale += std::abs(kinetic) + std::abs(internal);
  }
  return {std::hypot(fx, fy) / fscale, std::abs(torque) / tscale, std::abs(power) / pscale};
}

// Every option's pair forces are antisymmetric (linear momentum to rounding) and its energy
// equation is the exact counterpart of its momentum equation (total energy to rounding);
// bonet_lok also conserves angular momentum, which the paper's form does not.
TEST(KernelCorrection, EachOptionConservesMomentumAndEnergyBonetLokAlsoAngularMomentum) {
  for (KernelCorrection k :
       {KernelCorrection::none, KernelCorrection::randles_libersky, KernelCorrection::bonet_lok})
    for (double as : {0.0, 0.3}) {
      testing::Simulation sim = random_free_disc(k, as);
      const Balances b = pair_sum_balances(sim);
      std::printf("[measured] %s, artificial stress %.1f: |sum F| %.1e, |sum x x F| %.1e, "
                  "|sum power| %.1e (relative)\n",
                  correction_label(k), as, b.force, b.torque, b.power);
      EXPECT_LT(b.force, 1e-13) << correction_label(k) << " " << as;
      EXPECT_LT(b.power, 1e-13) << correction_label(k) << " " << as;
      if (k == KernelCorrection::bonet_lok && as == 0.0) {
        EXPECT_LT(b.torque, 1e-13);
      }
      if (k == KernelCorrection::none) {
        EXPECT_GT(b.torque, 1e-6);  // the test can tell
      }
    }
}

// The same free disc over 500 steps (smoothing off): linear momentum to rounding for every
// option; the angular momentum drift of bonet_lok is rounding, that of the paper's form not.
TEST(KernelCorrection, AngularMomentumOverManySteps) {
  double drift[2];
  int k = 0;
  for (KernelCorrection c : {KernelCorrection::none, KernelCorrection::bonet_lok}) {
    testing::Simulation sim = random_free_disc(c, 0.0);
    const double l0 = angular_momentum(sim.model, sim.state);
    const auto p0 = linear_momentum(sim.model, sim.state);
    double lscale = 0, pscale = 0;
    for (int i = 0; i < sim.model.particle_count; ++i) {
      const double v = std::hypot(sim.state.vx[i], sim.state.vy[i]);
      lscale += sim.model.mass[i] * std::hypot(sim.state.x[i], sim.state.y[i]) * v;
      pscale += sim.model.mass[i] * v;
    }
    sim.run(500);
    const auto p1 = linear_momentum(sim.model, sim.state);
    drift[k++] = std::abs(angular_momentum(sim.model, sim.state) - l0) / lscale;
    EXPECT_LT(std::hypot(p1[0] - p0[0], p1[1] - p0[1]) / pscale, 1e-12) << correction_label(c);
  }
  std::printf("[measured] angular momentum drift over 500 steps: none %.2e, bonet_lok %.2e\n",
              drift[0], drift[1]);
  EXPECT_LT(drift[1], 1e-12);
  EXPECT_GT(drift[0], 100 * drift[1]);
}

// A body with particles whose M is singular: a free row of single particles (neighbours on one
// line) beside a 4 x 4 mm square, and one isolated particle. bonet_lok and randles_libersky fall
// back to the uncorrected gradient there and stay finite over 200 steps of a stretching field.
TEST(KernelCorrection, ParticlesWithSingularMStayFinite) {
  for (KernelCorrection k : {KernelCorrection::randles_libersky, KernelCorrection::bonet_lok}) {
    SimulationConfig c = testing::homogeneous_config(SampleShape::n1, LoadingTest::none);
    c.lattice.width = 4e-3;
    c.lattice.height = 4e-3;
    c.solver.smoothing_length_ratio = 1.3;
    c.solver.kernel_correction = k;
    Specimen specimen = build_specimen(c);
    const double dx = c.lattice.spacing;
    auto add_particle = [&](double x, double y) {
      specimen.x.push_back(x);
      specimen.y.push_back(y);
      specimen.lattice_index.push_back(-1);
      specimen.mineral.push_back(specimen.mineral.front());
      specimen.grain.push_back(-1);
      specimen.strength_scale.push_back(1.0);
      specimen.modulus_scale.push_back(1.0);
    };
    for (int q = 0; q < 8; ++q) add_particle((q + 0.5) * dx, 7e-3);  // a row 3 mm above
    add_particle(20e-3, 20e-3);                                          // isolated
    const Model model = build_model(c, specimen);
    State state = initial_state(model);
    Scratch scratch = make_scratch(model);
    for (std::size_t i = 0; i < state.size(); ++i) {
      state.vx[i] = 50.0 * state.x[i];  // [m/s]: a stretching field, 50 /s
      state.vy[i] = -20.0 * state.y[i];
    }
    for (int n = 0; n < 200; ++n) step(model, state, scratch);
    int fallback = 0;
    for (int i = 0; i < model.particle_count; ++i) {
      ASSERT_TRUE(std::isfinite(state.vx[i]) && std::isfinite(state.sxx[i]));
      const Scratch& w = scratch;
      if (k == KernelCorrection::bonet_lok && w.cxx[i] == 1.0 && w.cxy[i] == 0.0 &&
          w.cyx[i] == 0.0 && w.cyy[i] == 1.0)
        ++fallback;
    }
    if (k == KernelCorrection::bonet_lok) {
      EXPECT_GE(fallback, 9);  // the row and the isolated one
    }
  }
}

// --- The tensile instability (Swegle, Hicks and Attaway 1995; Gray, Monaghan and Swift 2001).

// A homogeneous elastic plate held by its grips (loading.test = tension, 8 x 8 mm, dx = 0.4
// mm, h = 1.3 dx) in a uniform uniaxial tension sigma_yy = 2 GPa (the lateral edges free, so
// it is in equilibrium), with a random velocity perturbation of 1 mm/s; smallest distance
// between two particles after `steps` steps, in dx.
double closest_pair_after(double artificial_stress, int steps) {
  SimulationConfig c = testing::homogeneous_config(SampleShape::rectangle, LoadingTest::tension);
  c.sample.rectangle_width = 8e-3;
  c.sample.rectangle_height = 8e-3;
  c.lattice.width = 8e-3;
  c.lattice.height = 8e-3;
  c.solver.smoothing_length_ratio = 1.3;
  c.solver.artificial_stress = artificial_stress;
  c.loading.strain_rate = 1e-6;  // the grips hold still
  testing::Simulation sim(c);
  std::mt19937_64 rng(3);
  auto uniform = [&] { return 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0; };
  for (std::size_t i = 0; i < sim.state.size(); ++i) {
    sim.state.syy[i] = 2e9;
    sim.state.vx[i] = 1e-3 * uniform();
    sim.state.vy[i] = 1e-3 * uniform();
  }
  sim.run(steps);
  const State& s = sim.state;
  double closest2 = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      closest2 = std::min(closest2, (s.x[i] - s.x[j]) * (s.x[i] - s.x[j]) +
                                        (s.y[i] - s.y[j]) * (s.y[i] - s.y[j]));
  return std::sqrt(closest2) / sim.model.spacing;
}

TEST(ArtificialStress, StretchedPlateClumpsWithoutItAndStaysRegularWithIt) {
  const int steps = 1500;
  const double plain = closest_pair_after(0.0, steps);
  const double stabilised = closest_pair_after(0.3, steps);
  std::printf("[measured] stretched plate, %d steps: closest pair %.3f dx without, %.3f dx with "
              "artificial stress 0.3\n",
              steps, plain, stabilised);
  EXPECT_LT(plain, 0.7);        // clumped
  EXPECT_GT(stabilised, 0.95);  // the lattice spacing dx, stretched by sigma / E ~ 3 %
}

// The artificial stress is not free in a uniform tension: across any plane it carries the
// momentum flux of its pair terms besides sigma, so the grips of an elastic plate read a lower
// apparent modulus in tension (hexagonal, h = 1.3 dx, 16 x 20 mm at 50 /s); in compression
// (R = 0) nothing changes. Measured for docs/discretisation.md.
TEST(ArtificialStress, LowersTheApparentModulusInTension) {
  double slope[2];
  int k = 0;
  for (double as : {0.0, 0.3}) {
    SimulationConfig c = testing::homogeneous_config(SampleShape::rectangle, LoadingTest::tension);
    c.lattice.width = 16e-3;
    c.lattice.height = 24e-3;
    c.sample.rectangle_width = 16e-3;
    c.sample.rectangle_height = 20e-3;
    c.lattice.arrangement = Arrangement::hexagonal;
    c.solver.smoothing_length_ratio = 1.3;
    c.solver.artificial_stress = as;
    c.loading.strain_rate = 50.0;
    testing::Simulation sim(c);
    slope[k++] = testing::stress_strain_slope(sim, 2e-4, 1e-3) / sim.model.youngs_modulus[0];
  }
  std::printf("[measured] tension plate, hexagonal h = 1.3 dx: slope / E %.4f without, %.4f with "
              "artificial stress 0.3\n",
              slope[0], slope[1]);
  EXPECT_NEAR(slope[0], 1.0, 0.05);
  EXPECT_LT(slope[1], 0.95 * slope[0]);
}

}  // namespace
}  // namespace rockfrac
