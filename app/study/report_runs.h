// The runs behind `rockfrac report` (app/study/report.h) and the measures the report derives from
// each: loaded from a run folder's summary.json and checkpoint.bin (its curve rows and its
// final State), nothing recomputed by the solver.
//
// Definitions (docs/reproduction.md gives them with their reasons; the thresholds are
// [DEFAULT] choices of this report, not the paper's):
// - quasi-static reference of a test: its lowest-rate run when that rate is at most a tenth
//   of the next one (the paper normalised by its lowest dynamic rate instead);
// - platen force agreement before the peak: max over the curve rows up to the peak of
//   |P_top - P_bot| / P_max;
// - the same up to the first row at rising_branch_fraction (0.8) of P_max: the rising branch,
//   before the damage of the last stretch to the peak;
// - damage onset: the first curve row with at least damage_onset_particles (50) particles
//   with D > 0 (any_damage_fraction), and P_avg / P_max there (the first colour change in the
//   damage frames, where a visible crack in the paper's sense may start);
// - platen zone damage: the fraction of cracked particles (D >= 0.99) within
//   platen_zone_depth (5 mm) of the top-most or bottom-most particle at the end, and the
//   same fraction in the rest of the specimen;
// - platen zone crushing: the same two fractions for the UTSS (shear/crushing) damage,
//   D_s >= 0.99: the field shear_damage of utss_tensile_damage, whose tensile cracks are the
//   separate channel, and D itself for the one-mechanism models (utss_damage), where every
//   crack is UTSS damage. The paper's "crushed zones at the two loading boundaries" (A3) are
//   this measure; the cracked share also counts the split crack, which runs through both
//   platen zones at every rate;
// - main fragments: fragments (engine/analysis.h) of at least main_fragment_share (10 %) of
//   the particles; for the disc, whether the two largest lie on opposite sides of the
//   loaded (vertical) diameter through the specimen's centroid.
#pragma once

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/config/scenario_config.h"
#include "app/run/curves.h"
#include "app/run/run_summary.h"
#include "render/view.h"

namespace rockfrac::app {

inline constexpr double platen_zone_depth = 5e-3;   // [m] [DEFAULT]
inline constexpr double rising_branch_fraction = 0.8;  // of P_max [DEFAULT]
inline constexpr int damage_onset_particles = 50;      // [DEFAULT]
inline constexpr double main_fragment_share = 0.1;  // of the particles [DEFAULT]
inline constexpr double cracked_damage = 0.99;      // docs/materials.md §1.5

// One damage frame of a run: its file and the simulated time at its end.
struct RunFrame {
  std::filesystem::path png;
  int index = 0;
  double time = 0.0;  // [s]
};

struct ReportRun {
  std::filesystem::path dir;
  RunResult summary;
  ScenarioConfig config;                // the run's configuration (summary.json)
  std::vector<CurveRow> curves;
  std::vector<RunFrame> damage_frames;  // frames/damage_NNNNN.png in order
  render::PixelRect tile_area;          // the specimen's pixels in its frames (frame_views.h)
  // Derived from the curves and the final state.
  double platen_force_mismatch = 0.0;  // max_{t <= t_peak} |P_top - P_bot| / P_max
  double rising_branch_mismatch = 0.0; // the same up to P_avg = 0.8 P_max
  double damage_onset_fraction = NAN;  // P_avg / P_max at the damage onset
  bool damage_onset_before_peak = false;
  double platen_zone_cracked = 0.0;    // fraction cracked within platen_zone_depth
  double interior_cracked = 0.0;       // fraction cracked elsewhere
  double platen_zone_crushed = 0.0;    // fraction with D_s >= 0.99 within platen_zone_depth
  double interior_crushed = 0.0;       // the same elsewhere
  int main_fragments = 0;
  bool split_along_loaded_diameter = false;  // the two largest main fragments either side
};

// A test (brazilian, ucs) with its runs by increasing strain rate.
struct TestSeries {
  std::string test;
  std::vector<ReportRun> dynamic;       // increasing rate
  std::optional<ReportRun> reference;   // the quasi-static reference, if any
  const ReportRun* lowest() const { return dynamic.empty() ? nullptr : &dynamic.front(); }
  // The reference first, then the dynamic runs by rate.
  std::vector<const ReportRun*> all_runs() const;
};

// The series of `test` in `all`, nullptr when there is none.
const TestSeries* find_series(const std::vector<TestSeries>& all, const std::string& test);

// Dynamic increase factors of a run (docs/engine.md §5.7): its strength and its mean pressure at
// the peak over those of the lowest dynamic run (the paper's normalisation) and of the
// quasi-static reference (NAN without one).
struct DifValues {
  double strength_by_lowest = NAN, strength_by_reference = NAN;
  double pressure_by_lowest = NAN, pressure_by_reference = NAN;
};
DifValues dif_of(const TestSeries& series, const ReportRun& run);

// A test's series of `runs` (any order): by increasing rate, the lowest the quasi-static
// reference when its rate is at most a tenth of the next one.
TestSeries make_series(const std::string& test, std::vector<ReportRun> runs);

// Every run folder (holding summary.json and checkpoint.bin) at most two levels below `dir`,
// grouped by test. Runs whose status is not "complete" are kept and reported as such.
// Throws std::runtime_error naming the folder when nothing is found or a file is unreadable.
std::vector<TestSeries> load_report_runs(const std::filesystem::path& dir);

// "10 /s": a strain rate [1/s] as the report's tables and figures print it.
std::string rate_text(double rate);

// P_avg at time t by linear interpolation of the curve rows [N/m].
double force_at(const std::vector<CurveRow>& curves, double t);

// The frames of a fracture sequence: `count` frames from the one holding the first crack
// (the peak when there is none) to the last, evenly spaced in frame index.
std::vector<RunFrame> sequence_frames(const ReportRun& run, int count);

}  // namespace rockfrac::app
