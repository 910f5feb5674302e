// The game loop (app/run/run_loop_impl.h), [reload] --watch: live edits and restarts.
#include "app/run/run_loop_impl.h"

namespace rockfrac::app {

namespace fs = std::filesystem;
using namespace run_loop_detail;

void RunLoop::Impl::poll_watcher() {
  if (!io.watcher) return;
  std::optional<ScenarioEdit> edit = io.watcher->poll();
  if (!edit) return;
  last_reload = {last_reload.sequence + 1, next_frame, state.time, "invalid", {}, {}, {}};
  if (!edit->scenario) {
    last_reload.errors = edit->diagnostics;
    set_message("reload failed, settings kept: " + edit->first_error, true);
    progress.note(
        "rockfrac run: the edited scenario is not valid; the run goes on with the "
        "previous settings:\n" +
        edit->error);
    return;
  }
  io.watcher->watch(edit->scenario->files);
  const ConfigDiff diff = diff_configs(config, edit->scenario->config);
  last_reload.changes = diff.changes;
  last_reload.outcome = diff.empty() ? "unchanged" : diff.needs_restart() ? "restarted" : "applied";
  if (diff.empty()) {
    set_message("scenario saved: nothing changed", false);
    return;
  }
  if (diff.needs_restart()) {
    restart(edit->scenario->config, diff);
    return;
  }
  config = edit->scenario->config;
  apply_live_parameters(*model, config);
  apply_threads();
  set_message("applied: " + describe_changes(diff.changes), false);
  progress.note("rockfrac run: frame " + std::to_string(next_frame) + ": " + message);
}

void RunLoop::Impl::restart(const ScenarioConfig& next, const ConfigDiff& diff) {
  std::unique_ptr<Model> rebuilt;
  try {
    rebuilt = std::make_unique<Model>(build_run_model(next));
  } catch (const std::exception& e) {
    last_reload.outcome = "restart failed";
    last_reload.error = e.what();
    set_message("restart failed, still running the previous settings: " + std::string(e.what()),
                true);
    progress.note("rockfrac run: " + message);
    return;
  }
  archive_outputs();
  config = next;
  model = std::move(rebuilt);
  set_message("restarted: " + describe_changes(diff.restart_changes()), false);
  progress.note("rockfrac run: " + message + "; the previous run's outputs are in " +
                (dir / "previous").string());
  begin_run();
}

// The replaced run's outputs go to DIR/previous/ (an older previous/ is removed).
void RunLoop::Impl::archive_outputs() {
  flush_frames();
  curves_file.close();
  const fs::path previous = dir / "previous";
  std::error_code ec;
  fs::remove_all(previous, ec);
  fs::create_directories(previous, ec);
  for (const char* name : {"frames", "vtk", "curves.csv", "states.pvd", "checkpoint.bin"})
    if (fs::exists(dir / name, ec)) fs::rename(dir / name, previous / name, ec);
  if (ec)
    throw OutputError("cannot move the outputs to " + previous.string() + ": " + ec.message());
  checkpoint_frame = -1;
}

}  // namespace rockfrac::app
