// Runs of the utss_damage model in SPH for the damage tests (issue 4).
#pragma once

#include <algorithm>

#include "tests/engine/engine_fixtures.h"

namespace rockfrac::testing {

// Homogeneous feldspar (sigma_c = 160, sigma_t = 10 MPa, no Weibull scatter), utss_damage,
// at the coarse lattice dx = 1 mm (50 x 100 particles in N1; disc 1976, block 1500) unless
// `spacing` says otherwise, loaded at `rate` [1/s].
inline SimulationConfig coarse_damage_config(SampleShape shape, LoadingTest test, double rate,
                                             double spacing = 1.0e-3) {
  SimulationConfig c = homogeneous_config(shape, test);
  c.solver.material = "utss_damage";
  c.lattice.spacing = spacing;
  c.loading.strain_rate = rate;
  return c;
}

struct FailureRecord {
  double peak_force = 0.0;  // max P_avg [N/m]
  double strength = 0.0;    // 2 P/(pi D) or P/W at the peak [Pa]
  double peak_strain = 0.0; // nominal strain at the peak [-]
};

// Step until the peak is clearly past: the average platen force has fallen below half its
// peak, or the nominal strain is twice that of the peak (or reaches
// loading.stop_nominal_strain). Only the peak is measured, so nothing later matters.
inline FailureRecord run_to_failure(const SimulationConfig& c, Simulation* out = nullptr) {
  Simulation sim(c);
  FailureRecord r;
  for (;;) {
    sim.run(1);
    const PlatenReading p = read_platens(sim.model, sim.scratch);
    if (p.force_average > r.peak_force) {
      r.peak_force = p.force_average;
      r.peak_strain = p.nominal_strain;
    }
    const bool past = p.nominal_strain > r.peak_strain &&
                      (p.force_average < 0.5 * r.peak_force || p.nominal_strain > 2 * r.peak_strain);
    if (past || p.nominal_strain >= c.loading.stop_nominal_strain) break;
  }
  r.strength = stress_from_force(sim.model, r.peak_force);
  if (out) *out = std::move(sim);
  return r;
}

}  // namespace rockfrac::testing
