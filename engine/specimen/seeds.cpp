#include "engine/specimen/seeds.h"

#include <stdexcept>
#include <string>

#include "engine/format.h"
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
  if (config.max_consecutive_rejections < 1)
    throw std::invalid_argument("polycrystal.max_consecutive_rejections = " +
                                std::to_string(config.max_consecutive_rejections) +
                                " must be >= 1");
}

namespace {

// Eq. (6) for one trial, fed with the accepted points that may lie within l_max.
struct SpacingCheck {
  Point2 trial;
  double min_squared, max_squared;  // l_min^2, l_max^2 [m^2]
  bool too_close = false;           // some point at d < l_min
  bool has_neighbour = false;       // some point at d <= l_max

  void visit(const Point2& q) {
    const double dx = q[0] - trial[0], dy = q[1] - trial[1];
    const double d2 = dx * dx + dy * dy;
    too_close = too_close || d2 < min_squared;
    has_neighbour = has_neighbour || d2 <= max_squared;
  }
  bool accepted() const { return !too_close && has_neighbour; }
};

}  // namespace

SeedPoints generate_seed_points(const PolycrystalConfig& config, const Rectangle& box,
                                SeedSearch search) {
  validate_seed_parameters(config);
  const double l_min = config.min_seed_distance, l_max = config.max_seed_distance;
  UniformStream random(config.seed, RandomStream::seed_points);
  PointGrid grid(box, l_max * (1.0 + 1e-6));
  SeedPoints seeds;
  int rejections_in_a_row = 0;
  while (rejections_in_a_row < config.max_consecutive_rejections) {
    const double u = random.half_open(), v = random.half_open();
    const Point2 trial = {box.x_min + u * box.width(), box.y_min + v * box.height()};
    ++seeds.trials;
    SpacingCheck check{trial, l_min * l_min, l_max * l_max};
    if (search == SeedSearch::grid)
      grid.for_each_near(trial, 1, [&](int, const Point2& q) { check.visit(q); });
    else
      for (const Point2& q : seeds.points) check.visit(q);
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
