// Scratch: per-step buffers, all recomputable from State. Sized once by make_scratch();
// step() never allocates (the neighbour rows may grow by doubling if particles compact far
// beyond the lattice density; NeighbourList::regrowths counts it, and tests assert 0).
#pragma once

#include <limits>
#include <vector>

#include "engine/neighbours.h"
#include "engine/stage_list.h"

namespace rockfrac {

struct Model;

// Pair-loop inputs for real particles [0, n) and wall ghosts [n, 3n) (ghost_item): the leap-frog
// prediction Q* at t_n (docs/engine.md §3.10) and derived per-item constants.
// X(name, unit, description), each an array of 3n items; declared and sized from this table.
#define ROCKFRAC_PAIR_INPUT_FIELDS(X)                      \
  X(x, "m", "position x")                                  \
  X(y, "m", "position y")                                  \
  X(vx, "m/s", "predicted velocity x")                     \
  X(vy, "m/s", "predicted velocity y")                     \
  X(rho, "kg/m^3", "predicted density")                    \
  X(sxx, "Pa", "predicted stress xx")                      \
  X(syy, "Pa", "predicted stress yy")                      \
  X(sxy, "Pa", "predicted stress xy")                      \
  X(sxx_rho2, "Pa m^6/kg^2", "sigma_xx / rho^2")           \
  X(syy_rho2, "Pa m^6/kg^2", "sigma_yy / rho^2")           \
  X(sxy_rho2, "Pa m^6/kg^2", "sigma_xy / rho^2")           \
  X(volume, "m^2", "m / rho (per unit thickness)")         \
  X(mass, "kg/m", "particle mass (copied from the Model)") \
  X(sound_speed, "m/s", "sound speed (copied from the Model)") \
  /* solver.artificial_stress only: R = -eps (tensile principal part of sigma / rho^2) */ \
  X(rxx, "Pa m^6/kg^2", "artificial stress R^xx")            \
  X(ryy, "Pa m^6/kg^2", "artificial stress R^yy")            \
  X(rxy, "Pa m^6/kg^2", "artificial stress R^xy")            \
  /* solver.kernel_correction = bonet_lok only: B = sigma C, C the gradient correction */ \
  X(bxx, "Pa", "corrected stress B^xx")                      \
  X(bxy, "Pa", "corrected stress B^xy")                      \
  X(byx, "Pa", "corrected stress B^yx")                      \
  X(byy, "Pa", "corrected stress B^yy")

struct PairInputs {
#define ROCKFRAC_DECLARE_PAIR_FIELD(name, unit, doc) std::vector<double> name;  // [unit] doc
  ROCKFRAC_PAIR_INPUT_FIELDS(ROCKFRAC_DECLARE_PAIR_FIELD)
#undef ROCKFRAC_DECLARE_PAIR_FIELD
};

// Mirror ghosts of real particles near the platens (docs/engine.md §5.4) live in fixed item slots:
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
  // Each row's farthest candidate at the rebuild [m] (+inf if a distance was NaN), and the reach
  // below which a row keeps every candidate this step: (1 - 1e-9) 2h - 2 travel. No pair's
  // distance has changed by more than 2 travel since the rebuild (travel_since_rebuild), so such
  // a row's candidates are all still within 2h and its selection would keep them all; the 1e-9
  // of 2h is ~1e6 times the rounding of the distances compared. Set by each step's ghosts stage
  // and spent by its pair sums (-inf outside them).
  std::vector<double> reach;
  double keep_all_below = -std::numeric_limits<double>::infinity();
};

// Platen reaction of the last step, evaluated at its start time t_n (docs/engine.md §5.5).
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

// The per-particle buffers of Scratch over the n real particles: X(name, extent, unit,
// description), declared `std::vector<double> name extent;` (extent empty, or [2]: one per
// platen) and sized by make_scratch() from this table.
#define ROCKFRAC_SCRATCH_PARTICLE_FIELDS(X)                                             \
  /* velocity gradient L^{ab} = dv^a/dx^b of real particles (docs/engine.md §3.4) */   \
  X(lxx, , "1/s", "L^xx")                                                               \
  X(lxy, , "1/s", "L^xy")                                                               \
  X(lyx, , "1/s", "L^yx")                                                               \
  X(lyy, , "1/s", "L^yy")                                                               \
  /* kernel-gradient correction C_i = M_i^-T, blended to I where M_i is near singular */ \
  X(cxx, , "-", "C^xx")                                                                 \
  X(cxy, , "-", "C^xy")                                                                 \
  X(cyx, , "-", "C^yx")                                                                 \
  X(cyy, , "-", "C^yy")                                                                 \
  /* per-particle share of each platen force (summed in index order for determinism) */ \
  X(wall_fx, [2], "N/m", "x force on platen w")                                         \
  X(wall_fy, [2], "N/m", "y force on platen w")                                         \
  /* elastic trial stress before the material update, for the dissipation */            \
  X(trial_sxx, , "Pa", "trial stress xx")                                               \
  X(trial_syy, , "Pa", "trial stress yy")                                               \
  X(trial_sxy, , "Pa", "trial stress xy")

// Doubles per item of Scratch::pair_records: x, y, vx, vy | m, V, rho, c | sxx/rho^2, syy/rho^2,
// sxy/rho^2, 0.
inline constexpr int kPairRecordDoubles = 12;

struct Scratch {
  CellGrid grid;
  CandidateRows candidates;
  NeighbourList neighbours;
  PairInputs pair;
  WallGhosts ghosts;
#define ROCKFRAC_DECLARE_SCRATCH_FIELD(name, extent, unit, doc) \
  std::vector<double> name extent;  // [unit] doc
  ROCKFRAC_SCRATCH_PARTICLE_FIELDS(ROCKFRAC_DECLARE_SCRATCH_FIELD)
#undef ROCKFRAC_DECLARE_SCRATCH_FIELD
  // Per item, the fields the default pair sums read of a neighbour, packed into one record of
  // kPairRecordDoubles (stages.cpp store_pair_record): three 4-lane loads instead of eleven
  // scattered ones.
  std::vector<double> pair_records;
  // The Jacobi copies for conservative smoothing (docs/engine.md §3.8), 4 per particle:
  // vx [m/s], vy [m/s], rho [kg/m^3], e [J/kg] before the smoothing of this step.
  std::vector<double> smooth_records;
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
