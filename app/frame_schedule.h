// How the game loop cuts simulated time into frames (architecture.md "The app: a game loop").
//
// A frame advances a fixed amount of simulated time in a whole number of fixed leap-frog
// steps: dt_frame = frame_time_interval (frame_every = time) or frame_strain_interval /
// strain_rate (frame_every = strain; the nominal rate after the ramp, so frames during the
// ramp hold a little less strain), and steps = max(1, round(dt_frame / dt)). It is
// recomputed at every frame from the configuration in effect, so a live edit of the interval
// or the strain rate applies from the next frame.
#pragma once

#include <cstdint>

#include "app/scenario_config.h"
#include "engine/model.h"

namespace rockfrac::app {

// Simulated time between frames as configured [s] (before rounding to whole steps).
double frame_time_interval(const ScenarioConfig& config);

// Leap-frog steps of one frame, >= 1, at the fixed step dt [s] (model.dt).
std::int64_t steps_per_frame(const ScenarioConfig& config, double dt);
std::int64_t steps_per_frame(const ScenarioConfig& config, const Model& model);

// Time at which the nominal strain reaches `strain` under the linear ramp of docs/engine.md
// §5.1: eps = rate t^2 / (2 t0) for t <= t0, else rate (t - t0/2) [s].
double time_at_nominal_strain(double strain, double rate, double ramp_time);

// The simulated time at which the first stop criterion that can be known in advance ends
// the run (nominal strain, end time, step limit) [s]; 0 when none is set (the post-peak
// criterion alone). Used for the progress line only.
double expected_end_time(const ScenarioConfig& config, const Model& model);

}  // namespace rockfrac::app
