// summary.json of a run (docs/usage.md "summary.json" lists every key with its unit), and
// reading it back for the strengths table of a sweep. The only translation unit with
// nlohmann/json besides the sweep runner's reader.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/config/scenario_config.h"
#include "app/run/curves.h"
#include "app/run/run_tracker.h"
#include "engine/analysis.h"
#include "engine/model.h"
#include "engine/state.h"

namespace rockfrac::app {

// Where a failed step broke (engine/step.h StepError), in user terms.
struct StepFailure {
  std::string stage;
  int particle = -1;           // engine index
  int specimen_particle = -1;  // index in particles.csv of `rockfrac specimen`
  double x0 = 0.0, y0 = 0.0;   // its reference position [m]
  std::int64_t step = 0;
  double time = 0.0;  // [s]
  std::string message;
};

struct RunSummaryInputs {
  std::string scenario_file;
  const ScenarioConfig* config = nullptr;
  const Model* model = nullptr;
  const State* state = nullptr;
  const TrackerState* tracker = nullptr;
  std::string status;             // "running", "complete", "interrupted", "failed"
  std::int64_t frames = 0;        // frames written
  double wall_seconds = 0.0;      // all sessions [s]
  double stepping_seconds = 0.0;  // wall time inside step() and the probes, this session [s]
  std::int64_t session_steps = 0;
  int threads = 0;   // OpenMP threads used
  int sessions = 1;  // 1 + the number of resumes
  FragmentSummary fragments;
  int fragment_min_particles = 0;
  std::optional<StepFailure> failure;
  std::string error;                   // any other error that ended the run
  std::vector<std::string> outputs;    // files written, relative to the run folder
  std::int64_t checkpoint_frame = -1;  // the frame checkpoint.bin resumes at; -1: none
  const std::vector<CurveRow>* curves = nullptr;  // the rows of curves.csv (loading_modulus_Pa)
};

// Indented with 2 spaces, or on one line when `compact`.
std::string run_summary_json(const RunSummaryInputs& in, bool compact = false);

// Bytes of spaces after the JSON of a "running" summary (JSON allows trailing white space):
// room that a later summary can be written into in place when the disk is full. The final
// summary adds to the running one at most: status and stop names (~20 B), ~10 peak and
// crack numbers instead of null (~200 B), the error (~300 B), fragment sizes and outputs
// (~300 B); the compact form saves the indentation besides (~2 KB of a 12 KB summary).
inline constexpr std::size_t summary_reserve_bytes = 2048;

struct SummaryWrite {
  bool written = false;
  bool in_place = false;  // over the old summary.json, the atomic write having failed
  std::string error;      // why the atomic write (and the in-place one) failed; names no file
};

// Writes summary.json atomically (app/sys/atomic_file.h). When that fails (a full disk, a file
// size limit) and a summary.json is there, writes over it in place without changing its
// length, padded with spaces: indented if that fits, else compact, else not at all (the
// old one stays whole). A "running" summary gets summary_reserve_bytes of spaces.
SummaryWrite write_run_summary(const std::filesystem::path& file, const RunSummaryInputs& in);

// What the strengths table of a sweep and `rockfrac report` take from a summary.json. SI
// units; NAN where the summary has null (no peak, no crack).
struct RunResult {
  std::string scenario, test, status, stop_reason, config_toml;
  double strain_rate = 0.0, peak_force = 0.0, strength = 0.0, time_of_peak = 0.0;
  double nominal_strain_at_peak = 0.0, strain_rate_at_peak = 0.0;
  double first_crack_time = 0.0, first_crack_fraction = 0.0, mean_pressure_at_peak = 0.0;
  bool has_first_crack = false;
  bool first_crack_before_peak = false;
  // issue 11: P_avg / P_max at the first gap and at the damage onset, the onset centroid's
  // distance from the centre over D, max |P_top - P_bot| / P_max up to the peak (NaN: unknown)
  double first_gap_fraction = NAN, onset_fraction = NAN, onset_distance = NAN;
  double platen_imbalance = NAN;
  double loading_modulus = NAN;  // E from the slope of the compression test's curve [Pa]
  int fragments = 0;
  std::vector<int> fragment_sizes;  // descending, from fragment_min_particles up
  int fragment_min_particles = 0;
  std::int64_t particles = 0, steps = 0;
  double spacing = 0.0, dt = 0.0;  // dx [m], the fixed step [s]
  double loaded_width = 0.0;       // D or W [m]
  double wall_seconds = 0.0;
};
// Throws std::runtime_error naming the file when it is missing or not a summary.
RunResult read_run_summary(const std::filesystem::path& file);

}  // namespace rockfrac::app
