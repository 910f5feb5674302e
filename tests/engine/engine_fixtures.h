// Small builders shared by the engine tests: homogeneous specimens on the N1 lattice.
#pragma once

#include <cstdint>
#include <sstream>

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

// The pair-sum options of docs/discretisation.md (solver.kernel_correction and
// solver.artificial_stress), for the tests that run with each of them on.
struct PairOptions {
  const char* label = "none";
  KernelCorrection correction = KernelCorrection::none;
  double artificial_stress = 0.0;
  // The discretisation candidates of issue 10 also change the arrangement and h/dx; 0 leaves
  // the check's own h/dx (the paper's 1 unless the check sets another).
  Arrangement arrangement = Arrangement::square;
  double smoothing_length_ratio = 0.0;
  // The Courant number; 0 leaves the check's own (the paper's 0.3).
  double courant = 0.0;
  // The flat platens' ghosts (docs/engine.md §5.4); they differ only on the hexagonal lattice.
  PlatenGhosts platen_ghosts = PlatenGhosts::mirror;
  void apply(SimulationConfig& c) const {
    c.loading.platen_ghosts = platen_ghosts;
    c.solver.kernel_correction = correction;
    c.solver.artificial_stress = artificial_stress;
    c.lattice.arrangement = arrangement;
    if (smoothing_length_ratio > 0.0) c.solver.smoothing_length_ratio = smoothing_length_ratio;
    if (courant > 0.0) c.solver.courant = courant;
  }
};
// The paper's plain SPH first, then each correction, the artificial stress (0.3: Gray,
// Monaghan and Swift 2001) and bonet_lok with it.
inline constexpr PairOptions kPairOptions[] = {
    {"none", KernelCorrection::none, 0.0},
    {"randles_libersky", KernelCorrection::randles_libersky, 0.0},
    {"bonet_lok", KernelCorrection::bonet_lok, 0.0},
    {"artificial stress 0.3", KernelCorrection::none, 0.3},
    {"bonet_lok + artificial stress 0.3", KernelCorrection::bonet_lok, 0.3}};
// The candidates for the default discretisation (docs/discretisation.md, "Rotation study on the
// default granite"): the hexagonal lattice at h = 1.3 dx, plain and with bonet_lok.
inline constexpr PairOptions kDiscretisationCandidates[] = {
    {"hexagonal, h = 1.3 dx", KernelCorrection::none, 0.0, Arrangement::hexagonal, 1.3},
    {"hexagonal, h = 1.3 dx, bonet_lok", KernelCorrection::bonet_lok, 0.0, Arrangement::hexagonal,
     1.3}};
// The default discretisation (scenarios/base/discretisation.toml, checked against this by
// tests/app/config/presets_test.cpp): square, h = 1.21 dx, C = 0.248, so that dt = C h / c
// = 0.300 dx / c is the paper's time step, with 20 neighbours per interior particle and h/dx in
// the middle of the window 1.20-1.24 where a compression does not make the lattice's zero-energy
// modes grow (scripts/lattice_modes.py; docs/discretisation.md, "Why the zig-zag mode grows" and
// "The default discretisation: the square lattice at h = 1.21 dx").
inline constexpr PairOptions kDefaultDiscretisation = {
    "default: square, h = 1.21 dx, C = 0.248", KernelCorrection::none, 0.0, Arrangement::square,
    1.21, 0.248};

// The default before it (2026-12-24 to 2026-12-25): square, h = 1.3 dx, C = 0.23 (C h = 0.299
// dx), whose slowly compressed block grows the checkerboard zero-energy mode.
inline constexpr PairOptions kSquare13Discretisation = {
    "previous default: square, h = 1.3 dx, C = 0.23", KernelCorrection::none, 0.0,
    Arrangement::square, 1.3, 0.23};

// The hexagonal lattice at the previous default's h and C: the default on 2026-12-24 until the
// square lattice replaced it the same day (docs/discretisation.md, "two numerical mechanisms");
// the first candidate at that Courant number.
inline constexpr PairOptions kHexagonalDiscretisation = [] {
  PairOptions o = kDiscretisationCandidates[0];
  o.label = "hexagonal, h = 1.3 dx, C = 0.23";
  o.courant = kSquare13Discretisation.courant;
  return o;
}();

// The same with the platen ghosts that continue the hexagonal lattice (loading.platen_ghosts =
// "lattice", docs/engine.md §5.4).
inline constexpr PairOptions kHexagonalWithLatticeGhosts = [] {
  PairOptions o = kHexagonalDiscretisation;
  o.label = "hexagonal with lattice ghosts";
  o.platen_ghosts = PlatenGhosts::lattice;
  return o;
}();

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

// State hash of a run of `before` steps, written to a checkpoint, read back and continued for
// `after` steps with a fresh scratch (the scratch is recomputable from the State).
inline std::uint64_t hash_after_resume(const SimulationConfig& c, int before, int after) {
  Simulation interrupted(c);
  interrupted.run(before);
  std::stringstream file;
  write_state(file, interrupted.state);
  State restored = read_state(file);
  Scratch fresh = make_scratch(interrupted.model);
  for (int k = 0; k < after; ++k) step(interrupted.model, restored, fresh);
  return state_hash(restored);
}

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
