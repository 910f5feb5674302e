// The game loop (app/run_loop.h). Layout of this file:
//   [start]    fresh run or resume, output folder set-up
//   [frame]    steps and probes of one frame, then its outputs
//   [reload]   --watch: live edits and restarts
//   [finish]   checkpoint, animation, summary, exit code
#include "app/run/run_loop.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>
#include <system_error>

#include "app/config/memory_estimate.h"
#include "app/run/animation.h"
#include "app/run/checkpoint.h"
#include "app/run/frame_schedule.h"
#include "app/run/frame_views.h"
#include "app/run/progress.h"
#include "app/run/run_folder.h"
#include "app/run/run_summary.h"
#include "app/run/vtk_output.h"
#include "app/sys/atomic_file.h"
#include "engine/analysis.h"
#include "engine/format.h"
#include "engine/probes.h"
#include "engine/step.h"
#include "render/frame_writer.h"
#include "render/renderer.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace {

// A request the loop refuses before it starts (exit code 2).
struct RequestProblem {
  std::string message;
};

// `monitor` reaches the seed generation, the one part of the build that can take long.
Model build_run_model(const ScenarioConfig& c, const WorkMonitor& monitor = {}) {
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

// Frame number of a file named <field>_NNNNN.png, or -1.
std::int64_t frame_number(const fs::path& file) {
  const std::string name = file.filename().string();
  const auto underscore = name.rfind('_');
  if (underscore == std::string::npos || file.extension() != ".png") return -1;
  const std::string digits = name.substr(underscore + 1, name.size() - underscore - 5);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stoll(digits);
}

}  // namespace

fs::path frame_path(const fs::path& run_dir, std::string_view field, std::int64_t frame) {
  char number[32];
  std::snprintf(number, sizeof number, "_%05lld.png", static_cast<long long>(frame));
  return run_dir / "frames" / (std::string(field) + number);
}

