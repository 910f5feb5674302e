// Rules across keys of a scenario (declared in config_schema.h): a sample that fits the
// lattice, a loading test that matches the sample, fractions that sum to one, and so on.
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "app/config/config_schema.h"
#include "engine/limits.h"
#include "engine/specimen/seeds.h"

namespace rockfrac::app {

namespace {

// "key = value" of the config, for messages.
std::string show(const ScenarioConfig& c, const std::string& key) {
  const Param* p = find_param(key);
  return key + " = " + format_plain_value(*p, p->get(c));
}

std::string mm(double metres) { return format_quantity(metres, "mm"); }

class Checker {
 public:
  explicit Checker(const ScenarioConfig& c) : c_(c) {}

  void fail(std::vector<std::string> keys, std::string message) {
    out_.push_back({std::move(keys), std::move(message)});
  }
  const ScenarioConfig& config() const { return c_; }
  std::vector<ConstraintViolation> take() { return std::move(out_); }

 private:
  const ScenarioConfig& c_;
  std::vector<ConstraintViolation> out_;
};

// The lattice must hold a whole number of spacings: n1_lattice() rounds, which would
// silently change the specimen's size.
void check_lattice(Checker& ck) {
  const LatticeConfig& lattice = ck.config().simulation.lattice;
  const double dx = lattice.spacing;
  for (const auto& [key, length, word] : {std::tuple{"lattice.width", lattice.width, "wide"},
                                          std::tuple{"lattice.height", lattice.height, "high"}}) {
    const double ratio = length / dx;
    const double whole = std::round(ratio);
    if (std::abs(ratio - whole) > 1e-6 * ratio || whole < 1)
      ck.fail({key, "lattice.spacing"},
              show(ck.config(), key) + " is not a whole number of " +
                  show(ck.config(), "lattice.spacing") + " (" + format_number(ratio) +
                  " spacings); the lattice would be " + format_number(std::max(whole, 1.0)) +
                  " particles = " + mm(std::max(whole, 1.0) * dx) + " " + word);
  }
  const double particles = std::round(lattice.width / dx) * std::round(lattice.height / dx);
  if (particles > 5.0e7)
    ck.fail({"lattice.spacing"}, show(ck.config(), "lattice.spacing") + " gives " +
                                     format_number(particles) +
                                     " particles in N1; at most 5e7 are supported");
}

void check_disc(Checker& ck) {
  const auto& s = ck.config().simulation.sample;
  const auto& lattice = ck.config().simulation.lattice;
  const double r = 0.5 * s.disc_diameter, tol = 1e-9;  // [m]
  const bool fits = s.disc_centre[0] - r >= -tol && s.disc_centre[0] + r <= lattice.width + tol &&
                    s.disc_centre[1] - r >= -tol && s.disc_centre[1] + r <= lattice.height + tol;
  if (!fits)
    ck.fail({"sample.disc_diameter", "sample.disc_centre_x", "sample.disc_centre_y"},
            "the disc of diameter " + mm(s.disc_diameter) + " centred at (" + mm(s.disc_centre[0]) +
                ", " + mm(s.disc_centre[1]) + ") does not fit in the N1 lattice of " +
                mm(lattice.width) + " x " + mm(lattice.height));
  if (s.disc_diameter < 2 * lattice.spacing)
    ck.fail({"sample.disc_diameter", "lattice.spacing"},
            show(ck.config(), "sample.disc_diameter") + " is less than 2 lattice spacings");
}

void check_block(Checker& ck) {
  const auto& s = ck.config().simulation.sample;
  const auto& lattice = ck.config().simulation.lattice;
  if (!(s.block_y_max - s.block_y_min >= 2 * lattice.spacing))
    ck.fail({"sample.block_y_max", "sample.block_y_min"},
            show(ck.config(), "sample.block_y_max") + " must exceed " +
                show(ck.config(), "sample.block_y_min") + " by at least 2 lattice spacings");
  if (s.block_y_max > lattice.height + 1e-9)
    ck.fail({"sample.block_y_max", "lattice.height"},
            show(ck.config(), "sample.block_y_max") + " is above the top of N1 (" +
                show(ck.config(), "lattice.height") + ")");
}

void check_rectangle(Checker& ck) {
  const auto& s = ck.config().simulation.sample;
  const auto& lattice = ck.config().simulation.lattice;
  for (const auto& [key, size, limit_key, limit] :
       {std::tuple{"sample.rectangle_width", s.rectangle_width, "lattice.width", lattice.width},
        std::tuple{"sample.rectangle_height", s.rectangle_height, "lattice.height",
                   lattice.height}}) {
    if (size > limit + 1e-9)
      ck.fail({key, limit_key},
              show(ck.config(), key) + " is larger than " + show(ck.config(), limit_key));
    if (size < 2 * lattice.spacing)
      ck.fail({key, "lattice.spacing"},
              show(ck.config(), key) + " is less than 2 lattice spacings");
  }
}

void check_sample(Checker& ck) {
  switch (ck.config().simulation.sample.shape) {
    case SampleShape::n1:
      break;
    case SampleShape::disc:
      check_disc(ck);
      break;
    case SampleShape::block:
      check_block(ck);
      break;
    case SampleShape::rectangle:
      check_rectangle(ck);
      break;
  }
}

void check_loading(Checker& ck) {
  const SampleShape shape = ck.config().simulation.sample.shape;
  switch (ck.config().simulation.loading.test) {
    case LoadingTest::none:
      break;
    case LoadingTest::brazilian:
      if (shape != SampleShape::disc)
        ck.fail({"loading.test", "sample.shape"},
                "loading.test = brazilian needs sample.shape = disc (Eq. 8 uses the disc "
                "diameter), not " +
                    show(ck.config(), "sample.shape"));
      break;
    case LoadingTest::ucs:
    case LoadingTest::tension:
      if (shape == SampleShape::disc)
        ck.fail({"loading.test", "sample.shape"},
                show(ck.config(), "loading.test") + " needs a block, rectangle or n1 sample, not " +
                    show(ck.config(), "sample.shape"));
      break;
  }
}

// The bonet_lok correction of a ghost assumes a mirror in a horizontal plane (engine/stages.cpp
// correct_ghost: C_g = Q C_i Q, Q = diag(1, -1)); the curved jaws mirror along a varying normal.
void check_kernel_correction(Checker& ck) {
  const SimulationConfig& s = ck.config().simulation;
  if (s.solver.kernel_correction == KernelCorrection::bonet_lok &&
      s.loading.brazilian_contact == BrazilianContact::curved_jaws)
    ck.fail({"solver.kernel_correction", "loading.brazilian_contact"},
            "solver.kernel_correction = bonet_lok does not support " +
                show(ck.config(), "loading.brazilian_contact") +
                " (its ghost correction assumes flat platens); use none or randles_libersky, "
                "or a flat or flattened contact");
}

void check_polycrystal(Checker& ck) {
  const PolycrystalConfig& p = ck.config().simulation.polycrystal;
  if (!p.enabled) return;
  if (!(p.min_seed_distance < p.max_seed_distance))
    ck.fail({"polycrystal.max_seed_distance", "polycrystal.min_seed_distance"},
            show(ck.config(), "polycrystal.max_seed_distance") + " must be larger than " +
                show(ck.config(), "polycrystal.min_seed_distance"));
  const LatticeConfig& lattice = ck.config().simulation.lattice;
  const std::string seeds = seed_work_problem(p, {0.0, 0.0, lattice.width, lattice.height});
  if (!seeds.empty())
    ck.fail({"polycrystal.min_seed_distance", "polycrystal.max_consecutive_rejections",
             "polycrystal.max_seed_distance"},
            seeds);
  double sum = 0.0;
  std::vector<std::string> keys;
  for (const std::string& name : mineral_names())
    keys.push_back("minerals." + name + ".volume_fraction");
  for (double f : p.target_fractions) sum += f;
  if (!(std::abs(sum - 1.0) <= limits::fraction_sum_tolerance))
    ck.fail(keys, "the mineral volume fractions sum to " + format_number(sum) + ", not 1 (" +
                      show(ck.config(), keys[0]) + ", ...)");
}

void check_minerals(Checker& ck) {
  const std::vector<std::string> names = mineral_names();
  for (std::size_t k = 0; k < names.size(); ++k) {
    const MineralProperties& m = ck.config().simulation.minerals[k];
    const std::string prefix = "minerals." + names[k] + ".";
    if (!(m.tensile_strength < m.compressive_strength))
      ck.fail({prefix + "tensile_strength", prefix + "compressive_strength"},
              show(ck.config(), prefix + "tensile_strength") + " must be less than " +
                  show(ck.config(), prefix + "compressive_strength") +
                  " (UTSS needs alpha = sigma_t / sigma_c < 1)");
  }
}

void check_output(Checker& ck) {
  const ScenarioConfig& c = ck.config();
  if (c.output.frame_every == FrameSchedule::strain &&
      c.simulation.loading.test == LoadingTest::none)
    ck.fail({"output.frame_every", "loading.test"},
            "output.frame_every = strain needs a loading test (there is no nominal strain with "
            "loading.test = none); use frame_every = \"time\"");
  // The overlay's panels take a column of at least 220 px and need about 300 px of height
  // (render/view.cpp frame_layout, render/imgui_layer.cpp); the specimen keeps >= 64 px.
  constexpr int overlay_min_width = 400, overlay_min_height = 320;
  if (c.output.overlay &&
      (c.output.image_width < overlay_min_width || c.output.image_height < overlay_min_height))
    ck.fail({"output.overlay", "output.image_width", "output.image_height"},
            "output.overlay = true needs frames of at least " + std::to_string(overlay_min_width) +
                " x " + std::to_string(overlay_min_height) + " px, not " +
                std::to_string(c.output.image_width) + " x " +
                std::to_string(c.output.image_height) +
                "; set output.overlay = false or enlarge output.image_width / image_height");
  for (int i = 0; i < render_field_count; ++i) {
    const auto field = static_cast<RenderField>(i);
    const ColourRange& r = c.output.colour[i];
    if (!is_scalar_field(field) || r.automatic) continue;
    const std::string prefix = "colour." + std::string(render_field_name(field)) + ".";
    if (!(r.min < r.max))
      ck.fail({prefix + "max", prefix + "min"},
              show(c, prefix + "max") + " must be larger than " + show(c, prefix + "min"));
  }
}

void check_stop(Checker& ck) {
  const ScenarioConfig& c = ck.config();
  const LoadingConfig& l = c.simulation.loading;
  const bool loading_stops =
      l.test != LoadingTest::none && (l.stop_nominal_strain > 0 || l.stop_post_peak_fraction > 0 ||
                                      l.stop_post_peak_strain_ratio > 0);
  if (!loading_stops && c.stop.end_time <= 0 && c.stop.max_steps <= 0)
    ck.fail({"stop.end_time", "stop.max_steps", "stop.nominal_strain"},
            "the run would never stop: set stop.end_time or stop.max_steps (stop.nominal_strain, "
            "stop.post_peak_fraction and stop.post_peak_strain_ratio need a loading test)");
}

}  // namespace

std::vector<ConstraintViolation> check_constraints(const ScenarioConfig& config) {
  Checker ck(config);
  check_lattice(ck);
  check_sample(ck);
  check_loading(ck);
  check_kernel_correction(ck);
  check_polycrystal(ck);
  check_minerals(ck);
  check_output(ck);
  check_stop(ck);
  return ck.take();
}

}  // namespace rockfrac::app
