// The stages of step() (docs/engine.md §6). Each works over particle index
// ranges with gather-style loops: every particle sums its own row in a fixed order, so
// results are bitwise identical for any number of OpenMP threads. Exposed for tests that
// drive single stages (e.g. prescribed-kinematics checks of the stress rate).
#pragma once

#include "engine/model.h"
#include "engine/scratch.h"
#include "engine/state.h"

namespace rockfrac::stages {

// Numbered by their position in engine/stage_list.h, the order in which step() calls them.

// 0. predict: Q* = Q^{n-1/2} + dt/2 R^{n-1} (Q* = Q^0 at n = 0); the material projects sigma*
//    with damage frozen; fills the real part of scratch.pair.
void predict_to_full_step(const Model& m, const State& s, Scratch& w);

// 1. ghosts: decide whether the candidate rows must be rebuilt; if so, choose the mirror ghosts
//    (every particle within 2h + skin of a platen plane). Fill the active ghosts (docs/engine.md
//    §5.4).
void make_wall_ghosts(const Model& m, const State& s, Scratch& w);

// 2. neighbours: rebuild the Verlet candidate rows (real particles and ghosts within 2h + skin)
//    with the cell list when due; stage 3 selects the pairs within 2h from them.
void find_pair_neighbours(const Model& m, Scratch& w);

// 3. pair sums over the candidates within 2h, which it stores as the neighbour rows
//    (select_row): continuity (3.2), velocity gradient (3.4), momentum with artificial
//    viscosity (3.3, 3.6), energy (3.7), platen reaction (5.5) of docs/engine.md. Writes R^n
//    into the state's rate fields (except the stress rate) and L into scratch.
void sum_pair_interactions(const Model& m, State& s, Scratch& w);

// The instruction set of the pair sums and conservative smoothing: AVX2 where the CPU has it,
// else baseline x86-64 (SSE2); chosen once at run time, so one binary runs on any x86-64. Both
// compute every vector lane with the same IEEE operations in the same order (no FMA), so the
// results are bitwise the same.
enum class PairLoopIsa { baseline, avx2 };
PairLoopIsa pair_loop_isa();
// For the test that compares them: use `isa` from now on (AVX2 only where the CPU has it);
// returns the one in use.
PairLoopIsa set_pair_loop_isa(PairLoopIsa isa);

// 4. platen forces: sum the per-particle platen reactions of stage 3 into
//    scratch.platen_forces, in particle order.
void sum_platen_forces(const Model& m, const State& s, Scratch& w);

// 5. stress rate: plane-stress hypoelastic stress rate with Jaumann terms (docs/engine.md §3.5);
//    completes R^n.
void compute_stress_rate(const Model& m, State& s, const Scratch& w);

// 6. correct: Q^{n+1/2} = Q^{n-1/2} + dt R^n (Q^{1/2} = Q^0 + dt/2 R^0 at n = 0). Throws
//    StepError on a non-finite value.
void correct_to_half_step(const Model& m, State& s);

// 7. material: strength check, return mapping and damage (docs/materials.md §1). Adds the
//    plastic work sigma_new : C^-1 (sigma_trial - sigma_new) / rho to the dissipation field.
void update_strength_and_damage(const Model& m, State& s, Scratch& w);

// 8. smoothing: conservative smoothing of vx, vy, rho, e over real pairs, Jacobi
//    (docs/engine.md §3.8).
void smooth_conservatively(const Model& m, State& s, Scratch& w);

// 9. drift: x^{n+1} = x^n + dt v^{n+1/2}; platens move with their midpoint speed; particles
//    past a platen are put back 0.05 dx inside with the platen's velocity.
void drift_and_move_platens(const Model& m, State& s);

// 10. time step: the fixed dt must satisfy dt <= C h / max_i(c_i + |v_i|) (docs/engine.md
//     §3.9); throws StepError.
void check_time_step(const Model& m, const State& s, Scratch& w);

}  // namespace rockfrac::stages
