// Scratch: per-step buffers, all recomputable from State. Sized once by make_scratch();
// step() never allocates (the neighbour rows may grow by doubling if particles compact far
// beyond the lattice density; NeighbourList::regrowths counts it, and tests assert 0).
#pragma once

#include <vector>

#include "engine/neighbours.h"

namespace rockfrac {

struct Model;

// Pair-loop inputs for real particles [0, n) and wall ghosts [n, n + ghosts): the leap-frog
// prediction Q* at t_n (physics.md 3.10) and derived per-item constants.
struct PairInputs {
  std::vector<double> x, y;            // positions [m]
  std::vector<double> vx, vy;          // predicted velocity [m/s]
  std::vector<double> rho;             // predicted density [kg/m^3]
  std::vector<double> sxx, syy, sxy;   // predicted stress [Pa]
  std::vector<double> sxx_rho2, syy_rho2, sxy_rho2;  // sigma / rho^2 [Pa m^6/kg^2]
  std::vector<double> volume;          // m / rho [m^2] (per unit thickness)
  std::vector<double> mass;            // [kg/m]
  std::vector<double> sound_speed;     // [m/s]
  std::vector<double> e;               // predicted specific energy (real only) [J/kg]
};

// Mirror ghosts of real particles near the platens (physics.md 5.4).
struct WallGhosts {
  int count = 0;
  std::vector<int> source;  // real particle mirrored by ghost g
  std::vector<int> wall;    // 0 top, 1 bottom
};

// Platen reaction of the last step, evaluated at its start time t_n (physics.md 5.5).
struct PlatenForces {
  double time = 0.0;           // t_n [s]
  double closure = 0.0;        // total platen displacement towards each other at t_n [m]
  double force_x[2] = {0, 0};  // F_w on the specimen, per unit thickness [N/m]
  double force_y[2] = {0, 0};
};

// Stages of step(), for the wall-clock profile in Scratch::stage_seconds.
enum class Stage {
  predict, ghosts, neighbours, pair_sums, platen_forces, stress_rate, correct, material,
  smoothing, drift, time_step, count
};
const char* stage_name(Stage stage);

struct Scratch {
  CellGrid grid;
  NeighbourList neighbours;
  PairInputs pair;
  WallGhosts ghosts;
  // velocity gradient L^{ab} = dv^a/dx^b of real particles (physics.md 3.4) [1/s]
  std::vector<double> lxx, lxy, lyx, lyy;
  // per-particle share of each platen force (summed in index order for determinism) [N/m]
  std::vector<double> wall_fx[2], wall_fy[2];
  // elastic trial stress before the material update, for the dissipation [Pa]
  std::vector<double> trial_sxx, trial_syy, trial_sxy;
  // Jacobi copies for conservative smoothing (physics.md 3.8)
  std::vector<double> smooth_vx, smooth_vy, smooth_rho, smooth_e;
  PlatenForces platen_forces;
  double max_signal_speed = 0.0;  // max_i (c_i + |v_i|) after the last step [m/s]
  // wall-clock seconds spent in each stage since the scratch was made (profiling only)
  double stage_seconds[static_cast<int>(Stage::count)] = {};
};

Scratch make_scratch(const Model& model);

}  // namespace rockfrac
