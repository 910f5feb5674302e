// checkpoint.bin: what `rockfrac run --resume DIR` needs to continue a run exactly where it
// stopped, at a frame boundary, so the resumed run's final state hash equals that of the
// uninterrupted run (tests/app/checkpoint_test.cpp).
//
// One file, written atomically (docs/usage.md "Checkpoint file format"):
//   header   "rockfrac run checkpoint 3\n" (the format number), the payload size (uint64),
//            the zlib crc32 of the payload (uint32)
//   payload  the app's records (the configuration in effect as TOML, the frame counter, the
//            tracker, the curve rows so far, the VTK index, the specimen hash that the rebuilt
//            Model must reproduce), then the engine State (engine/state.h write_state).
// Host byte order. Scratch is not saved: it is recomputable from State.
//
// Reading checks, before anything is used: the format number, the size and the checksum
// (so every flipped or missing byte is caught), then every field: each count against the
// bytes that follow before anything is sized by it, every floating-point value finite,
// ranges (engine/state.h check_state_values; fractions in [0, 1], times >= 0 and within the
// state's time, steps in order and within the state's step, a known stop reason, VTK names
// plain relative paths). A checkpoint that fails any check is refused with CheckpointError.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "app/run/curves.h"
#include "app/run/run_tracker.h"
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

// A checkpoint that cannot be used: "checkpoint FILE: FIELD: problem" (exit code 2).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The bytes of checkpoint.bin (header and payload).
std::string encode_checkpoint(const RunCheckpoint& checkpoint);
// Parses and checks the bytes of a checkpoint; throws CheckpointError "FIELD: problem" on any
// input that is not a valid checkpoint, allocating no more than about the input's size. For
// fuzzing: no file, no other exception type but std::bad_alloc.
RunCheckpoint decode_checkpoint(std::string_view bytes);

// Writes atomically. Throws OutputError naming the file.
void write_checkpoint(const std::filesystem::path& file, const RunCheckpoint& checkpoint);
// Throws CheckpointError naming the file, the field and what is wrong (a file that is not a
// regular file or needs more memory than is available included).
RunCheckpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace rockfrac::app
