#include "engine/specimen/seeds.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/format.h"
#include "engine/limits.h"
#include "engine/specimen/point_grid.h"
#include "engine/specimen/random.h"

namespace rockfrac {

void validate_seed_parameters(const PolycrystalConfig& config) {
  const double l_min = config.min_seed_distance, l_max = config.max_seed_distance;
  if (!(l_min > 0.0))
    throw std::invalid_argument("polycrystal.min_seed_distance = " + format_number(l_min) +
                                " m must be > 0");
  if (!(l_max > l_min))
    throw std::invalid_argument("polycrystal.min_seed_distance = " + format_number(l_min) +
                                " m must be smaller than polycrystal.max_seed_distance = " +
                                format_number(l_max) + " m (Eq. 6 needs l_min < l_max)");
  if (config.max_consecutive_rejections < 1 ||
      config.max_consecutive_rejections > limits::max_consecutive_rejections)
    throw std::invalid_argument("polycrystal.max_consecutive_rejections = " +
                                std::to_string(config.max_consecutive_rejections) +
                                " must lie in [1, " +
                                std::to_string(limits::max_consecutive_rejections) + "]");
}

double estimated_seed_count(const PolycrystalConfig& config, const Rectangle& box) {
  constexpr double jamming_coverage = 0.547;  // RSA of discs in 2D [-]
  const double disc_area =
      std::numbers::pi * 0.25 * config.min_seed_distance * config.min_seed_distance;  // [m^2]
  return jamming_coverage * box.width() * box.height() / disc_area;
}

namespace {

// Distance checks of one trial in a saturated box: the seeds in the 3 x 3 cells of side l_max,
// 9 x 0.697 (l_max / l_min)^2 (3940 measured for l_max / l_min = 25).
double distance_checks_per_trial(const PolycrystalConfig& config) {
  const double ratio = config.max_seed_distance / config.min_seed_distance;
  return 9.0 * 0.697 * ratio * ratio;
}

// The last max_consecutive_rejections trials all meet a nearly saturated box: a lower bound
// of the work, refused when even that exceeds the budget.
std::string final_stretch_problem(const PolycrystalConfig& config) {
  const double checks = config.max_consecutive_rejections * distance_checks_per_trial(config);
  if (checks <= static_cast<double>(limits::max_seed_distance_checks)) return "";
  return "polycrystal.max_consecutive_rejections = " +
         std::to_string(config.max_consecutive_rejections) + " trials of ~" +
         format_significant(distance_checks_per_trial(config), 3) +
         " distance checks each (6.3 (l_max / l_min)^2, polycrystal.max_seed_distance / "
         "polycrystal.min_seed_distance = " +
         format_significant(config.max_seed_distance / config.min_seed_distance, 3) +
         ") exceed the " +
         format_significant(static_cast<double>(limits::max_seed_distance_checks), 3) +
         " the seed generation makes: lower max_consecutive_rejections or max_seed_distance";
}

}  // namespace

std::string seed_work_problem(const PolycrystalConfig& config, const Rectangle& box) {
  const double seeds = estimated_seed_count(config, box);
  if (seeds <= limits::max_seed_points) return final_stretch_problem(config);
  // l_min at which the estimate is max_seed_points
  const double smallest = config.min_seed_distance * std::sqrt(seeds / limits::max_seed_points);
  return "polycrystal.min_seed_distance = " +
         format_significant(config.min_seed_distance * 1e3, 6) + " mm would put about " +
         format_significant(seeds, 3) + " seeds in the " + format_number(box.width() * 1e3) +
         " mm x " + format_number(box.height() * 1e3) + " mm N1 (0.697 area / l_min^2); at most " +
         format_significant(limits::max_seed_points, 3) +
         " are generated: raise polycrystal.min_seed_distance to at least " +
         format_significant(smallest * 1e3, 3) + " mm";
}

void validate_seed_work(const PolycrystalConfig& config, const Rectangle& box) {
  const std::string problem = seed_work_problem(config, box);
  if (!problem.empty()) throw std::invalid_argument(problem);
}

namespace {

// Eq. (6) for one trial, fed with the accepted points that may lie within l_max.
struct SpacingCheck {
  Point2 trial;
  double min_squared, max_squared;  // l_min^2, l_max^2 [m^2]
  bool too_close = false;           // some point at d < l_min
  bool has_neighbour = false;       // some point at d <= l_max
  std::int64_t visits = 0;          // points looked at

