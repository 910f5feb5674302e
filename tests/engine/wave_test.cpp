// Acceptance 4 (issue 2): a longitudinal pulse in a long narrow strip with free lateral
// edges travels at the bar speed sqrt(E/rho) (physics.md section 7 item 5).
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

TEST(ElasticWave, LongitudinalPulseInANarrowStripTravelsAtTheBarSpeed) {
  SimulationConfig c = testing::homogeneous_config(SampleShape::rectangle, LoadingTest::none);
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
  std::printf("[measured] pulse speed %.1f m/s, sqrt(E/rho) = %.1f m/s, error %.2f%%\n", speed,
              c_bar, 100 * (speed / c_bar - 1));
  EXPECT_NEAR(speed / c_bar, 1.0, 0.03);
}

}  // namespace
}  // namespace rockfrac
