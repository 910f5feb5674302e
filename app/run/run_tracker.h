// The probes the game loop runs after every step (docs/usage.md "Probes"):
//   - the peak of the average platen force P_avg (the strength must come from every step,
//     not from the frames), its time, nominal strain, stress, and the mean pressure of the
//     state at that step (docs/engine.md §5.7: the DIF of mean pressure);
//   - the first visible crack: engine/analysis.h largest_crack >= probes.crack_particles
//     particles with D >= probes.crack_damage, checked at steps divisible by
//     probes.crack_check_every (absolute step numbers, so a resumed run checks the same steps);
//   - the first gap: engine/analysis.h find_gaps, a set of probes.gap_pairs opened pairs
//     (separation grown by probes.gap_opening dx), checked with the crack once that many
//     particles have D > 0;
//   - the damage onset: probes.onset_particles particles with D > 0 (every step until found),
//     and the largest |P_top - P_bot| up to the peak;
//   - the stop criteria: loading.stop_nominal_strain (stop.nominal_strain),
//     stop_post_peak_fraction (P_avg below that fraction of the peak after the peak),
//     stop_post_peak_strain_ratio (nominal strain at that multiple of the strain at the peak),
//     stop.end_time, stop.max_steps.
// Per step it costs O(1) plus O(n) at a new peak (the mean pressure) and an O(n) damage scan
// every crack_check_every steps until the crack is found.
#pragma once

#include <cstdint>
#include <string>

#include "app/config/scenario_config.h"
#include "engine/model.h"
#include "engine/scratch.h"
#include "engine/state.h"

namespace rockfrac::app {

struct PeakRecord {
  double force = 0.0;           // max P_avg over all steps [N/m]
  double stress = 0.0;          // stress_from_force(force) [Pa]
  double time = 0.0;            // t_n of that platen reading [s]
  double nominal_strain = 0.0;  // [-]
  double mean_pressure = 0.0;   // mean pressure of the state after that step [Pa]
  double strain_rate = 0.0;     // nominal strain rate (platen closing speed / L) then [1/s]:
                                // below loading.strain_rate when the peak falls in the ramp
  std::int64_t step = -1;       // steps taken when it was read; -1: no positive force yet
  bool operator==(const PeakRecord&) const = default;
};

struct CrackRecord {
  bool found = false;
  double time = 0.0;            // simulated time of the check that found it [s]
  double nominal_strain = 0.0;  // [-]
  double force = 0.0;           // P_avg at that step [N/m]
  std::int64_t step = -1;
  int particles = 0;  // size of the largest crack then
  bool operator==(const CrackRecord&) const = default;
};

// The damage onset (engine/analysis.h damage_onset): the step at which probes.onset_particles
// particles first have D > 0, and their centroid (reference positions).
struct OnsetRecord {
  bool found = false;
  double time = 0.0;            // [s]
  double nominal_strain = 0.0;  // [-]
  double force = 0.0;           // P_avg at that step [N/m]
  std::int64_t step = -1;
  int particles = 0;                 // particles with D > 0 then
  double x = 0.0, y = 0.0;           // their centroid [m]
  double distance_over_width = 0.0;  // |centroid - sample centre| / D [-]
  bool operator==(const OnsetRecord&) const = default;
};

// The balance of the two platen forces (issue 11 acceptance 5): max |P_top - P_bot| over all
// steps so far, and its value when the peak was last raised (so "up to the peak").
struct BalanceRecord {
  double max_difference = 0.0;          // [N/m]
  double max_difference_to_peak = 0.0;  // [N/m]
  bool operator==(const BalanceRecord&) const = default;
};

// Why a run ended (summary.json "stop_reason"); none while it runs.
enum class StopReason {
  none,
  nominal_strain,
  post_peak_fraction,
  post_peak_strain,
  end_time,
  max_steps,
  interrupted,   // SIGINT / SIGTERM
  step_error,    // the engine threw StepError
  output_error,  // an output could not be written
};
const char* stop_reason_name(StopReason reason);
// Whether the run ended at one of its stop criteria (complete), not by a signal or a fault.
bool is_stop_criterion(StopReason reason);
StopReason stop_reason_from_name(const std::string& name);  // none for unknown names

// Everything the tracker knows; a checkpoint holds it.
struct TrackerState {
  PeakRecord peak;
  CrackRecord first_crack;
  // The first gap (engine/analysis.h find_gaps): particles holds the opened pairs of the set.
  CrackRecord first_gap;
  OnsetRecord onset;
  BalanceRecord balance;
  StopReason stop = StopReason::none;
  bool operator==(const TrackerState&) const = default;
};

// Runs the probes after step() returned; returns the stop reason (none to go on).
StopReason track_step(const Model& model, const State& state, const Scratch& scratch,
                      const ScenarioConfig& config, TrackerState& tracker);

// first_crack.force / peak.force, or NaN when either is missing.
double first_crack_fraction_of_peak(const TrackerState& tracker);
// The same for the first gap and for the damage onset.
double first_gap_fraction_of_peak(const TrackerState& tracker);
double onset_fraction_of_peak(const TrackerState& tracker);
// balance.max_difference_to_peak / peak.force, or NaN without a peak.
double platen_imbalance_to_peak(const TrackerState& tracker);

}  // namespace rockfrac::app