  void visit(const Point2& q) {
    ++visits;
    const double dx = q[0] - trial[0], dy = q[1] - trial[1];
    const double d2 = dx * dx + dy * dy;
    too_close = too_close || d2 < min_squared;
    has_neighbour = has_neighbour || d2 <= max_squared;
  }
  bool accepted() const { return !too_close && has_neighbour; }
};

// The watch over one generation, every 1024 trials: the cancel poll, the budget of distance
// checks (deterministic, so a scenario fails or passes on every machine alike) and a progress
// line every 2 s of wall time.
class SeedWork {
 public:
  SeedWork(const PolycrystalConfig& config, const WorkMonitor& monitor)
      : config_(config), monitor_(monitor), last_report_(std::chrono::steady_clock::now()) {}

  static constexpr std::int64_t poll_every = 1024;  // trials

  void check(const SeedPoints& seeds, std::int64_t distance_checks) {
    if (monitor_.cancelled && monitor_.cancelled())
      throw WorkCancelled("seed generation interrupted (" + done(seeds) + ")");
    if (distance_checks > limits::max_seed_distance_checks)
      throw std::runtime_error(
          "seed generation stopped after " +
          format_significant(static_cast<double>(limits::max_seed_distance_checks), 3) +
          " distance checks, the most it makes (" + done(seeds) +
          "): lower polycrystal.max_consecutive_rejections (now " +
          std::to_string(config_.max_consecutive_rejections) +
          "), raise polycrystal.min_seed_distance (now " + millimetres(config_.min_seed_distance) +
          ") or lower polycrystal.max_seed_distance (now " +
          millimetres(config_.max_seed_distance) +
          "; each trial checks the seeds within it, ~6 (l_max / l_min)^2 of them)");
    const auto now = std::chrono::steady_clock::now();
    if (monitor_.progress && now - last_report_ >= std::chrono::seconds(2)) {
      last_report_ = now;
      monitor_.progress("seeds: " + done(seeds) + "; it ends after " +
                        std::to_string(config_.max_consecutive_rejections) +
                        " rejections in a row (polycrystal.max_consecutive_rejections)");
    }
  }

 private:
  static std::string millimetres(double metres) {
    return format_significant(metres * 1e3, 6) + " mm";
  }
  static std::string done(const SeedPoints& seeds) {
    return std::to_string(seeds.points.size()) + " seeds accepted after " +
           format_significant(static_cast<double>(seeds.trials), 3) + " trial points";
  }

  const PolycrystalConfig& config_;
  const WorkMonitor& monitor_;
  std::chrono::steady_clock::time_point last_report_;
};

}  // namespace

SeedPoints generate_seed_points(const PolycrystalConfig& config, const Rectangle& box,
                                SeedSearch search, const WorkMonitor& monitor) {
  validate_seed_parameters(config);
  validate_seed_work(config, box);
  const double l_min = config.min_seed_distance, l_max = config.max_seed_distance;
  UniformStream random(config.seed, RandomStream::seed_points);
  PointGrid grid(box, l_max * (1.0 + 1e-6));
  SeedPoints seeds;
  SeedWork work(config, monitor);
  std::int64_t distance_checks = 0;
  int rejections_in_a_row = 0;
  while (rejections_in_a_row < config.max_consecutive_rejections) {
    const double u = random.half_open(), v = random.half_open();
    const Point2 trial = {box.x_min + u * box.width(), box.y_min + v * box.height()};
    if (++seeds.trials % SeedWork::poll_every == 0) work.check(seeds, distance_checks);
    SpacingCheck check{trial, l_min * l_min, l_max * l_max};
    if (search == SeedSearch::grid)
      grid.for_each_near(trial, 1, [&](int, const Point2& q) { check.visit(q); });
    else
      for (const Point2& q : seeds.points) check.visit(q);
    distance_checks += check.visits;
    if (seeds.points.empty() || check.accepted()) {
      seeds.points.push_back(trial);
      grid.insert(trial);
      rejections_in_a_row = 0;
    } else {
      ++rejections_in_a_row;
    }
  }
  return seeds;
}

}  // namespace rockfrac
