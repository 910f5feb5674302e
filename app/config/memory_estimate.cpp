#include "app/config/memory_estimate.h"

#include "engine/specimen/lattice.h"

namespace rockfrac::app {

namespace {

// The fit of memory_estimate.h [B].
constexpr double base_bytes = 56e6;
constexpr double sample_bytes = 1271.0;    // per sample particle
constexpr double neighbour_bytes = 627.0;  // per sample particle and (h/dx)^2
constexpr double n1_bytes = 50.0;          // per N1 particle
// Frames (the default brazilian job, fields damage and mineral, one step): 1024 x 1024 px
// added 69 MB, 4096 x 4096 px 671 MB to the --no-render run: 29 MB + 38 B per pixel.
constexpr double render_base_bytes = 29e6;
constexpr double render_bytes_per_pixel = 38.0;

std::int64_t sample_count(const SimulationConfig& s, const Lattice& lattice) {
  if (s.sample.shape == SampleShape::n1) return static_cast<std::int64_t>(lattice.size());
  return static_cast<std::int64_t>(cut_sample(lattice, s.sample).size());
}

}  // namespace

MemoryEstimate estimate_memory(const ScenarioConfig& config) {
  const SimulationConfig& s = config.simulation;
  const Lattice lattice = n1_lattice(s.lattice);
  MemoryEstimate e;
  e.n1_particles = static_cast<std::int64_t>(lattice.nx) * lattice.ny;
  e.sample_particles = sample_count(s, lattice);
  const double ratio = s.solver.smoothing_length_ratio;
  const double pixels = static_cast<double>(config.output.image_width) * config.output.image_height;
  e.bytes =
      base_bytes +
      static_cast<double>(e.sample_particles) * (sample_bytes + neighbour_bytes * ratio * ratio) +
      static_cast<double>(e.n1_particles) * n1_bytes + render_base_bytes +
      render_bytes_per_pixel * pixels;  // counted whether or not the run renders
  return e;
}

std::string describe_estimate(const MemoryEstimate& e, const ScenarioConfig& config) {
  return "~" + memory_text(e.bytes) + " for " + std::to_string(e.sample_particles) +
         " sample particles (N1 " + std::to_string(e.n1_particles) +
         ") at h/dx = " + format_number(config.simulation.solver.smoothing_length_ratio);
}

std::vector<std::string> size_keys(const ScenarioConfig& config) {
  std::vector<std::string> keys = {"lattice.spacing"};
  switch (config.simulation.sample.shape) {
    case SampleShape::n1:
      keys.insert(keys.end(), {"lattice.width", "lattice.height"});
      break;
    case SampleShape::disc:
      keys.push_back("sample.disc_diameter");
      break;
    case SampleShape::block:
      keys.insert(keys.end(), {"sample.block_y_min", "sample.block_y_max"});
      break;
    case SampleShape::rectangle:
      keys.insert(keys.end(), {"sample.rectangle_width", "sample.rectangle_height"});
      break;
  }
  keys.push_back("solver.smoothing_length_ratio");
  return keys;
}

namespace {

std::string key_values(const ScenarioConfig& config) {
  std::string out;
  for (const std::string& key : size_keys(config)) {
    const Param* p = find_param(key);
    out += (out.empty() ? "" : ", ") + key + " = " + format_plain_value(*p, p->get(config));
  }
  return out;
}

}  // namespace

std::optional<ConstraintViolation> memory_violation(const ScenarioConfig& config,
                                                    double available) {
  const MemoryEstimate e = estimate_memory(config);
  if (e.bytes <= available) return std::nullopt;
  return ConstraintViolation{
      size_keys(config),
      "the run needs " + describe_estimate(e, config) + " (" + key_values(config) +
          "); this machine has " + memory_text(available) +
          " available (MemAvailable, /proc/meminfo): raise lattice.spacing, make the sample "
          "smaller or lower solver.smoothing_length_ratio (docs/usage.md, \"Limits\")"};
}

void require_available_memory(const LoadedScenario& scenario, std::optional<double> available) {
  if (!available) return;
  const auto violation = memory_violation(scenario.config, *available);
  if (!violation) return;
  const std::string fallback = scenario.files.empty() ? "" : scenario.files.front().string();
  throw ConfigError(violation_diagnostics({*violation}, scenario.origins, fallback));
}

std::string out_of_memory_message(const ScenarioConfig& config) {
  const MemoryEstimate e = estimate_memory(config);
  std::string text = "out of memory (std::bad_alloc) building or stepping a run estimated at " +
                     describe_estimate(e, config) + " (" + key_values(config) + ")";
  if (const auto available = available_memory_bytes())
    text += "; " + memory_text(*available) + " is available now";
  return text +
         ": raise lattice.spacing, make the sample smaller or lower "
         "solver.smoothing_length_ratio, or lift the memory limit (ulimit -v)";
}

}  // namespace rockfrac::app
