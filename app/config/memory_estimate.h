// What a scenario will cost before anything is allocated: the particle counts and the peak
// memory of a run, checked against the memory this machine has available, so that a
// `lattice.spacing = "0.01 mm"` is refused by `rockfrac check` and `rockfrac run` with the
// keys that set the size, rather than ending in a bare std::bad_alloc (issue 13).
//
// The machine side (MemAvailable, the text of a size) is app/sys/resources.h.
//
// The memory model was measured (docs/usage.md, "Limits"): peak resident set (/usr/bin/time
// -v) of one step of the Brazilian disc at dx = 0.4, 0.2, 0.1 mm and h/dx = 1, 1.5, 2, 3, and
// of a 4 mm rectangle cut from N1 at dx = 0.1, 0.05 mm, polycrystal on, --no-render, one
// thread. A least-squares fit of the 9 runs,
//   bytes = 56 MB + n_sample (1271 B + 627 B (h/dx)^2) + n_N1 x 50 B,
// is within 0.2 % of each; the (h/dx)^2 term is the neighbour rows (2 pi (2h/dx)^2 entries per
// particle), the N1 term the parent specimen's arrays (38 B per particle without grains).
// Frames add 29 MB + 38 B per output pixel (1024 and 4096 px square frames of the default
// job), counted always: a --no-render run is overestimated by that much.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/config/config_schema.h"
#include "app/config/scenario.h"
#include "app/config/scenario_config.h"
#include "app/sys/resources.h"

namespace rockfrac::app {

struct MemoryEstimate {
  std::int64_t n1_particles = 0;      // the parent specimen N1 (built whole)
  std::int64_t sample_particles = 0;  // the sample cut from it (the model)
  double bytes = 0.0;                 // estimated peak resident memory [B]
};

// Counts by the lattice (exact) and the fit above.
MemoryEstimate estimate_memory(const ScenarioConfig& config);

// "~81 MB for 12281 sample particles (N1 31250) at h/dx = 1".
std::string describe_estimate(const MemoryEstimate& estimate, const ScenarioConfig& config);

// The keys that set the size of a run: lattice.spacing, the sample size keys of its shape,
// solver.smoothing_length_ratio.
std::vector<std::string> size_keys(const ScenarioConfig& config);

// A violation when the estimate exceeds `available` bytes, naming size_keys().
std::optional<ConstraintViolation> memory_violation(const ScenarioConfig& config, double available);

// Throws ConfigError (placed where the size keys were set) when memory_violation finds one
// against `available` (nothing is checked when it is unknown).
void require_available_memory(const LoadedScenario& scenario,
                              std::optional<double> available = available_memory_bytes());

// What an out-of-memory failure (std::bad_alloc) tells the user: the estimate and the keys.
std::string out_of_memory_message(const ScenarioConfig& config);

}  // namespace rockfrac::app
