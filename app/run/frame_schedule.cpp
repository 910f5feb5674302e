#include "app/run/frame_schedule.h"

#include <algorithm>
#include <cmath>

namespace rockfrac::app {

double frame_time_interval(const ScenarioConfig& c) {
  if (c.output.frame_every == FrameSchedule::time) return c.output.frame_time_interval;
  return c.output.frame_strain_interval / c.simulation.loading.strain_rate;
}

std::int64_t steps_per_frame(const ScenarioConfig& c, double dt) {
  const double steps = std::round(frame_time_interval(c) / dt);
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(steps));
}

std::int64_t steps_per_frame(const ScenarioConfig& c, const Model& m) {
  return steps_per_frame(c, m.dt);
}

double expected_end_time(const ScenarioConfig& c, const Model& m) {
  double end = INFINITY;
  const LoadingConfig& l = c.simulation.loading;
  if (l.test != LoadingTest::none && l.stop_nominal_strain > 0)
    end = time_at_nominal_strain(l.stop_nominal_strain, l.strain_rate, m.platens.ramp_time);
  if (c.stop.end_time > 0) end = std::min(end, c.stop.end_time);
  if (c.stop.max_steps > 0) end = std::min(end, static_cast<double>(c.stop.max_steps) * m.dt);
  return std::isfinite(end) ? end : 0.0;
}

}  // namespace rockfrac::app
