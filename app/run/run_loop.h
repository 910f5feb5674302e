// The game loop of `rockfrac run` (architecture.md "The app: a game loop", style-anchors.md
// R8/R9; docs/usage.md describes what the user sees).
//
// One frame = a whole number of fixed leap-frog steps (app/run/frame_schedule.h), each followed
// by the probes (app/run/run_tracker.h); then the curve rows of the frame are appended, every
// field of output.fields is rendered and handed to the PNG writer thread, VTK and
// checkpoints are written when due, and the progress line is redrawn. Batch and watched runs
// take the same path; what a frame shows never depends on the wall clock.
//
// Between frames, with --watch, the scenario files are polled: an invalid edit is reported
// (stderr and the overlay's message line) and the run goes on unchanged; a valid edit that
// changes only live keys is applied at once (viscosity and smoothing coefficients, platen
// speed from the strain rate, outputs, probes and stop criteria); one that changes a
// restart key builds the new Model first and swaps it in only if that succeeds, then starts
// the run again (the replaced run's outputs move to DIR/previous/).
//
// Ctrl-C (SIGINT, SIGTERM) finishes the current frame, flushes every output, writes
// checkpoint.bin and exits 130; a second one stops at once and checkpoints the state of the
// frame's start. Interrupts are also polled through the end of a run (the last frame, the
// final checkpoint, the animation encoding, which is killed): the run then ends
// "interrupted" with the stop criterion in its checkpoint, and --resume makes the missing
// outputs without a step. A StepError (non-finite value, CFL violation) ends the run after
// a last frame of the broken state and a checkpoint of the frame's start; exit 1.
//
// The run folder (app/run/run_folder.h): summary.json is written first (status "running"), so
// that a crash leaves one; after a failed write (a full disk) no new checkpoint is made,
// the summary says what failed (in place over the running one if need be) and the last
// line lists only the outputs on disk; exit 1.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/requests.h"
#include "app/run/curves.h"
#include "app/run/frame_files.h"
#include "app/run/run_tracker.h"
#include "engine/model.h"
#include "engine/state.h"

namespace rockfrac::app {

// The outcome of re-reading edited scenario files: the new scenario, or why it is invalid.
struct ScenarioEdit {
  std::optional<LoadedScenario> scenario;
  std::string error;        // the diagnostics, one per line, when scenario is empty
  std::string first_error;  // the first one, short for the overlay: "message (file:line)"
  std::vector<Diagnostic> diagnostics;  // the same, each with file, line and key
};

// The outcome of the last edit the loop saw (--watch), for observers (app/live/live_view.h).
struct ReloadResult {
  int sequence = 0;         // 1, 2, ... per edit seen; 0: none yet
  std::int64_t frame = -1;  // the frame the edit was seen before (it shows in this frame)
  double time = 0.0;        // simulated time then [s]
  // "applied" (live keys), "restarted", "unchanged", "invalid", "restart failed"
  std::string outcome;
  std::vector<ConfigChange> changes;  // applied / restarted
  std::vector<Diagnostic> errors;     // invalid
  std::string error;                  // restart failed: why the Model could not be built
};

// Tells the loop about edits of the scenario files (--watch). Polled once per frame.
class ScenarioWatcher {
 public:
  virtual ~ScenarioWatcher() = default;
  // nullopt when nothing changed since the last poll.
  virtual std::optional<ScenarioEdit> poll() = 0;
  // The files to watch from now on (an edit may add or drop includes).
  virtual void watch(const std::vector<std::filesystem::path>& files) = 0;
};

// Watches the modification time and size of every file of a LoadedScenario; on a change it
// loads the scenario file again with the same --set overrides.
class FileWatcher final : public ScenarioWatcher {
 public:
  FileWatcher(std::filesystem::path scenario_file, std::vector<Override> overrides,
              const std::vector<std::filesystem::path>& files);
  std::optional<ScenarioEdit> poll() override;
  void watch(const std::vector<std::filesystem::path>& files) override;

 private:
  struct Stamp {
    std::filesystem::path file;
    std::filesystem::file_time_type time;
    std::uintmax_t size = 0;
    bool exists = false;
    bool operator==(const Stamp&) const = default;
  };
  static Stamp stamp(const std::filesystem::path& file);
  std::filesystem::path scenario_file_;
  std::vector<Override> overrides_;
  std::vector<Stamp> stamps_;
};

class RunLoop;

// What the loop talks to besides the run folder; main.cpp fills it for a terminal, tests
// with string streams, a scripted watcher and a scripted interrupt.
struct LoopIo {
  std::ostream* out = nullptr;  // the result lines
  std::ostream* err = nullptr;  // progress, messages, errors
  bool terminal = false;        // err is a terminal: the progress line is redrawn with '\r'
  // SIGINT/SIGTERM that arrived since the last call; polled after every step.
  std::function<int()> take_interrupts;
  ScenarioWatcher* watcher = nullptr;  // --watch
  std::function<double()> wall_clock;  // monotonic seconds; default std::chrono::steady_clock
  std::string ffmpeg = "ffmpeg";       // the encoder of the animations
  std::function<void(const RunLoop&)> on_frame;  // after every frame is written
};

class RunLoop {
 public:
  RunLoop(const RunRequest& request, LoopIo io);
  ~RunLoop();
  RunLoop(const RunLoop&) = delete;
  RunLoop& operator=(const RunLoop&) = delete;

  // Runs (or resumes) to the end; returns the exit code: 0 a stop criterion ended the run,
  // 1 it failed (StepError, an output that cannot be written, a model that cannot be
  // built), 2 a bad request (an unfinished run in the folder, a checkpoint that does not
  // match the scenario), 130 interrupted.
  int run();

  // For observers (LoopIo::on_frame).
  const ScenarioConfig& config() const;
  const Model& model() const;
  const State& state() const;
  const TrackerState& tracker() const;
  const std::vector<CurveRow>& curves() const;
  std::int64_t frames_written() const;  // frames 0 .. frames_written() - 1 exist
  const std::string& message() const;   // the overlay's message line
  bool message_is_error() const;
  const std::filesystem::path& run_dir() const;
  const ReloadResult& last_reload() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rockfrac::app
