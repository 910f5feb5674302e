// Small builders shared by the engine tests: homogeneous specimens on the N1 lattice.
#pragma once

#include "engine/model.h"
#include "engine/probes.h"
#include "engine/scratch.h"
#include "engine/state.h"
#include "engine/step.h"

namespace rockfrac::testing {

// One mineral (feldspar defaults: E = 69 GPa, nu = 0.348, rho = 2630), no polycrystal,
// linear elastic, the given sample and test.
inline SimulationConfig homogeneous_config(SampleShape shape, LoadingTest test) {
  SimulationConfig c;
  c.polycrystal.enabled = false;
  c.polycrystal.homogeneous_mineral = 0;
  c.sample.shape = shape;
  c.loading.test = test;
  c.solver.material = "elastic";
  return c;
}

// A model with its state and scratch, ready to step.
struct Simulation {
  Model model;
  State state;
  Scratch scratch;

  explicit Simulation(const SimulationConfig& c)
      : model(build_model(c, build_specimen(c))),
        state(initial_state(model)),
        scratch(make_scratch(model)) {}

  void run(int steps) {
    for (int k = 0; k < steps; ++k) step(model, state, scratch);
  }
};

// Least-squares slope of the mean platen stress against the nominal strain over the readings
// with strain in [from, to], stepping sim until the strain passes `to` [Pa].
inline double stress_strain_slope(Simulation& sim, double from, double to) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int count = 0;
  for (;;) {
    sim.run(1);
    const PlatenReading r = read_platens(sim.model, sim.scratch);
    if (r.nominal_strain > to) break;
    if (r.nominal_strain < from) continue;
    sx += r.nominal_strain;
    sy += r.stress;
    sxx += r.nominal_strain * r.nominal_strain;
    sxy += r.nominal_strain * r.stress;
    ++count;
  }
  return (count * sxy - sx * sy) / (count * sxx - sx * sx);
}

}  // namespace rockfrac::testing
