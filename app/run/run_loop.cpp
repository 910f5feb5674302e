// The game loop (app/run/run_loop.h): the loop itself and RunLoop's accessors; the parts of
// RunLoop::Impl are in the files listed in app/run/run_loop_impl.h.
#include "app/run/run_loop.h"

#include <cstdio>

#include "app/run/run_loop_impl.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace run_loop_detail {

// `monitor` reaches the seed generation, the one part of the build that can take long.
Model build_run_model(const ScenarioConfig& c, const WorkMonitor& monitor) {
  return build_model(c.simulation, build_specimen(c.simulation, monitor));
}

// The live keys of the Model (engine/model.h): viscosity, smoothing, platen speed.
void apply_live_parameters(Model& m, const ScenarioConfig& c) {
  m.solver.av_alpha = c.simulation.solver.av_alpha;
  m.solver.av_beta = c.simulation.solver.av_beta;
  m.solver.smoothing = c.simulation.solver.smoothing;
  if (m.platens.enabled)
    m.platens.speed = platen_speed_for_rate(c.simulation.loading, m.nominal_length);
}

std::string describe_changes(const std::vector<ConfigChange>& changes) {
  std::string text;
  for (const ConfigChange& c : changes)
    text += (text.empty() ? "" : ", ") + c.key + " " + c.before + " -> " + c.after;
  return text;
}

std::string short_number(double v) { return format_significant(v, 4); }

}  // namespace run_loop_detail

int RunLoop::Impl::run() {
  const int refused = start();
  if (refused >= 0) return refused;
  try {
    if (io.on_frame) io.on_frame(*owner);
    while (tracker.stop == StopReason::none) {
      poll_watcher();
      const bool frame_complete = advance_frame();
      if (frame_complete) write_frame();
      if (io.on_frame) io.on_frame(*owner);
      if (!frame_complete) break;
      if (poll_interrupts() > 0 && tracker.stop == StopReason::none)
        tracker.stop = StopReason::interrupted;
      if (tracker.stop == StopReason::none && checkpoint_due()) checkpoint();
      report_progress();
    }
  } catch (const std::exception& e) {  // outputs that cannot be written, a renderer failure
    tracker.stop = StopReason::output_error;
    note_error(e.what());
  }
  return finish();
}

RunLoop::RunLoop(const RunRequest& request, LoopIo io)
    : impl_(std::make_unique<Impl>(request, std::move(io))) {
  impl_->owner = this;
}
RunLoop::~RunLoop() = default;

int RunLoop::run() { return impl_->run(); }
const ScenarioConfig& RunLoop::config() const { return impl_->config; }
const Model& RunLoop::model() const { return *impl_->model; }
const State& RunLoop::state() const { return impl_->state; }
const TrackerState& RunLoop::tracker() const { return impl_->tracker; }
const std::vector<CurveRow>& RunLoop::curves() const { return impl_->curves; }
std::int64_t RunLoop::frames_written() const { return impl_->next_frame; }
const std::string& RunLoop::message() const { return impl_->message; }
bool RunLoop::message_is_error() const { return impl_->message_error; }
const fs::path& RunLoop::run_dir() const { return impl_->dir; }
const ReloadResult& RunLoop::last_reload() const { return impl_->last_reload; }

}  // namespace rockfrac::app
