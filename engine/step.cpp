#include "engine/step.h"

#include <chrono>
#include <iterator>

#include "engine/stages.h"

namespace rockfrac {

const char* stage_name(Stage stage) {
#define ROCKFRAC_STAGE_NAME(id, name, call) name,
  static const char* const names[] = {ROCKFRAC_STAGES(ROCKFRAC_STAGE_NAME)};
#undef ROCKFRAC_STAGE_NAME
  static_assert(std::size(names) == static_cast<std::size_t>(Stage::count));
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

// The stages of engine/stage_list.h in its order, each timed into w.stage_seconds: predict
// Q to t_n, ghosts, neighbours on x^n; the rates R^n (pair sums, platen forces, stress rate);
// Q to t_{n+1/2}, material, smoothing; drift x to t_{n+1}; the CFL check of the fixed dt.
void step(const Model& m, State& s, Scratch& w) {
  using namespace stages;
#define ROCKFRAC_RUN_STAGE(id, name, call) timed(w, Stage::id, [&] { call; });
  ROCKFRAC_STAGES(ROCKFRAC_RUN_STAGE)
#undef ROCKFRAC_RUN_STAGE
  s.time += m.dt;
  ++s.step;
}

}  // namespace rockfrac
