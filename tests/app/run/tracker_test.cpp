// The run tracker's stop criteria (app/run/run_tracker.h) on a short real run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/run/run_tracker.h"
#include "engine/probes.h"
#include "engine/step.h"

namespace rockfrac::app {
namespace {

// Homogeneous feldspar disc, dx = 1 mm (1976 particles), utss_damage, 50 /s: it peaks within
// a few hundred steps.
ScenarioConfig coarse_damage_disc() {
  ScenarioConfig c;
  c.simulation.polycrystal.enabled = false;
  c.simulation.lattice.spacing = 1e-3;
  c.simulation.solver.material = "utss_damage";
  c.simulation.loading.strain_rate = 50.0;
  return c;
}

TEST(RunTracker, StopsAtTheConfiguredMultipleOfThePeakStrain) {
  ScenarioConfig c = coarse_damage_disc();
  c.simulation.loading.stop_post_peak_fraction = 0.0;  // only the strain ratio can stop it
  c.simulation.loading.stop_post_peak_strain_ratio = 1.5;
  const Model m = build_model(c.simulation, build_specimen(c.simulation));
  State s = initial_state(m);
  Scratch w = make_scratch(m);
  TrackerState t;
  StopReason stop = StopReason::none;
  double strain = 0.0, previous = 0.0;
  while (stop == StopReason::none && s.step < 20000) {
    step(m, s, w);
    previous = strain;
    strain = read_platens(m, w).nominal_strain;
    stop = track_step(m, s, w, c, t);
  }
  ASSERT_EQ(stop, StopReason::post_peak_strain);
  EXPECT_TRUE(is_stop_criterion(stop));
  EXPECT_GT(t.peak.step, 0);
  // the first step at which the strain reached 1.5 x the strain of the peak
  EXPECT_GE(strain, 1.5 * t.peak.nominal_strain);
  EXPECT_LT(previous, 1.5 * t.peak.nominal_strain);
  // the peak fell after the ramp: its strain rate is the nominal one
  EXPECT_NEAR(t.peak.strain_rate, 50.0, 1e-9);
}

// The measures of issue 11 against the same quantities computed here from every step.
TEST(RunTracker, RecordsTheOnsetTheFirstGapAndThePlatenBalanceUpToThePeak) {
  ScenarioConfig c = coarse_damage_disc();
  // on until the halves have moved apart (the force stop would end it first)
  c.simulation.loading.stop_post_peak_fraction = 0.0;
  c.simulation.loading.stop_post_peak_strain_ratio = 3.0;
  c.probes.gap_opening = 0.05;  // 0.05 dx = 50 um here: a gap that has opened well past w_c
  const Model m = build_model(c.simulation, build_specimen(c.simulation));
  State s = initial_state(m);
  Scratch w = make_scratch(m);
  TrackerState t;
  StopReason stop = StopReason::none;
  double difference = 0.0, difference_to_peak = 0.0;  // max |P_top - P_bot| [N/m]
  std::int64_t onset_step = -1;
  while (stop == StopReason::none && s.step < 20000) {
    step(m, s, w);
    const PlatenReading r = read_platens(m, w);
    const double peak_before = t.peak.force;
    stop = track_step(m, s, w, c, t);
    difference = std::max(difference, std::abs(r.force_top - r.force_bottom));
    if (t.peak.force > peak_before) difference_to_peak = difference;
    int damaged = 0;
    for (const double d : s.damage) damaged += d > 0.0;
    if (onset_step < 0 && damaged >= c.probes.onset_particles) onset_step = s.step;
  }
  ASSERT_NE(stop, StopReason::none);
  EXPECT_EQ(t.balance.max_difference_to_peak, difference_to_peak);
  EXPECT_NEAR(platen_imbalance_to_peak(t), difference_to_peak / t.peak.force, 1e-15);
  ASSERT_TRUE(t.onset.found);
  EXPECT_EQ(t.onset.step, onset_step);
  EXPECT_GE(t.onset.particles, c.probes.onset_particles);
  EXPECT_LE(t.onset.distance_over_width, 0.5);  // inside the disc
  // the disc splits: a gap of at least 5 opened pairs, checked at steps divisible by 20
  ASSERT_TRUE(t.first_gap.found);
  EXPECT_GE(t.first_gap.particles, c.probes.gap_pairs);
  EXPECT_EQ(t.first_gap.step % c.probes.crack_check_every, 0);
  EXPECT_GT(t.first_gap.step, t.onset.step);  // no gap before damage
}

TEST(RunTracker, OnlyStopCriteriaCountAsComplete) {
  for (StopReason r : {StopReason::nominal_strain, StopReason::post_peak_fraction,
                       StopReason::post_peak_strain, StopReason::end_time, StopReason::max_steps})
    EXPECT_TRUE(is_stop_criterion(r)) << stop_reason_name(r);
  for (StopReason r : {StopReason::none, StopReason::interrupted, StopReason::step_error,
                       StopReason::output_error})
    EXPECT_FALSE(is_stop_criterion(r)) << stop_reason_name(r);
  EXPECT_EQ(stop_reason_from_name("post_peak_strain"), StopReason::post_peak_strain);
}

}  // namespace
}  // namespace rockfrac::app
