// The run tracker's stop criteria (app/run/run_tracker.h) on a short real run.
#include <gtest/gtest.h>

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
