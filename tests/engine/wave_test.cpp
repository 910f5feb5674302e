// Acceptance 4 (issue 2): a longitudinal pulse in a long narrow strip with free lateral
// edges travels at the bar speed sqrt(E/rho) (docs/engine.md §7 item 5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/engine/engine_fixtures.h"

namespace rockfrac {
namespace {

// Time of the maximum of a sampled series, refined by a parabola through the top 3 samples.
double peak_time(const std::vector<double>& t, const std::vector<double>& v) {
  std::size_t k = 1;
  for (std::size_t i = 1; i + 1 < v.size(); ++i)
    if (v[i] > v[k]) k = i;
  const double a = v[k - 1], b = v[k], c = v[k + 1];
  const double shift = 0.5 * (a - c) / (a - 2 * b + c);
  return t[k] + shift * (t[k + 1] - t[k]);
}

// Measured pulse speed over sqrt(E/rho), minus 1, at smoothing length h = ratio dx.
double pulse_speed_error(double smoothing_length_ratio) {
  SimulationConfig c = testing::homogeneous_config(SampleShape::rectangle, LoadingTest::none);
  c.solver.smoothing_length_ratio = smoothing_length_ratio;
  // 500 x 20 particles, 200 x 8 mm: the pulse (sigma = 8 mm, wavelengths ~50 mm) is long
  // against the width. Narrower strips are slower, because most of their particles sit
  // within 2h of a free edge where the kernel is truncated (docs/verification.md: -5.2% at
  // 2 mm, -3.2% at 4 mm, -2.2% at 8 mm, 0.0% at 16 mm).
  c.sample.rectangle_width = 200e-3;
  c.sample.rectangle_height = 8e-3;
  c.lattice.width = 200e-3;
  c.lattice.height = 20e-3;
  testing::Simulation sim(c);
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
  std::printf("[measured] h = %.2f dx: pulse speed %.1f m/s, sqrt(E/rho) = %.1f m/s, error %.2f%%\n",
              smoothing_length_ratio, speed, c_bar, 100 * (speed / c_bar - 1));
  return speed / c_bar - 1.0;
}

TEST(ElasticWave, LongitudinalPulseInANarrowStripTravelsAtTheBarSpeed) {
  EXPECT_NEAR(pulse_speed_error(1.0), 0.0, 0.03);
}

// The same strip with the wider kernels of solver.smoothing_length_ratio (docs/discretisation.md).
// The error does NOT stay at h = dx's -2.2 %: the band of truncated kernels along each free edge
// is 2h wide, so more of the 20 particles across sit in it (measured -3.25 % at 1.3 dx, -4.15 %
// at 1.5 dx). The tolerance scales with that band: 3 % times h/dx.
TEST(ElasticWave, PulseInTheStripSlowsWithTheWidthOfTheEdgeBandAtWiderKernels) {
  for (double ratio : {1.3, 1.5}) {
    const double error = pulse_speed_error(ratio);
    EXPECT_LT(error, 0.0) << "the free edges soften the strip";
    EXPECT_NEAR(error, 0.0, 0.03 * ratio) << "h = " << ratio << " dx";
  }
}

}  // namespace
}  // namespace rockfrac
