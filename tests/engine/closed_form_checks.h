// The closed-form checks of docs/verification.md (issue 2, checks 3-7) as functions, so that
// each runs both as its own test and with every pair-sum option of docs/discretisation.md on
// (kernel_option_checks_test.cpp). Each prints its [measured] line.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "engine/stages.h"
#include "tests/engine/engine_fixtures.h"

namespace rockfrac::testing {

// Time of the maximum of a sampled series, refined by a parabola through the top 3 samples.
inline double peak_time(const std::vector<double>& t, const std::vector<double>& v) {
  std::size_t k = 1;
  for (std::size_t i = 1; i + 1 < v.size(); ++i)
    if (v[i] > v[k]) k = i;
  const double a = v[k - 1], b = v[k], c = v[k + 1];
  const double shift = 0.5 * (a - c) / (a - 2 * b + c);
  return t[k] + shift * (t[k + 1] - t[k]);
}

// The strip of check 4: its width and the lattice spacing (0: the check's 0.4 mm).
struct PulseStrip {
  double width = 8e-3;
  double spacing = 0.0;
};

// Check 4: measured pulse speed over sqrt(E/rho), minus 1, at smoothing length h = ratio dx, in
// a strip 200 mm long (the check's 8 mm wide at 0.4 mm unless given).
inline double pulse_speed_error(double smoothing_length_ratio, const PairOptions& options = {},
                                const PulseStrip& strip = {}) {
  SimulationConfig c = homogeneous_config(SampleShape::rectangle, LoadingTest::none);
  c.solver.smoothing_length_ratio = smoothing_length_ratio;
  options.apply(c);
  if (strip.spacing > 0.0) c.lattice.spacing = strip.spacing;
  // 500 x 20 particles, 200 x 8 mm: the pulse (sigma = 8 mm) is set up as a bar's simple wave.
  // Narrower strips are slower, because more of their particles sit within 2h of a free edge
  // where the kernel is truncated; wider ones are faster, because a strip as wide as the pulse
  // is long no longer contracts freely across and the pulse runs towards the plate speed
  // sqrt(E / (rho (1 - nu^2))), 6.7 % above the bar's (docs/verification.md: -5.2 % at 2 mm,
  // -3.2 % at 4 mm, -2.2 % at 8 mm, 0.0 % at 16 mm, +5.7 % at 32 mm).
  c.sample.rectangle_width = 200e-3;
  c.sample.rectangle_height = strip.width;
  c.lattice.width = 200e-3;
  c.lattice.height = strip.width + 12e-3;
  Simulation sim(c);
  const Model& m = sim.model;
  const double x_mid = 0.5 * (m.sample_extent.x_min + m.sample_extent.x_max);
  // A right-going Gaussian pulse (sigma_x = 8 mm, 0.1 m/s): velocity with the stress of a
  // simple wave, sxx = -rho c v, so it does not split into two halves.
  const double width = 8e-3;
  const double c_bar = std::sqrt(m.youngs_modulus[0] / m.density0[0]);
  for (int i = 0; i < m.particle_count; ++i) {
    const double u = (sim.state.x[i] - x_mid) / width;
    sim.state.vx[i] = 0.1 * std::exp(-0.5 * u * u);
    sim.state.sxx[i] = -m.density0[i] * c_bar * sim.state.vx[i];
  }
  // Cross-section mean of vx at two particle columns about 20 and 60 mm right of the centre.
  double stations[2] = {x_mid + 20e-3 + 0.5 * m.spacing, x_mid + 60e-3 + 0.5 * m.spacing};
  for (double& station : stations) {
    int nearest = 0;
    for (int i = 0; i < m.particle_count; ++i)
      if (std::abs(m.x0[i] - station) < std::abs(m.x0[nearest] - station)) nearest = i;
    station = m.x0[nearest];
  }
  std::vector<double> times, signal[2];
  const int steps = static_cast<int>(85e-3 / c_bar / m.dt);
  for (int k = 0; k < steps; ++k) {
    sim.run(1);
    times.push_back(sim.state.time);
    for (int s = 0; s < 2; ++s) {
      double sum = 0;
      int count = 0;
      for (int i = 0; i < m.particle_count; ++i)
        if (std::abs(m.x0[i] - stations[s]) < 0.25 * m.spacing) {
          sum += sim.state.vx[i];
          ++count;
        }
      signal[s].push_back(sum / count);
    }
  }
  const double speed =
      (stations[1] - stations[0]) / (peak_time(times, signal[1]) - peak_time(times, signal[0]));
  std::printf("[measured] h = %.2f dx, dx = %.2f mm, %.0f mm strip: pulse speed %.1f m/s, "
              "sqrt(E/rho) = %.1f m/s, error %.2f%%\n",
              m.smoothing_length / m.spacing, 1e3 * m.spacing, 1e3 * strip.width, speed, c_bar,
              100 * (speed / c_bar - 1));
  return speed / c_bar - 1.0;
}

// Check 6: the elastic 50 x 30 mm block at 10 /s, slope of the mean platen stress against the
// nominal strain over 2e-4..1e-3 (after the ramp, t0 = 2e-5 s ends at strain 1e-4), over E.
inline double block_slope_over_youngs_modulus(const PairOptions& options = {}) {
  SimulationConfig c = homogeneous_config(SampleShape::block, LoadingTest::ucs);
  c.loading.strain_rate = 10.0;
  options.apply(c);
  Simulation sim(c);
  const double slope = stress_strain_slope(sim, 2e-4, 1e-3);
  const double E = sim.model.youngs_modulus[0];
  std::printf("[measured] UCS slope %.2f GPa, E = %.2f GPa, error %.2f%%\n", slope / 1e9, E / 1e9,
              100 * (slope / E - 1));
  return slope / E;
}

struct DiscCentre {
  double sxx_ratio, syy_ratio, top_over_bottom;  // sxx / (2P/piD), syy / (-6P/piD), Ptop/Pbot
};

// Check 7: the elastic disc D = 50 mm at 10 /s, mean stress within 2 mm of the centre at nominal
// strain 5e-4 (five ramp times and ~13 wave transits in) against the point-load solution.
inline DiscCentre disc_centre_stress(const PairOptions& options = {}) {
  SimulationConfig c = homogeneous_config(SampleShape::disc, LoadingTest::brazilian);
  c.loading.strain_rate = 10.0;
  options.apply(c);
  Simulation sim(c);
  const Model& m = sim.model;
  PlatenReading r;
  do {
    sim.run(1);
    r = read_platens(m, sim.scratch);
  } while (r.nominal_strain < 5e-4);
  const double xc = 0.5 * (m.sample_extent.x_min + m.sample_extent.x_max);
  const double yc = 0.5 * (sim.state.platen_y[0] + sim.state.platen_y[1]);
  double sxx = 0, syy = 0;
  int count = 0;
  for (int i = 0; i < m.particle_count; ++i)
    if (std::hypot(sim.state.x[i] - xc, sim.state.y[i] - yc) < 2e-3) {
      sxx += sim.state.sxx[i];
      syy += sim.state.syy[i];
      ++count;
    }
  sxx /= count;
  syy /= count;
  const double D = m.loaded_width, P = r.force_average;
  const double expected_sxx = 2 * P / (std::numbers::pi * D);  // tension at the centre
  const double expected_syy = -6 * P / (std::numbers::pi * D);
  const DiscCentre d{sxx / expected_sxx, syy / expected_syy, r.force_top / r.force_bottom};
  std::printf("[measured] centre sxx/(2P/piD) = %.4f, syy/(-6P/piD) = %.4f, Ptop/Pbot = %.4f\n",
              d.sxx_ratio, d.syy_ratio, d.top_over_bottom);
  return d;
}

struct Principal {
  double s1, s2;
};
inline Principal principal(double sxx, double syy, double sxy) {
  const double mean = 0.5 * (sxx + syy), r = std::hypot(0.5 * (sxx - syy), sxy);
  return {mean + r, mean - r};
}

// Check 5: a pre-stressed 10 x 10 mm square in prescribed rigid rotation (positions rotated
// exactly, velocities omega x r, the solver's stages for the rest) for a quarter turn: the
// largest relative error of the principal stresses of the `checked` interior particles.
inline double rigid_rotation_principal_stress_error(int& checked,
                                                    const PairOptions& options = {}) {
  SimulationConfig c = homogeneous_config(SampleShape::rectangle, LoadingTest::none);
  c.sample.rectangle_width = 10e-3;
  c.sample.rectangle_height = 10e-3;
  c.solver.smoothing = 0.0;
  options.apply(c);
  Simulation sim(c);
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
  if (omega * s.time < 0.5 * std::numbers::pi) return INFINITY;  // not a quarter turn
  checked = 0;
  double worst = 0.0;
  for (int i = 0; i < m.particle_count; ++i) {
    if (std::abs(m.x0[i] - xc) > 5e-3 - 2.5 * m.smoothing_length ||
        std::abs(m.y0[i] - yc) > 5e-3 - 2.5 * m.smoothing_length)
      continue;  // incomplete kernel support near the edge
    const Principal p = principal(s.sxx[i], s.syy[i], s.sxy[i]);
    worst = std::max({worst, std::abs(p.s1 / s1 - 1), std::abs(p.s2 / s2 - 1)});
    ++checked;
  }
  std::printf("[measured] %d interior particles, largest principal-stress error %.3e\n",
              checked, worst);
  return worst;
}

// Random velocities made of 16 plane waves with random directions, phases and amplitudes and
// wavelengths between 16 dx and 40 dx: a random field the discretisation resolves.
inline void set_band_limited_random_velocity(Simulation& sim, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const double dx = sim.model.spacing;
  std::vector<std::array<double, 5>> waves;  // kx, ky, phase, ax, ay
  for (int q = 0; q < 16; ++q) {
    const double k = 2 * std::numbers::pi / (dx * (16.0 + 24.0 * uniform()));
    const double angle = 2 * std::numbers::pi * uniform();
    waves.push_back({k * std::cos(angle), k * std::sin(angle), 2 * std::numbers::pi * uniform(),
                     2 * uniform() - 1, 2 * uniform() - 1});
  }
  State& s = sim.state;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx[i] = s.vy[i] = 0.0;
    for (const auto& w : waves) {
      const double a = std::sin(w[0] * s.x[i] + w[1] * s.y[i] + w[2]);
      s.vx[i] += 0.25 * w[3] * a;
      s.vy[i] += 0.25 * w[4] * a;
    }
  }
}

