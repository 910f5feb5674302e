#include "engine/step.h"

#include "engine/stages.h"

namespace rockfrac {

StepError::StepError(std::string stage_name, int particle_index, std::int64_t step_index,
                     double at_time, const std::string& what)
    : std::runtime_error("stage '" + stage_name + "', particle " +
                         std::to_string(particle_index) + ", step " +
                         std::to_string(step_index) + ", t = " + std::to_string(at_time) +
                         " s: " + what),
      stage(std::move(stage_name)),
      particle(particle_index),
      step(step_index),
      time(at_time) {}

void step(const Model& m, State& s, Scratch& w) {
  // predict Q to t_n, add the platen ghosts, find neighbours on x^n
  stages::predict_to_full_step(m, s, w);
  stages::make_wall_ghosts(m, s, w);
  stages::find_pair_neighbours(m, w);
  // rates R^n: pair sums (continuity, momentum, energy, platen reaction), stress rate
  stages::sum_pair_interactions(m, s, w);
  stages::sum_platen_forces(m, s, w);
  stages::compute_stress_rate(m, s, w);
  // Q to t_{n+1/2}, then strength, damage and conservative smoothing
  stages::correct_to_half_step(m, s);
  stages::update_strength_and_damage(m, s);
  stages::smooth_conservatively(m, s, w);
  // x to t_{n+1}, platens move; the fixed dt must still satisfy the CFL condition
  stages::drift_and_move_platens(m, s);
  stages::check_time_step(m, s, w);
  s.time += m.dt;
  ++s.step;
}

}  // namespace rockfrac
