// Issue 4, acceptance 5 and 6: the utss_damage model inside the SPH solver.
//   5. Crack-band regularisation: a bar pulled apart dissipates G_f per unit crack length in
//      its fracture process zone, at h and at h/2.
//   6. Homogeneous material at 1 /s: the compression block peaks at sigma_c, the Brazilian
//      disc at the UTSS prediction 0.903 sigma_t (docs/engine.md §7 item 7).
// The default suite runs the coarse lattice (dx = 1 mm); `damage_sph_long_test` repeats 6 at
// the paper's 0.4 mm.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/analysis.h"
#include "tests/engine/damage_fixtures.h"

namespace rockfrac {
namespace {

using testing::homogeneous_config;
using testing::run_to_failure;
using testing::Simulation;

// A 40 x 4 mm feldspar bar; the 3 particle columns at each end are grips pulled apart at
// +-v (their velocity is reset after every step, their acceleration zeroed); one column left
// of the middle is 5 % weaker so the crack forms there.
double process_zone_energy(double dx) {
  SimulationConfig c = homogeneous_config(SampleShape::rectangle, LoadingTest::none);
  c.solver.material = "utss_damage";
  c.lattice = {dx, 40e-3, 8e-3};
  c.sample.rectangle_width = 40e-3;
  c.sample.rectangle_height = 4e-3;
  Specimen specimen = build_specimen(c);
  const double x_crack = 20e-3;  // between the weak column and its right neighbour
  for (std::size_t i = 0; i < specimen.size(); ++i)
    if (std::abs(specimen.x[i] - (x_crack - 0.5 * dx)) < 0.25 * dx) specimen.strength_scale[i] = 0.95;
  Model m = build_model(c, specimen);
  State s = initial_state(m);
  Scratch w = make_scratch(m);
  const double v = 0.2;  // [m/s] each end: nominal strain rate 2 v / 40 mm = 10 /s
  auto grip = [&](int i) { return m.x0[i] < 3 * dx ? -1 : (m.x0[i] > 40e-3 - 3 * dx ? 1 : 0); };
  // Elastic stretch to sigma_t (1.45e-4 strain) plus the crack opening 2 G_f / sigma_t, with
  // a factor 3 of margin: the bar is in two pieces well before the end.
  const double end = 3.0 * (1.45e-4 * 20e-3 / v + 2.0 * 30.0 / 10e6 / (2 * v));
  while (s.time < end) {
    for (int i = 0; i < m.particle_count; ++i)
      if (const int g = grip(i)) {
        s.vx[i] = g * v;
        s.rate_vx[i] = 0.0;
      }
    step(m, s, w);
  }
  EXPECT_EQ(find_fragments(m, s).fragments, 2);
  // Plastic work within 2h of the crack plane, per unit crack length (bar height 4 mm).
  double work = 0.0;
  for (int i = 0; i < m.particle_count; ++i)
    if (std::abs(m.x0[i] - x_crack) <= 2.0 * m.smoothing_length + 1e-9)
      work += m.mass[i] * s.dissipation[i];
  return work / 4e-3;
}

TEST(CrackBand, BarPulledApartDissipatesTheFractureEnergyAtTwoResolutions) {
  const double coarse = process_zone_energy(0.4e-3), fine = process_zone_energy(0.2e-3);
  std::printf("[measured] process-zone energy %.2f N/m (dx 0.4 mm), %.2f N/m (dx 0.2 mm), "
              "G_f = 30 N/m\n", coarse, fine);
  EXPECT_NEAR(coarse / 30.0, 1.0, 0.30);
  EXPECT_NEAR(fine / 30.0, 1.0, 0.30);
  EXPECT_NEAR(fine / coarse, 1.0, 0.10);  // regularised: independent of the resolution
}

TEST(HomogeneousStrength, CompressionBlockAtOnePerSecondPeaksAtSigmaC) {
  SimulationConfig c = testing::coarse_damage_config(SampleShape::block, LoadingTest::ucs, 1.0);
  const testing::FailureRecord r = run_to_failure(c);
  std::printf("[measured] UCS peak %.2f MPa (sigma_c = 160 MPa), dx = %.1f mm\n",
              r.strength / 1e6, c.lattice.spacing * 1e3);
  EXPECT_NEAR(r.strength / 160e6, 1.0, 0.10);
}

TEST(HomogeneousStrength, BrazilianDiscAtOnePerSecondPeaksAtTheUtssPrediction) {
  SimulationConfig c =
      testing::coarse_damage_config(SampleShape::disc, LoadingTest::brazilian, 1.0);
  const testing::FailureRecord r = run_to_failure(c);
  // docs/engine.md §7 item 7: sigma_1 at the disc centre state (s, -3 s), b = 0.75, alpha = 1/16
  const double expected = 10e6 / (1.0 + 3.0 / 16.0 / 1.75);
  std::printf("[measured] Brazilian 2P/(pi D) %.3f MPa, UTSS prediction %.3f MPa, dx = %.1f mm\n",
              r.strength / 1e6, expected / 1e6, c.lattice.spacing * 1e3);
  EXPECT_NEAR(r.strength / expected, 1.0, 0.15);
}

}  // namespace
}  // namespace rockfrac
