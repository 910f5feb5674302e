// The nominal strain of the platens' loading ramp in time, inverted: when a given strain is
// reached. The scenario summary (app/config/scenario_summary.cpp) states the stop time from
// it, and the frame schedule (app/run/frame_schedule.h) the expected end of a run.
#pragma once

namespace rockfrac::app {

// Time at which the nominal strain reaches `strain` under the linear ramp of docs/engine.md
// §5.1: eps = rate t^2 / (2 t0) for t <= t0, else rate (t - t0/2) [s].
double time_at_nominal_strain(double strain, double rate, double ramp_time);

}  // namespace rockfrac::app
