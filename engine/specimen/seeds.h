// Seed points of the Voronoi grains by random sequential addition, Eq. (6) (docs/specimen.md §2).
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
#include <string>
#include <vector>

#include "engine/config.h"
#include "engine/specimen/polygon.h"
#include "engine/work_monitor.h"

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
// max_consecutive_rejections is not in [1, limits::max_consecutive_rejections].
void validate_seed_parameters(const PolycrystalConfig& config);

// Points random sequential addition puts in `box` before it jams: 0.547 A / (pi l_min^2 / 4)
// = 0.697 A / l_min^2 (the jamming coverage of discs of diameter l_min in 2D, Feder 1980;
// l_max only lowers it). The default N1 gets 384 seeds, this estimate 387.
double estimated_seed_count(const PolycrystalConfig& config, const Rectangle& box);

// What is wrong, else "": more than limits::max_seed_points seeds estimated for `box` (names
// polycrystal.min_seed_distance and the smallest l_min that fits), or a final stretch of
// max_consecutive_rejections trials of ~6.3 (l_max / l_min)^2 distance checks each that alone
// exceeds limits::max_seed_distance_checks.
std::string seed_work_problem(const PolycrystalConfig& config, const Rectangle& box);
// Throws std::invalid_argument with seed_work_problem when there is one.
void validate_seed_work(const PolycrystalConfig& config, const Rectangle& box);

// Validates (both of the above) and generates. `monitor` is polled every 1024 trials
// (WorkCancelled when it says so) and gets a progress line every 2 s; after
// limits::max_seed_distance_checks distance checks the generation ends with a
// std::runtime_error naming the keys to change.
SeedPoints generate_seed_points(const PolycrystalConfig& config, const Rectangle& box,
                                SeedSearch search = SeedSearch::grid,
                                const WorkMonitor& monitor = {});

}  // namespace rockfrac
