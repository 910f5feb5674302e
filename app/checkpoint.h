// checkpoint.bin: what `rockfrac run --resume DIR` needs to continue a run exactly where it
// stopped, at a frame boundary, so the resumed run's final state hash equals that of the
// uninterrupted run (tests/app/checkpoint_test.cpp).
//
// One file, written atomically: the app's records (the configuration in effect as TOML,
// the frame counter, the tracker, the curve rows so far, the VTK index, the specimen hash
// that the rebuilt Model must reproduce), then the engine State (engine/state.h write_state).
// Scratch is not saved: it is recomputable from State.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/curves.h"
#include "app/run_tracker.h"
#include "engine/state.h"

namespace rockfrac::app {

// One VTK file of the .pvd index: its simulated time and its path relative to the run folder.
struct VtkEntry {
  double time = 0.0;
  std::string file;
  bool operator==(const VtkEntry&) const = default;
};

struct RunCheckpoint {
  std::string version;        // version_text() of the writer
  std::string scenario_file;  // as given on the command line
  std::string config_toml;    // dump_config() of the configuration in effect
  std::uint64_t specimen_hash = 0;
  std::int64_t next_frame = 0;  // frames 0 .. next_frame - 1 are written
  double wall_seconds = 0.0;    // wall time spent so far (all sessions) [s]
  int sessions = 1;             // 1 + the resumes so far
  TrackerState tracker;
  std::vector<CurveRow> curves;
  std::vector<VtkEntry> vtk_files;
  State state;
};

// Writes atomically. Throws OutputError naming the file.
void write_checkpoint(const std::filesystem::path& file, const RunCheckpoint& checkpoint);
// Throws std::runtime_error naming the file and what is wrong.
RunCheckpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace rockfrac::app
