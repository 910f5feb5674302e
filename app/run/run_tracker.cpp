#include "app/run/run_tracker.h"

#include <algorithm>
#include <cmath>

#include "engine/analysis.h"
#include "engine/probes.h"

namespace rockfrac::app {

namespace {

void track_peak(const Model& m, const State& s, const PlatenReading& r, PeakRecord& peak) {
  if (!(r.force_average > peak.force)) return;
  peak.force = r.force_average;
  peak.stress = r.stress;
  peak.time = r.time;
  peak.nominal_strain = r.nominal_strain;
  peak.mean_pressure = mean_pressure(m, s);
  peak.strain_rate = (m.platens.speed_at(r.time) * (m.platens.moving[0] + m.platens.moving[1])) /
                     m.nominal_length;
  peak.step = s.step;
}

void track_crack(const Model& m, const State& s, const PlatenReading& r, const ProbeConfig& p,
                 CrackRecord& crack) {
  if (crack.found || s.step % p.crack_check_every != 0) return;
  int cracked = 0;  // the connected-set search runs only when enough particles are cracked
  for (const double d : s.damage) cracked += d >= p.crack_damage;
  if (cracked < p.crack_particles) return;
  const int largest = largest_crack(m, s, p.crack_damage);
  if (largest < p.crack_particles) return;
  crack = {true, s.time, r.nominal_strain, r.force_average, s.step, largest};
}

int damaged_count(const State& s) {
  int damaged = 0;
  for (const double d : s.damage) damaged += d > 0.0;
  return damaged;
}

void track_gap(const Model& m, const State& s, const PlatenReading& r, const ProbeConfig& p,
               CrackRecord& gap) {
  if (gap.found || s.step % p.crack_check_every != 0) return;
  // an opening of 0.1 dx is 20-100 x the elastic stretch: no gap before damage
  if (damaged_count(s) < p.gap_pairs) return;
  const GapSummary g = find_gaps(m, s, p.gap_opening);
  if (g.largest < p.gap_pairs) return;
  gap = {true, s.time, r.nominal_strain, r.force_average, s.step, g.largest};
}

void track_onset(const Model& m, const State& s, const PlatenReading& r, const ProbeConfig& p,
                 OnsetRecord& onset) {
  if (onset.found || damaged_count(s) < p.onset_particles) return;
  const DamageOnset o = damage_onset(m, s, p.onset_particles);
  onset = {true,
           s.time,
           r.nominal_strain,
           r.force_average,
           s.step,
           o.particles,
           o.x,
           o.y,
           distance_from_centre_over_width(m, o.x, o.y)};
}

void track_balance(const PlatenReading& r, bool new_peak, BalanceRecord& b) {
  b.max_difference = std::max(b.max_difference, std::abs(r.force_top - r.force_bottom));
  if (new_peak) b.max_difference_to_peak = b.max_difference;
}

StopReason stop_reason(const Model& m, const State& s, const PlatenReading& r,
                       const ScenarioConfig& c, const PeakRecord& peak) {
  const LoadingConfig& l = c.simulation.loading;
  if (m.test != LoadingTest::none) {
    if (l.stop_nominal_strain > 0 && r.nominal_strain >= l.stop_nominal_strain)
      return StopReason::nominal_strain;
    if (l.stop_post_peak_fraction > 0 && peak.step >= 0 && s.step > peak.step &&
        r.force_average < l.stop_post_peak_fraction * peak.force)
      return StopReason::post_peak_fraction;
    if (l.stop_post_peak_strain_ratio > 0 && peak.step >= 0 && s.step > peak.step &&
        r.nominal_strain >= l.stop_post_peak_strain_ratio * peak.nominal_strain)
      return StopReason::post_peak_strain;
  }
  // half a step of slack: s.time is a sum of dt and carries its rounding
  if (c.stop.end_time > 0 && s.time >= c.stop.end_time - 0.5 * m.dt) return StopReason::end_time;
  if (c.stop.max_steps > 0 && s.step >= c.stop.max_steps) return StopReason::max_steps;
  return StopReason::none;
}

}  // namespace

bool is_stop_criterion(StopReason r) {
  switch (r) {
    case StopReason::nominal_strain:
    case StopReason::post_peak_fraction:
    case StopReason::post_peak_strain:
    case StopReason::end_time:
    case StopReason::max_steps:
      return true;
    case StopReason::none:
    case StopReason::interrupted:
    case StopReason::step_error:
    case StopReason::output_error:
      return false;
  }
  return false;
}

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::none:
      return "none";
    case StopReason::nominal_strain:
      return "nominal_strain";
    case StopReason::post_peak_fraction:
      return "post_peak_fraction";
    case StopReason::post_peak_strain:
      return "post_peak_strain";
    case StopReason::end_time:
      return "end_time";
    case StopReason::max_steps:
      return "max_steps";
    case StopReason::interrupted:
      return "interrupted";
    case StopReason::step_error:
      return "step_error";
    case StopReason::output_error:
      return "output_error";
  }
  return "none";
}

StopReason stop_reason_from_name(const std::string& name) {
  for (const StopReason r : {StopReason::nominal_strain, StopReason::post_peak_fraction,
                             StopReason::post_peak_strain,
                             StopReason::end_time, StopReason::max_steps, StopReason::interrupted,
                             StopReason::step_error, StopReason::output_error})
    if (name == stop_reason_name(r)) return r;
  return StopReason::none;
}

StopReason track_step(const Model& m, const State& s, const Scratch& w, const ScenarioConfig& c,
                      TrackerState& t) {
  const PlatenReading r = read_platens(m, w);
  const std::int64_t peak_step = t.peak.step;
  track_peak(m, s, r, t.peak);
  track_balance(r, t.peak.step != peak_step, t.balance);
  track_crack(m, s, r, c.probes, t.first_crack);
  track_gap(m, s, r, c.probes, t.first_gap);
  track_onset(m, s, r, c.probes, t.onset);
  return stop_reason(m, s, r, c, t.peak);
}

double first_crack_fraction_of_peak(const TrackerState& t) {
  if (!t.first_crack.found || !(t.peak.force > 0)) return NAN;
  return t.first_crack.force / t.peak.force;
}

double first_gap_fraction_of_peak(const TrackerState& t) {
  if (!t.first_gap.found || !(t.peak.force > 0)) return NAN;
  return t.first_gap.force / t.peak.force;
}

double onset_fraction_of_peak(const TrackerState& t) {
  if (!t.onset.found || !(t.peak.force > 0)) return NAN;
  return t.onset.force / t.peak.force;
}

double platen_imbalance_to_peak(const TrackerState& t) {
  if (!(t.peak.force > 0)) return NAN;
  return t.balance.max_difference_to_peak / t.peak.force;
}

}  // namespace rockfrac::app
