// The game loop (app/run/run_loop_impl.h), [start] a fresh run or a resumed one, and the output
// folder set-up.
#include "app/run/run_loop_impl.h"

namespace rockfrac::app {

namespace fs = std::filesystem;
using namespace run_loop_detail;

int RunLoop::Impl::start() {
  session_start = last_checkpoint = io.wall_clock();
  try {
    prepare_output_folder(dir);
    if (request.resume_dir)
      resume();
    else
      start_fresh();
  } catch (const RequestProblem& p) {
    *io.err << "rockfrac run: " << p.message << "\n";
    return exit_usage;
  } catch (const RunFolderProblem& p) {
    *io.err << "rockfrac run: " << p.what() << "\n";
    return exit_usage;
  } catch (const ConfigError& e) {
    for (const Diagnostic& d : e.diagnostics()) *io.err << d.format() << "\n";
    return exit_usage;
  } catch (const CheckpointError& e) {  // corrupt, truncated, another format: bad input
    *io.err << "rockfrac run: " << e.what() << "\n";
    return exit_usage;
  } catch (const OutputError& e) {
    *io.err << "rockfrac run: " << e.what() << "\n";
    return exit_run_failed;
  } catch (const WorkCancelled& e) {  // SIGINT/SIGTERM while the specimen was generated
    *io.err << "rockfrac run: " << e.what() << "; no output was written\n";
    return exit_interrupted;
  } catch (const std::bad_alloc&) {
    *io.err << "rockfrac run: " << out_of_memory_message(request.scenario.config) << "\n";
    return exit_run_failed;
  } catch (const std::exception& e) {
    *io.err << "rockfrac run: cannot start '" << request.scenario.config.scenario.name
            << "': " << e.what() << "\n";
    return exit_run_failed;
  }
  return -1;
}

// The folder checks come in this order so that each message is the most useful one: a
// folder or a link named checkpoint.bin is not an unfinished run, and an unfinished run
// of an older version (a checkpoint without summary.json) is one to resume.
void RunLoop::Impl::start_fresh() {
  check_run_folder(dir, false);
  refuse_unfinished_run();
  check_run_folder(dir, true);
  remove_run_outputs(dir);
  config = request.scenario.config;
  model = std::make_unique<Model>(build_run_model(config, build_monitor()));
  begin_run();
}

// Interrupts stop the specimen's generation (signals are blocked and only polled here);
// its progress lines go to the progress output.
WorkMonitor RunLoop::Impl::build_monitor() {
  WorkMonitor monitor;
  monitor.cancelled = [this] { return io.take_interrupts && io.take_interrupts() > 0; };
  monitor.progress = [this](const std::string& line) { progress.note("rockfrac run: " + line); };
  return monitor;
}

// A folder with a checkpoint but no complete summary holds work a new run would destroy.
void RunLoop::Impl::refuse_unfinished_run() const {
  const fs::path checkpoint = dir / "checkpoint.bin";
  std::error_code ec;
  if (!fs::exists(checkpoint, ec)) return;
  const std::string read = summary_status();
  if (read == "complete") return;
  const std::string status = read.empty() ? "no summary.json" : "status " + read;
  throw RequestProblem{dir.string() + " holds an unfinished run (checkpoint.bin, " + status +
                       "); continue it with `rockfrac run " + request.scenario_file.string() +
                       " --resume " + dir.string() +
                       "`, or remove the folder or choose another --out"};
}

// State at t = 0, frame 0 written.
void RunLoop::Impl::begin_run() {
  apply_live_parameters(*model, config);
  apply_threads();
  state = initial_state(*model);
  scratch = make_scratch(*model);
  tracker = {};
  curves.clear();
  vtk_files.clear();
  next_frame = 0;
  checkpoint_frame = -1;
  session_first_step = 0;
  session_first_time = 0.0;
  write_summary("running");
  open_outputs();
  start_animation_stream();
  curves.push_back(sample_curve_row(*model, state, scratch, config.probes.crack_damage));
  write_frame();
}

// A run from frame 0 encodes its animations as its frames come (app/run/animation_stream.h);
// a restart's earlier stream ends here (its frames are in previous/), and a resumed session
// has none: its animations are made from the PNG files at the end.
void RunLoop::Impl::start_animation_stream() {
  animation_stream.reset();
  if (!renderer || !config.output.animation) return;
  animation_stream =
      AnimationStream::start(dir, field_names(), config.output.animation_fps, io.ffmpeg);
}

void RunLoop::Impl::resume() {
  const fs::path file = dir / "checkpoint.bin";
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw RequestProblem{"nothing to resume: " + dir.string() +
                         " has no checkpoint.bin (a run writes one every "
                         "output.checkpoint_every frames, on Ctrl-C and at its end)"};
  check_run_folder(dir, false);
  RunCheckpoint ck = read_checkpoint(file);
  const LoadedScenario saved = load_scenario_text(ck.config_toml, file.string());
  const ConfigDiff diff = diff_configs(saved.config, request.scenario.config);
  if (diff.needs_restart())
    throw RequestProblem{
        "cannot resume " + dir.string() + " with " + request.scenario_file.string() +
        ": restart keys differ from the checkpoint's (" + describe_changes(diff.restart_changes()) +
        "); resume with the scenario the run was made with, or start a new "
        "run"};
  steps_done = is_stop_criterion(ck.tracker.stop) && !stop_criteria_changed(diff);
  if (steps_done && summary_status() == "complete")
    throw RequestProblem{dir.string() + " is complete (stop: " + stop_reason_name(ck.tracker.stop) +
                         "); to go on, raise the stop criterion (stop.* keys, live) in the "
                         "scenario or with --set"};
  config = request.scenario.config;
  model = std::make_unique<Model>(build_run_model(config, build_monitor()));
  if (specimen_hash(*model->specimen) != ck.specimen_hash)
    throw CheckpointError("checkpoint " + file.string() +
                          ": the rebuilt specimen differs from the checkpoint's (hash " +
                          hash_hex(specimen_hash(*model->specimen)) + " vs " +
                          hash_hex(ck.specimen_hash) + ")");
  if (ck.state.size() != static_cast<std::size_t>(model->particle_count))
    throw CheckpointError("checkpoint " + file.string() + ": the state holds " +
                          std::to_string(ck.state.size()) + " particles, the model of " +
                          request.scenario_file.string() + " " +
                          std::to_string(model->particle_count));
  apply_live_parameters(*model, config);
  apply_threads();
  state = std::move(ck.state);
  scratch = make_scratch(*model);
  tracker = ck.tracker;
  if (!steps_done) tracker.stop = StopReason::none;
  curves = std::move(ck.curves);
  vtk_files = std::move(ck.vtk_files);
  next_frame = ck.next_frame;
  checkpoint_frame = ck.next_frame;
  wall_before = ck.wall_seconds;
  sessions = ck.sessions + 1;
  session_first_step = state.step;
  session_first_time = state.time;
  write_summary("running");
  open_outputs();
  remove_frames_from(next_frame);
  progress.note(
      "resuming " + dir.string() + " at frame " + std::to_string(next_frame) +
      ", t = " + short_number(state.time * 1e6) + " us, step " + std::to_string(state.step) +
      (diff.empty() ? "" : "; live changes: " + describe_changes(diff.changes)) +
      (steps_done ? "; its steps are done (stop: " + std::string(stop_reason_name(tracker.stop)) +
                        "): only the animations and the summary remain"
                  : ""));
}

// The status in the folder's summary.json; "" when there is none that reads.
std::string RunLoop::Impl::summary_status() const {
  try {
    return read_run_summary(dir / "summary.json").status;
  } catch (const std::exception&) {
    return "";
  }
}

bool RunLoop::Impl::stop_criteria_changed(const ConfigDiff& diff) {
  return std::any_of(diff.changes.begin(), diff.changes.end(),
                     [](const ConfigChange& c) { return c.key.rfind("stop.", 0) == 0; });
}

// curves.csv from the rows in memory, the frame folder, the renderer and its writer.
void RunLoop::Impl::open_outputs() {
  std::string text = curves_header();
  for (const CurveRow& row : curves) text += format_curve_row(row);
  curves_file.create(dir / "curves.csv", text);
  curves_written = curves.size();
  if (request.render) {
    prepare_output_folder(dir / "frames");
    remove_temporary_files(dir / "frames");
    const OutputConfig& o = config.output;
    if (!writer) writer = std::make_unique<render::AsyncFrameWriter>();
    if (!renderer || renderer->width() != o.image_width || renderer->height() != o.image_height) {
      renderer.reset();  // its thread ends before the next one makes a context
      renderer = std::make_unique<render::AsyncRenderer>(
          o.image_width, o.image_height, kFramesDrawnAhead, kDrawingThreadNice);
    }
  }
  std::error_code ec;
  if (fs::is_directory(dir / "vtk", ec)) remove_temporary_files(dir / "vtk");
  remove_temporary_files(dir);
}

// Frames (and VTK files) a killed session wrote after its checkpoint.
void RunLoop::Impl::remove_frames_from(std::int64_t first) {
  std::error_code ec;
  for (const char* folder : {"frames", "vtk"})
    for (const fs::directory_entry& e : fs::directory_iterator(dir / folder, ec)) {
      const fs::path name = e.path().filename();
      const std::int64_t n = numbered_file_frame(name.string());
      if (n >= first) fs::remove(e.path(), ec);
    }
  std::erase_if(vtk_files, [&](const VtkEntry& e) {
    return numbered_file_frame(fs::path(e.file).filename().string()) >= first;
  });
}

void RunLoop::Impl::apply_threads() {
  omp_set_num_threads(config.run.threads > 0 ? config.run.threads : default_threads);
}

}  // namespace rockfrac::app
