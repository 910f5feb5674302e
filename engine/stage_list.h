// The stages of step(), written once, in the order step() calls them (docs/engine.md §6).
//
// X(id, name, call): `id` names the enumerator Stage::id (scratch.h), `name` is what the
// per-stage profile of `rockfrac bench` and tests/bench/step_bench print and what a StepError
// names, `call` runs the stage on the Model m, State s and Scratch w (engine/stages.h). The
// enum, the names and the body of step() are all generated from this table, so their order
// cannot drift apart; the comments of engine/stages.h are numbered by the position here.
#pragma once

#define ROCKFRAC_STAGES(X)                                                                \
  /* predict Q to t_n, add the platen ghosts, find neighbours on x^n */                   \
  X(predict, "predict", predict_to_full_step(m, s, w))                                    \
  X(ghosts, "ghosts", make_wall_ghosts(m, s, w))                                          \
  X(neighbours, "neighbours", find_pair_neighbours(m, w))                                 \
  /* rates R^n: pair sums (continuity, momentum, energy, platen reaction), stress rate */ \
  X(pair_sums, "pair sums", sum_pair_interactions(m, s, w))                               \
  X(platen_forces, "platen forces", sum_platen_forces(m, s, w))                           \
  X(stress_rate, "stress rate", compute_stress_rate(m, s, w))                             \
  /* Q to t_{n+1/2}, then strength, damage and conservative smoothing */                  \
  X(correct, "correct", correct_to_half_step(m, s))                                       \
  X(material, "material", update_strength_and_damage(m, s, w))                            \
  X(smoothing, "smoothing", smooth_conservatively(m, s, w))                               \
  /* x to t_{n+1}, platens move; the fixed dt must still satisfy the CFL condition */     \
  X(drift, "drift", drift_and_move_platens(m, s))                                         \
  X(time_step, "time step", check_time_step(m, s, w))
