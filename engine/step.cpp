#include "engine/step.h"

#include <chrono>

#include "engine/stages.h"

namespace rockfrac {

const char* stage_name(Stage stage) {
  static const char* const names[] = {"predict",  "ghosts",    "neighbours", "pair sums",
                                      "platen forces", "stress rate", "correct", "material",
                                      "smoothing", "drift",     "time step"};
  return names[static_cast<int>(stage)];
}

namespace {

// Adds the wall time between construction and destruction to one stage's counter.
class StageTimer {
 public:
  StageTimer(Scratch& w, Stage stage)
      : seconds_(w.stage_seconds[static_cast<int>(stage)]),
        start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  double& seconds_;
  std::chrono::steady_clock::time_point start_;
};

template <class F>
void timed(Scratch& w, Stage stage, F&& run_stage) {
  StageTimer timer(w, stage);
  run_stage();
}

}  // namespace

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
  using namespace stages;
  // predict Q to t_n, add the platen ghosts, find neighbours on x^n
  timed(w, Stage::predict, [&] { predict_to_full_step(m, s, w); });
  timed(w, Stage::ghosts, [&] { make_wall_ghosts(m, s, w); });
  timed(w, Stage::neighbours, [&] { find_pair_neighbours(m, w); });
  // rates R^n: pair sums (continuity, momentum, energy, platen reaction), stress rate
  timed(w, Stage::pair_sums, [&] { sum_pair_interactions(m, s, w); });
  timed(w, Stage::platen_forces, [&] { sum_platen_forces(m, s, w); });
  timed(w, Stage::stress_rate, [&] { compute_stress_rate(m, s, w); });
  // Q to t_{n+1/2}, then strength, damage and conservative smoothing
  timed(w, Stage::correct, [&] { correct_to_half_step(m, s); });
  timed(w, Stage::material, [&] { update_strength_and_damage(m, s, w); });
  timed(w, Stage::smoothing, [&] { smooth_conservatively(m, s, w); });
  // x to t_{n+1}, platens move; the fixed dt must still satisfy the CFL condition
  timed(w, Stage::drift, [&] { drift_and_move_platens(m, s); });
  timed(w, Stage::time_step, [&] { check_time_step(m, s, w); });
  s.time += m.dt;
  ++s.step;
}

}  // namespace rockfrac
