// Seed points of the Voronoi grains by random sequential addition, Eq. (6) (physics.md 2.4).
//
// Trial points x are uniform in the box [P]. With d(x) = min_j |x - p_j| over the accepted
// points, x is accepted iff l_min <= d(x) and, once a point exists, d(x) <= l_max
// [DEFAULT reading of Eq. (6)]. The first trial is always accepted. Addition stops after
// max_consecutive_rejections rejections in a row [DEFAULT 20000]: the box is then nearly
// saturated [P]. Trials come from RandomStream::seed_points (random.h), two per trial (x, y).
//
// The loop always ends: every acceptance is at least l_min from all others, so at most
// about area / l_min^2 points fit, and each needs fewer than max_consecutive_rejections trials.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/config.h"
#include "engine/specimen/polygon.h"

namespace rockfrac {

struct SeedPoints {
  std::vector<Point2> points;  // accepted points in acceptance order [m]
  std::int64_t trials = 0;     // trial points drawn, accepted or not
};

// How the spacing condition is checked. Both give the same points bit for bit: the grid
// (cells of side l_max (1 + 1e-6)) looks only at the 3 x 3 cells around a trial, which hold
// every point within l_max, and only points within l_max decide Eq. (6).
enum class SeedSearch { grid, all_points };

// Throws std::invalid_argument naming the parameter if l_min <= 0, l_max <= l_min or
// max_consecutive_rejections < 1.
void validate_seed_parameters(const PolycrystalConfig& config);

// Validates (as above) and generates.
SeedPoints generate_seed_points(const PolycrystalConfig& config, const Rectangle& box,
                                SeedSearch search = SeedSearch::grid);

}  // namespace rockfrac
