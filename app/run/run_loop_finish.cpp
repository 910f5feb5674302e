// The game loop (app/run/run_loop_impl.h), [finish] the final checkpoint, the animations,
// summary.json, the result lines, the exit code.
#include "app/run/run_loop_impl.h"

namespace rockfrac::app {

namespace fs = std::filesystem;
using namespace run_loop_detail;

// Interrupts are polled at every stage of the end, so that a signal during the last
// frame, the checkpoint or the animation still ends the run "interrupted" (exit 130): the
// checkpoint then holds the stop criterion, and --resume only makes what is missing.
int RunLoop::Impl::finish() {
  progress.finish();
  finishing = true;
  poll_interrupts();
  const bool reached_stop = is_stop_criterion(tracker.stop);
  write_final_checkpoint();
  if (reached_stop && interrupts == 0 && error.empty() && renderer && config.output.animation) {
    const AnimationResult animation = finish_animations();
    if (!animation.note.empty()) *io.err << "rockfrac run: " << animation.note << "\n";
  }
  animation_stream.reset();  // one not finished: its encoders killed, no animation from it
  poll_interrupts();
  const std::string status = !error.empty() || failure         ? "failed"
                             : reached_stop && interrupts == 0 ? "complete"
                                                               : "interrupted";
  const SummaryWrite written = write_summary(status);
  print_result(status, written);
  if (!error.empty() || failure) return exit_run_failed;
  return status == "complete" ? exit_ok : exit_interrupted;
}

// The stream's animations when it got every frame (the frames are flushed by the final
// checkpoint), else the animations made from the PNG files.
AnimationResult RunLoop::Impl::finish_animations() {
  const std::vector<std::string> fields = field_names();
  const double fps = config.output.animation_fps;
  auto interrupted = [this] { return poll_interrupts() > 0; };
  if (animation_stream && animation_stream->encodes(fields, fps)) {
    std::optional<AnimationResult> streamed = animation_stream->finish(next_frame, interrupted);
    if (streamed) return *streamed;
  }
  animation_stream.reset();
  return make_animations(dir, fields, fps, io.ffmpeg, interrupted);
}

std::vector<std::string> RunLoop::Impl::field_names() const {
  std::vector<std::string> names;
  for (const RenderField f : config.output.fields) names.emplace_back(render_field_name(f));
  return names;
}

// After an output error the state may be past outputs that failed (rows of curves.csv, a
// frame), so a new checkpoint could claim what is not on disk: checkpoint.bin stays the
// last good one. Every other end is a frame boundary with its outputs written.
void RunLoop::Impl::write_final_checkpoint() {
  try {
    if (tracker.stop == StopReason::output_error)
      flush_frames();
    else
      checkpoint();
  } catch (const std::exception& e) {
    note_error(e.what());
  }
}

void RunLoop::Impl::note_error(const std::string& what) {
  if (error.empty()) error = what;
  *io.err << "rockfrac run: " << what << "\n";
}

// summary.json with the outputs as they are on disk now.
SummaryWrite RunLoop::Impl::write_summary(const std::string& status) {
  RunSummaryInputs in;
  in.scenario_file = request.scenario_file.string();
  in.config = &config;
  in.model = model.get();
  in.state = &state;
  in.tracker = &tracker;
  in.status = status;
  in.frames = next_frame;
  in.wall_seconds = wall_seconds();
  in.stepping_seconds = stepping_seconds;
  in.session_steps = session_steps;
  in.threads = omp_get_max_threads();
  in.sessions = sessions;
  in.fragments = find_fragments(*model, state, 1.0, config.probes.fragment_min_particles);
  in.fragment_min_particles = config.probes.fragment_min_particles;
  in.failure = failure;
  in.error = error;
  in.outputs = list_run_outputs(dir);
  if (std::find(in.outputs.begin(), in.outputs.end(), "summary.json") == in.outputs.end())
    in.outputs.push_back("summary.json");  // the file being written
  std::sort(in.outputs.begin(), in.outputs.end());
  in.checkpoint_frame = checkpoint_frame;
  in.curves = &curves;
  const SummaryWrite written = write_run_summary(dir / "summary.json", in);
  if (status == "running" && !written.written)
    throw OutputError("cannot write " + (dir / "summary.json").string() + ": " + written.error);
  return written;
}

// The result lines; the outputs named are those on disk now.
void RunLoop::Impl::print_result(const std::string& status, const SummaryWrite& summary) const {
  std::ostream& out = *io.out;
  out << config.scenario.name << ": " << status << " (stop: " << stop_reason_name(tracker.stop)
      << ") after " << state.step << " steps, t = " << short_number(state.time * 1e6) << " us, "
      << next_frame << " frames, " << format_duration(wall_seconds()) << " wall\n";
  if (tracker.peak.step >= 0)
    out << "  peak force " << short_number(tracker.peak.force) << " N/m, strength "
        << short_number(tracker.peak.stress / 1e6)
        << " MPa at t = " << short_number(tracker.peak.time * 1e6) << " us (nominal strain "
        << short_number(tracker.peak.nominal_strain) << ")\n";
  if (tracker.first_crack.found)
    out << "  first crack (" << tracker.first_crack.particles
        << " particles) at t = " << short_number(tracker.first_crack.time * 1e6) << " us, "
        << short_number(first_crack_fraction_of_peak(tracker)) << " of the peak force\n";
  if (tracker.first_gap.found)
    out << "  first gap (" << tracker.first_gap.particles
        << " opened pairs) at t = " << short_number(tracker.first_gap.time * 1e6) << " us, "
        << short_number(first_gap_fraction_of_peak(tracker)) << " of the peak force\n";
  if (tracker.onset.found)
    out << "  damage onset (" << tracker.onset.particles << " particles with D > 0) at "
        << short_number(onset_fraction_of_peak(tracker)) << " of the peak force, centroid "
        << short_number(tracker.onset.distance_over_width) << " D from the centre\n";
  if (tracker.peak.step >= 0 && model->test != LoadingTest::none)
    out << "  platen forces up to the peak: max |P_top - P_bot| = "
        << short_number(100 * platen_imbalance_to_peak(tracker)) << " % of P_max\n";
  std::string names;
  for (const std::string& name : list_run_outputs(dir)) {
    const bool stale = name == "summary.json" && !summary.written;
    names += (names.empty() ? "" : ", ") + name + (stale ? " (not updated: status running)" : "");
  }
  out << "  outputs in " << dir.string() << ": " << (names.empty() ? "none" : names) << "\n";
  if (!summary.written)
    out << "  summary.json could not be written (" << summary.error << ")\n";
  else if (summary.in_place)
    out << "  summary.json was written over the old one in place (a new file could not be: "
        << summary.error << ")\n";
  if (status != "complete" && checkpoint_frame >= 0 && !failure)
    out << "  continue with: rockfrac run " << request.scenario_file.string() << " --resume "
        << dir.string() << " (from frame " << checkpoint_frame << ")\n";
}

}  // namespace rockfrac::app