struct RunLoop::Impl {
  Impl(const RunRequest& r, LoopIo loop_io)
      : request(r),
        io(std::move(loop_io)),
        dir(r.out_dir),
        progress(*io.err, io.terminal, r.scenario.config.scenario.name) {
    if (!io.wall_clock)
      io.wall_clock = [] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
      };
    default_threads = omp_get_max_threads();
  }

  // --- what the run is
  RunRequest request;
  LoopIo io;
  fs::path dir;
  ScenarioConfig config;
  std::unique_ptr<Model> model;
  State state;
  Scratch scratch;
  TrackerState tracker;
  std::vector<CurveRow> curves;
  std::vector<VtkEntry> vtk_files;
  std::int64_t next_frame = 0;

  // --- outputs
  AppendFile curves_file;
  std::size_t curves_written = 0;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<render::AsyncFrameWriter> writer;
  ProgressLine progress;
  std::string message;
  bool message_error = false;
  ReloadResult last_reload;

  // --- bookkeeping of this session
  int default_threads = 1;
  int interrupts = 0;
  int sessions = 1;
  double wall_before = 0.0;  // wall time of earlier sessions [s]
  double session_start = 0.0;
  double last_checkpoint = 0.0;
  double stepping_seconds = 0.0;
  std::int64_t session_steps = 0;
  std::int64_t session_first_step = 0;
  double session_first_time = 0.0;
  std::optional<StepFailure> failure;
  std::string error;
  std::int64_t checkpoint_frame = -1;  // next_frame of checkpoint.bin on disk; -1: none
  bool steps_done = false;             // resumed after the last step: only the end's outputs remain
  bool finishing = false;              // in finish(): interrupts skip the animation

  // ---------------------------------------------------------------- [start]

  int start() {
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
  void start_fresh() {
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
  WorkMonitor build_monitor() {
    WorkMonitor monitor;
    monitor.cancelled = [this] { return io.take_interrupts && io.take_interrupts() > 0; };
    monitor.progress = [this](const std::string& line) { progress.note("rockfrac run: " + line); };
    return monitor;
  }

  // A folder with a checkpoint but no complete summary holds work a new run would destroy.
  void refuse_unfinished_run() const {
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
  void begin_run() {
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
    curves.push_back(sample_curve_row(*model, state, scratch, config.probes.crack_damage));
    write_frame();
  }

  void resume() {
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
      throw RequestProblem{"cannot resume " + dir.string() + " with " +
                           request.scenario_file.string() +
                           ": restart keys differ from the checkpoint's (" +
                           describe_changes(diff.restart_changes()) +
                           "); resume with the scenario the run was made with, or start a new "
                           "run"};
    steps_done = is_stop_criterion(ck.tracker.stop) && !stop_criteria_changed(diff);
    if (steps_done && summary_status() == "complete")
      throw RequestProblem{dir.string() +
                           " is complete (stop: " + stop_reason_name(ck.tracker.stop) +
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
  std::string summary_status() const {
    try {
      return read_run_summary(dir / "summary.json").status;
    } catch (const std::exception&) {
      return "";
    }
  }

  static bool stop_criteria_changed(const ConfigDiff& diff) {
    return std::any_of(diff.changes.begin(), diff.changes.end(),
                       [](const ConfigChange& c) { return c.key.rfind("stop.", 0) == 0; });
  }

  // curves.csv from the rows in memory, the frame folder, the renderer and its writer.
  void open_outputs() {
    std::string text = curves_header();
    for (const CurveRow& row : curves) text += format_curve_row(row);
    curves_file.create(dir / "curves.csv", text);
    curves_written = curves.size();
    if (request.render) {
      prepare_output_folder(dir / "frames");
      remove_temporary_files(dir / "frames");
      const OutputConfig& o = config.output;
      if (!renderer || renderer->width() != o.image_width || renderer->height() != o.image_height)
        renderer = std::make_unique<render::Renderer>(o.image_width, o.image_height);
      if (!writer) writer = std::make_unique<render::AsyncFrameWriter>();
    }
    std::error_code ec;
    if (fs::is_directory(dir / "vtk", ec)) remove_temporary_files(dir / "vtk");
    remove_temporary_files(dir);
  }

  // Frames (and VTK files) a killed session wrote after its checkpoint.
  void remove_frames_from(std::int64_t first) {
    std::error_code ec;
    for (const char* folder : {"frames", "vtk"})
      for (const fs::directory_entry& e : fs::directory_iterator(dir / folder, ec)) {
        const fs::path name = e.path().filename();
        const std::int64_t n = frame_number(fs::path(name).replace_extension(".png"));
        if (n >= first) fs::remove(e.path(), ec);
      }
    std::erase_if(vtk_files, [&](const VtkEntry& e) {
      return frame_number(fs::path(e.file).replace_extension(".png")) >= first;
    });
  }

  void apply_threads() {
    omp_set_num_threads(config.run.threads > 0 ? config.run.threads : default_threads);
  }

  // ---------------------------------------------------------------- [frame]

  // Steps of one frame and their probes. False when the frame was abandoned (a StepError,
  // a second interrupt): the state is then that of the frame's start.
  bool advance_frame() {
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

  int poll_interrupts() {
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

  void record_failure(const StepError& e) {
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

  // The broken state as frame next_frame (the checkpoint keeps next_frame, so a resumed run
  // overwrites it).
  void write_failure_frame(const State& broken) {
    try {
      render_fields(broken, next_frame);
    } catch (const std::exception& e) {
      progress.note("rockfrac run: could not draw the failed state: " + std::string(e.what()));
    }
  }

  // Curve rows, frames, VTK of the state; then next_frame advances.
  void write_frame() {
    std::string rows;
    for (std::size_t i = curves_written; i < curves.size(); ++i)
      rows += format_curve_row(curves[i]);
    curves_file.append(rows);
    curves_written = curves.size();
    render_fields(state, next_frame);
    write_vtk_if_due();
    ++next_frame;
  }

  void render_fields(const State& s, std::int64_t frame) {
    if (!renderer) return;
    const FrameGeometry geometry = frame_geometry(*model, config.output);
    std::optional<render::Overlay> overlay;
    if (config.output.overlay)
      overlay = run_overlay(
          {config.scenario.name, &config, model.get(), &s, &curves, message, message_error});
    for (const RenderField field : config.output.fields) {
      const render::View view = field_view(field, *model, s, config.output, geometry);
      render::Image image = renderer->render(view, overlay ? &*overlay : nullptr);
      writer->submit(frame_path(dir, render_field_name(field), frame).string(), std::move(image));
    }
  }

  void write_vtk_if_due() {
    const int every = config.output.vtk_every;
    if (every <= 0 || next_frame % every != 0) return;
    prepare_output_folder(dir / "vtk");
    char name[32];
    std::snprintf(name, sizeof name, "vtk/state_%05lld.vtu", static_cast<long long>(next_frame));
    write_file_atomically(dir / name, [&](std::ostream& out) { write_vtu(out, *model, state); });
    std::erase_if(vtk_files, [&](const VtkEntry& e) { return e.file == name; });
    vtk_files.push_back({state.time, name});
    write_file_atomically(dir / "states.pvd", pvd_index(vtk_files));
  }

  void flush_frames() {
    if (!writer) return;
    try {
      writer->flush();
    } catch (const std::runtime_error& e) {
      throw OutputError(e.what());
    }
  }

  void checkpoint() {
    flush_frames();  // the checkpoint claims frames 0 .. next_frame - 1: they must be on disk
    RunCheckpoint ck;
    ck.version = version_text();
    ck.scenario_file = request.scenario_file.string();
    ck.config_toml = dump_config(config);
    ck.specimen_hash = specimen_hash(*model->specimen);
    ck.next_frame = next_frame;
    ck.wall_seconds = wall_seconds();
    ck.sessions = sessions;
    ck.tracker = tracker;
    ck.curves = curves;
    ck.vtk_files = vtk_files;
    ck.state = state;
    write_checkpoint(dir / "checkpoint.bin", ck);
    checkpoint_frame = next_frame;
    last_checkpoint = io.wall_clock();
  }

  bool checkpoint_due() const {
    const OutputConfig& o = config.output;
    if (o.checkpoint_every > 0 && next_frame % o.checkpoint_every == 0) return true;
    return o.checkpoint_minutes > 0 &&
           io.wall_clock() - last_checkpoint >= 60 * o.checkpoint_minutes;
  }

  double wall_seconds() const { return wall_before + io.wall_clock() - session_start; }

  void report_progress() {
    ProgressSample p;
    p.time = state.time;
    p.expected_end = expected_end_time(config, *model);
    p.frame = next_frame - 1;
    const double elapsed = io.wall_clock() - session_start;
    const double steps = static_cast<double>(state.step - session_first_step);
    if (elapsed > 0 && steps > 0) {
      p.steps_per_second = steps / elapsed;
      const double done = state.time - session_first_time;
      if (p.expected_end > state.time && done > 0)
        p.eta_seconds = (p.expected_end - state.time) / done * elapsed;
    }
    p.peak_stress = tracker.peak.stress;
    const LoadingConfig& l = config.simulation.loading;
    p.may_end_earlier = model->test != LoadingTest::none &&
                        (l.stop_post_peak_fraction > 0 || l.stop_post_peak_strain_ratio > 0);
    progress.update(p);
  }

  void set_message(std::string text, bool is_error) {
    message = std::move(text);
    message_error = is_error;
  }

  // ---------------------------------------------------------------- [reload]

  void poll_watcher() {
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
    last_reload.outcome = diff.empty()           ? "unchanged"
                          : diff.needs_restart() ? "restarted"
                                                 : "applied";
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

  void restart(const ScenarioConfig& next, const ConfigDiff& diff) {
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
  void archive_outputs() {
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

  // ---------------------------------------------------------------- [finish]

  // Interrupts are polled at every stage of the end, so that a signal during the last
  // frame, the checkpoint or the animation still ends the run "interrupted" (exit 130): the
  // checkpoint then holds the stop criterion, and --resume only makes what is missing.
  int finish() {
    progress.finish();
    finishing = true;
    poll_interrupts();
    const bool reached_stop = is_stop_criterion(tracker.stop);
    write_final_checkpoint();
    AnimationResult animation;
    if (reached_stop && interrupts == 0 && error.empty() && renderer && config.output.animation) {
      std::vector<std::string> fields;
      for (const RenderField f : config.output.fields) fields.emplace_back(render_field_name(f));
      animation = make_animations(dir, fields, config.output.animation_fps, io.ffmpeg,
                                  [this] { return poll_interrupts() > 0; });
      if (!animation.note.empty()) *io.err << "rockfrac run: " << animation.note << "\n";
    }
    poll_interrupts();
    const std::string status = !error.empty() || failure         ? "failed"
                               : reached_stop && interrupts == 0 ? "complete"
                                                                 : "interrupted";
    const SummaryWrite written = write_summary(status);
    print_result(status, written);
    if (!error.empty() || failure) return exit_run_failed;
    return status == "complete" ? exit_ok : exit_interrupted;
  }

  // After an output error the state may be past outputs that failed (rows of curves.csv, a
  // frame), so a new checkpoint could claim what is not on disk: checkpoint.bin stays the
  // last good one. Every other end is a frame boundary with its outputs written.
  void write_final_checkpoint() {
    try {
      if (tracker.stop == StopReason::output_error)
        flush_frames();
      else
        checkpoint();
    } catch (const std::exception& e) {
      note_error(e.what());
    }
  }

  void note_error(const std::string& what) {
    if (error.empty()) error = what;
    *io.err << "rockfrac run: " << what << "\n";
  }

  // summary.json with the outputs as they are on disk now.
  SummaryWrite write_summary(const std::string& status) {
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
    const SummaryWrite written = write_run_summary(dir / "summary.json", in);
    if (status == "running" && !written.written)
      throw OutputError("cannot write " + (dir / "summary.json").string() + ": " + written.error);
    return written;
  }

  // The result lines; the outputs named are those on disk now.
  void print_result(const std::string& status, const SummaryWrite& summary) const {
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

  // ---------------------------------------------------------------- the loop

  int run() {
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

  const RunLoop* owner = nullptr;
};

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