inline double total_energy(const Simulation& sim) {
  return kinetic_energy(sim.model, sim.state) + internal_energy(sim.model, sim.state);
}

// Largest |E(t) - E(0)| / E(0) seen every 10 steps over `steps` steps.
inline double worst_energy_error(Simulation& sim, int steps) {
  const double e0 = total_energy(sim);
  double worst = 0.0;
  for (int k = 0; k < steps; k += 10) {
    sim.run(10);
    worst = std::max(worst, std::abs(total_energy(sim) - e0) / e0);
  }
  return worst;
}

// Check 3: a free 16 x 16 mm square (40 x 40 particles), smoothing off, with the band-limited
// random velocity field: the largest relative error of the total energy over 1000 steps. The
// semi-discrete equations conserve sum m (v^2/2 + e) exactly (stages.cpp); what is left is the
// O(dt^2) error of the leap-frog scheme at the paper's Courant number 0.3.
// With same_time_step, a discretisation with h = r dx runs at the Courant number 0.3 / r and
// for 1000 r steps: the paper's time step dt = 0.3 dx / c over the paper's simulated time, so
// the error compares the discretisations and not their time steps (dt = C h / c grows with h).
inline double band_limited_energy_error(const PairOptions& options = {},
                                        bool same_time_step = false) {
  SimulationConfig c = homogeneous_config(SampleShape::rectangle, LoadingTest::none);
  c.sample.rectangle_width = 16e-3;  // 40 x 40 particles
  c.sample.rectangle_height = 16e-3;
  c.solver.smoothing = 0.0;
  options.apply(c);
  int steps = 1000;
  if (same_time_step) {
    const double r = c.solver.smoothing_length_ratio;
    c.solver.courant /= r;
    steps = static_cast<int>(std::lround(1000 * r / 10)) * 10;
  }
  Simulation sim(c);
  set_band_limited_random_velocity(sim, 42);
  const double worst = worst_energy_error(sim, steps);
  std::printf("[measured] band-limited random field: energy error over %d steps at C = %.4f %.3e\n",
              steps, c.solver.courant, worst);
  return worst;
}

}  // namespace rockfrac::testing
