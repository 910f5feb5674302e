// The game loop (app/run/run_loop_impl.h), [steps] the leap-frog steps and probes of one frame,
// interrupts, a step error.
#include "app/run/run_loop_impl.h"

namespace rockfrac::app {

namespace fs = std::filesystem;
using namespace run_loop_detail;

// Steps of one frame and their probes. False when the frame was abandoned (a StepError,
// a second interrupt): the state is then that of the frame's start.
bool RunLoop::Impl::advance_frame() {
  const State start_state = state;  // O(n) per frame: lets a failed frame be undone
  const TrackerState start_tracker = tracker;
  const std::size_t start_rows = curves.size();
  const std::int64_t steps = steps_per_frame(config, *model);
  const std::int64_t row_every =
      std::max<std::int64_t>(1, steps / config.output.curve_rows_per_frame);
  const double t0 = io.wall_clock();
  auto undo = [&] {
    state = start_state;
    tracker = start_tracker;
    curves.resize(start_rows);
    stepping_seconds += io.wall_clock() - t0;
  };
  try {
    for (std::int64_t k = 0; k < steps; ++k) {
      step(*model, state, scratch);
      ++session_steps;
      const StopReason stop = track_step(*model, state, scratch, config, tracker);
      if ((k + 1) % row_every == 0 || k + 1 == steps || stop != StopReason::none)
        curves.push_back(sample_curve_row(*model, state, scratch, config.probes.crack_damage));
      if (stop != StopReason::none) {
        tracker.stop = stop;
        break;
      }
      if (poll_interrupts() >= 2) {
        undo();
        tracker.stop = StopReason::interrupted;
        progress.note("second interrupt: stopping now, at the start of frame " +
                      std::to_string(next_frame));
        return false;
      }
    }
  } catch (const StepError& e) {
    State broken = std::move(state);
    undo();
    tracker.stop = StopReason::step_error;
    record_failure(e);
    write_failure_frame(broken);
    return false;
  }
  stepping_seconds += io.wall_clock() - t0;
  return true;
}

int RunLoop::Impl::poll_interrupts() {
  const int n = io.take_interrupts ? io.take_interrupts() : 0;
  if (n > 0 && interrupts == 0)
    progress.note(finishing ? "interrupt: writing the checkpoint and the summary, no animation "
                              "(--resume makes it)"
                            : "interrupt: finishing frame " + std::to_string(next_frame) +
                                  ", then writing a checkpoint (interrupt again to stop at "
                                  "once)");
  interrupts += n;
  return interrupts;
}

void RunLoop::Impl::record_failure(const StepError& e) {
  StepFailure f;
  f.stage = e.stage;
  f.particle = e.particle;
  if (e.particle >= 0 && e.particle < model->particle_count) {
    f.specimen_particle = model->specimen_index[e.particle];
    f.x0 = model->x0[e.particle];
    f.y0 = model->y0[e.particle];
  }
  f.step = e.step;
  f.time = e.time;
  f.message = e.what();
  failure = f;
  set_message("step error: stage " + f.stage + ", particle " + std::to_string(f.particle) +
                  ", step " + std::to_string(f.step),
              true);
  progress.note(
      "rockfrac run: the solver stopped: " + f.message + "\n  particle " +
      std::to_string(f.particle) + " is particle " + std::to_string(f.specimen_particle) +
      " of the specimen, at (" + short_number(f.x0 * 1e3) + ", " + short_number(f.y0 * 1e3) +
      ") mm; the checkpoint holds the state at the start of frame " + std::to_string(next_frame) +
      " (resume it with --resume after changing a live key)");
}

}  // namespace rockfrac::app
