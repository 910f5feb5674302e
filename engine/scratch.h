// Scratch: per-step buffers, all recomputable from State. Sized once by make_scratch();
// step() never allocates (the neighbour rows may grow by doubling if particles compact far
// beyond the lattice density; NeighbourList::regrowths counts it, and tests assert 0).
#pragma once

#include <vector>

#include "engine/neighbours.h"
#include "engine/stage_list.h"

namespace rockfrac {

struct Model;

// Pair-loop inputs for real particles [0, n) and wall ghosts [n, 3n) (ghost_item): the leap-frog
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
};

// Mirror ghosts of real particles near the platens (physics.md 5.4) live in fixed item slots:
// item n + 2 i + w is particle i's mirror image in platen w (0 top, 1 bottom).
inline int ghost_item(int n, int particle, int wall) { return n + 2 * particle + wall; }

struct WallGhosts {
  std::vector<int> active;  // ghost items in use since the last candidate rebuild, ascending
};

// The Verlet candidate rows (neighbours.h) and the state they were built from. They are
// rebuilt when max particle displacement + max platen travel since then reaches skin/2:
// until then every pair within 2h (real or ghost) is still among the candidates.
struct CandidateRows {
  IndexRows rows;                   // items within 2h + skin at the rebuild
  double skin = 0.0;                // [m]
  bool valid = false;
  bool rebuild_due = true;          // decided at the start of each step
  std::vector<double> x, y;         // real positions at the rebuild [m]
  double platen_y[2] = {0, 0};      // platen planes at the rebuild [m]
  std::vector<int> binned;          // items binned at the rebuild: reals, then active ghosts
  long rebuilds = 0;
};

// Platen reaction of the last step, evaluated at its start time t_n (physics.md 5.5).
struct PlatenForces {
  double time = 0.0;           // t_n [s]
  double closure = 0.0;        // total platen displacement towards each other at t_n [m]
  double force_x[2] = {0, 0};  // F_w on the specimen, per unit thickness [N/m]
  double force_y[2] = {0, 0};
};

// Stages of step(), in the order it calls them (stage_list.h), for the wall-clock profile in
// Scratch::stage_seconds.
#define ROCKFRAC_STAGE_ENUMERATOR(id, name, call) id,
enum class Stage { ROCKFRAC_STAGES(ROCKFRAC_STAGE_ENUMERATOR) count };
#undef ROCKFRAC_STAGE_ENUMERATOR
// "predict", "pair sums", ...: the names of stage_list.h.
const char* stage_name(Stage stage);

struct Scratch {
  CellGrid grid;
  CandidateRows candidates;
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

// Verlet skin of the candidate rows, as a fraction of h. Results do not depend on it (rows are
// canonical, neighbours.h); 0.2 keeps the 12 lattice candidates of h = dx (the next shell is
// at 2.24 h) and lets a 5 m/s platen go ~100 steps between rebuilds.
inline constexpr double kCandidateSkin = 0.2;

Scratch make_scratch(const Model& model, double skin_fraction = kCandidateSkin);

}  // namespace rockfrac
