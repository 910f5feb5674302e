// The inside of the game loop (app/run/run_loop.h): RunLoop::Impl, what a run is and holds,
// with its methods by the part of the loop they belong to, one file each:
//   run_loop.cpp          the loop itself (run) and RunLoop's accessors
//   run_loop_start.cpp    [start]   a fresh run or a resumed one, the output folder set-up
//   run_loop_steps.cpp    [steps]   the steps and probes of one frame, interrupts, a step error
//   run_loop_outputs.cpp  [outputs] curve rows, frames, VTK, checkpoints, the progress line
//   run_loop_reload.cpp   [reload]  --watch: live edits and restarts
//   run_loop_finish.cpp   [finish]  final checkpoint, animations, summary.json, the exit code
// Private to those files: nothing else includes it.
#pragma once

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
#include "app/run/animation_stream.h"
#include "app/run/checkpoint.h"
#include "app/run/frame_schedule.h"
#include "app/run/frame_views.h"
#include "app/run/progress.h"
#include "app/run/run_folder.h"
#include "app/run/run_loop.h"
#include "app/run/run_summary.h"
#include "app/run/vtk_output.h"
#include "app/sys/atomic_file.h"
#include "engine/analysis.h"
#include "engine/format.h"
#include "engine/probes.h"
#include "engine/step.h"
#include "render/frame_writer.h"
#include "render/async_renderer.h"

namespace rockfrac::app {

// Helpers of the loop's files (defined in run_loop.cpp).
namespace run_loop_detail {

// A request the loop refuses before it starts (exit code 2).
struct RequestProblem {
  std::string message;
};

// `monitor` reaches the seed generation, the one part of the build that can take long.
Model build_run_model(const ScenarioConfig& c, const WorkMonitor& monitor = {});

// The live keys of the Model (engine/model.h): viscosity, smoothing, platen speed.
void apply_live_parameters(Model& m, const ScenarioConfig& c);

// "key before -> after, ..."
std::string describe_changes(const std::vector<ConfigChange>& changes);

// Four significant digits.
std::string short_number(double v);

}  // namespace run_loop_detail

// The drawing thread (render/async_renderer.h) runs at this nice value and may be this many
// frames behind the steps before the loop waits for it; the checkpoints (every
// output.checkpoint_every frames) wait for every frame anyway (docs/performance.md "Frames").
inline constexpr std::size_t kFramesDrawnAhead = 4;
inline constexpr int kDrawingThreadNice = 19;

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
  std::filesystem::path dir;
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
  // Destroyed in reverse order: the renderer's thread hands its last images to the writer,
  // whose workers hand their files to the stream.
  std::unique_ptr<AnimationStream> animation_stream;
  std::unique_ptr<render::AsyncFrameWriter> writer;
  std::unique_ptr<render::AsyncRenderer> renderer;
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

  // --- [start] run_loop_start.cpp
  int start();
  void start_fresh();
  WorkMonitor build_monitor();
  void refuse_unfinished_run() const;
  void begin_run();
  void resume();
  std::string summary_status() const;
  static bool stop_criteria_changed(const ConfigDiff& diff);
  void open_outputs();
  void start_animation_stream();
  void remove_frames_from(std::int64_t first);
  void apply_threads();

  // --- [steps] run_loop_steps.cpp
  bool advance_frame();
  int poll_interrupts();
  void record_failure(const StepError& e);

  // --- [outputs] run_loop_outputs.cpp
  void write_failure_frame(const State& broken);
  void write_frame();
  void render_fields(const State& s, std::int64_t frame);
  void write_vtk_if_due();
  void flush_frames();
  void checkpoint();
  bool checkpoint_due() const;
  double wall_seconds() const;
  void report_progress();
  void set_message(std::string text, bool is_error);

  // --- [reload] run_loop_reload.cpp
  void poll_watcher();
  void restart(const ScenarioConfig& next, const ConfigDiff& diff);
  void archive_outputs();

  // --- [finish] run_loop_finish.cpp
  int finish();
  AnimationResult finish_animations();
  std::vector<std::string> field_names() const;
  void write_final_checkpoint();
  void note_error(const std::string& what);
  SummaryWrite write_summary(const std::string& status);
  void print_result(const std::string& status, const SummaryWrite& summary) const;

  // --- the loop (run_loop.cpp)
  int run();

  const RunLoop* owner = nullptr;
};

}  // namespace rockfrac::app
