#include "engine/specimen/arrangement.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "engine/specimen/voronoi.h"

namespace rockfrac {

namespace {

// Area centroid of a convex counter-clockwise polygon [m]:
//   c = 1/(6A) sum_i (p_i + p_{i+1}) (x_i y_{i+1} - x_{i+1} y_i).
Point2 polygon_centroid(const std::vector<Point2>& polygon) {
  double cx = 0.0, cy = 0.0, twice_area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    const double cross = a[0] * b[1] - b[0] * a[1];
    twice_area += cross;
    cx += (a[0] + b[0]) * cross;
    cy += (a[1] + b[1]) * cross;
  }
  return {cx / (3.0 * twice_area), cy / (3.0 * twice_area)};
}

// Uniform in [0, 1) from the top 53 bits (the same draw on every platform).
double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// The band edges of box: y_min, the heights of cuts strictly inside box (sorted, each once),
// y_max [m].
std::vector<double> band_edges(const Rectangle& box, std::vector<double> cuts) {
  std::erase_if(cuts, [&](double y) { return !(y > box.y_min && y < box.y_max); });
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  cuts.insert(cuts.begin(), box.y_min);
  cuts.push_back(box.y_max);
  return cuts;
}

// The square lattice of spacing `spacing` filling box: round(W/dx) by round(H/dx) centres at
// the middle of their cells.
std::vector<Point2> square_points(const Rectangle& box, double spacing) {
  const int nx = std::max(1, static_cast<int>(std::lround(box.width() / spacing)));
  const int ny = std::max(1, static_cast<int>(std::lround(box.height() / spacing)));
  const double sx = box.width() / nx, sy = box.height() / ny;
  std::vector<Point2> points;
  points.reserve(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      points.push_back({box.x_min + (i + 0.5) * sx, box.y_min + (j + 0.5) * sy});
  return points;
}

// config.arrangement over box, unrotated and without bands.
std::vector<Point2> unrotated_points(const Rectangle& box, const LatticeConfig& config) {
  switch (config.arrangement) {
    case Arrangement::square:
      return square_points(box, config.spacing);
    case Arrangement::hexagonal:
      return hexagonal_points(box, config.spacing);
    case Arrangement::blue_noise:
      return blue_noise_points(box, config.spacing, config.arrangement_seed,
                               config.relaxation_iterations);
  }
  return {};
}

// One straight row of centres across box at height y [m], spacing W / round(W/dx).
void add_straight_row(const Rectangle& box, double spacing, double y, std::vector<Point2>& out) {
  const int n = std::max(1, static_cast<int>(std::lround(box.width() / spacing)));
  const double step = box.width() / n;
  for (int i = 0; i < n; ++i) out.push_back({box.x_min + (i + 0.5) * step, y});
}

}  // namespace

double hexagonal_spacing(double spacing) { return spacing * std::sqrt(2.0 / std::sqrt(3.0)); }

double hexagonal_row_pitch(double spacing) {
  return 0.5 * std::sqrt(3.0) * hexagonal_spacing(spacing);
}

std::vector<Point2> hexagonal_points(const Rectangle& box, double spacing) {
  const double a = hexagonal_spacing(spacing);  // a b = dx^2
  const double b = hexagonal_row_pitch(spacing);
  const int columns = std::max(1, static_cast<int>(std::lround(box.width() / a)));
  const int rows = std::max(1, static_cast<int>(std::lround(box.height() / b)));
  // Centred: |columns a - W| <= a/2, so the outermost centres (a/4 inside the pattern's edge)
  // stay inside the rectangle; likewise the rows (b/2 inside).
  const double x0 = box.x_min + 0.5 * (box.width() - columns * a);
  const double y0 = box.y_min + 0.5 * (box.height() - rows * b);
  std::vector<Point2> points;
  points.reserve(static_cast<std::size_t>(columns) * rows);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i)
      points.push_back({x0 + (i + 0.25 + 0.5 * (j % 2)) * a, y0 + (j + 0.5) * b});
  return points;
}

std::vector<Point2> blue_noise_points(const Rectangle& box, double spacing, std::uint64_t seed,
                                      int relaxation_iterations) {
  if (relaxation_iterations < 0)
    throw std::invalid_argument("lattice.relaxation_iterations must be >= 0");
  const int nx = std::max(1, static_cast<int>(std::lround(box.width() / spacing)));
  const int ny = std::max(1, static_cast<int>(std::lround(box.height() / spacing)));
  const double sx = box.width() / nx, sy = box.height() / ny;
  std::mt19937_64 rng(seed);
  std::vector<Point2> points;
  points.reserve(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      // Strictly inside the square: u in [0.001, 0.999) keeps sites apart and off the edges.
      const double u = 0.001 + 0.998 * unit_uniform(rng), v = 0.001 + 0.998 * unit_uniform(rng);
      points.push_back({box.x_min + (i + u) * sx, box.y_min + (j + v) * sy});
    }
  for (int it = 0; it < relaxation_iterations; ++it) {
    const std::vector<std::vector<Point2>> cells = voronoi_cells_in_rectangle(points, box);
    for (std::size_t k = 0; k < points.size(); ++k) points[k] = polygon_centroid(cells[k]);
  }
  return points;
}

PointsWithAreas blue_noise_in_bands(const Rectangle& box, double spacing, std::uint64_t seed,
                                    int relaxation_iterations, std::vector<double> cuts) {
  cuts = band_edges(box, std::move(cuts));
  PointsWithAreas result;
  for (std::size_t band = 0; band + 1 < cuts.size(); ++band) {
    const Rectangle part{box.x_min, cuts[band], box.x_max, cuts[band + 1]};
    // Band 0 uses `seed` itself, so an uncut N1 is blue_noise_points(box, ...).
    const std::uint64_t band_seed = seed + 0x9E3779B97F4A7C15ull * band;
    const std::vector<Point2> points =
        blue_noise_points(part, spacing, band_seed, relaxation_iterations);
    const std::vector<double> areas = voronoi_areas(points, part);
    result.points.insert(result.points.end(), points.begin(), points.end());
    result.areas.insert(result.areas.end(), areas.begin(), areas.end());
  }
  return result;
}

PointsWithAreas rotated_points_in_bands(const Rectangle& box, const LatticeConfig& config,
                                        std::vector<double> cuts) {
  const double dx = config.spacing;
  const double cx = 0.5 * (box.x_min + box.x_max), cy = 0.5 * (box.y_min + box.y_max);
  // box grown by a whole number k of spacings on every side (so the unrotated square lattice of
  // cover has box's own sites) until it holds the disc of box's circumradius about c.
  const double grow =
      0.5 * (std::hypot(box.width(), box.height()) - std::min(box.width(), box.height()));
  const double k = std::ceil(grow / dx) + 2.0;
  const Rectangle cover{box.x_min - k * dx, box.y_min - k * dx, box.x_max + k * dx,
                        box.y_max + k * dx};
  const double theta = config.rotation_degrees * std::numbers::pi / 180.0;  // [rad]
  const double cos_t = std::cos(theta), sin_t = std::sin(theta);
  std::vector<Point2> rotated;
  for (const Point2& p : unrotated_points(cover, config)) {
    const double u = p[0] - cx, v = p[1] - cy;
    const Point2 q{cx + cos_t * u - sin_t * v, cy + sin_t * u + cos_t * v};
    if (q[0] >= box.x_min && q[0] < box.x_max) rotated.push_back(q);
  }
  const std::vector<double> edges = band_edges(box, std::move(cuts));
  PointsWithAreas result;
  // Rotated centres closer than `clearance` to a band edge give way to the straight rows, so
  // none is nearer than 0.3 dx to a row. Measured on the elastic 16 x 20 mm block at 50 /s
  // (tests/engine/discretisation_test.cpp, docs/discretisation.md): 0.6-0.8 dx give the same
  // slope to 0.3 %, 1.0 dx is 6 % softer at 45 degrees, no rows at all 0.09 E at 30 degrees.
  const double clearance = 0.8 * dx;  // [m]
  for (std::size_t band = 0; band + 1 < edges.size(); ++band) {
    const Rectangle part{box.x_min, edges[band], box.x_max, edges[band + 1]};
    std::vector<Point2> points;
    add_straight_row(part, dx, part.y_min + 0.5 * dx, points);
    if (part.height() >= 2.0 * dx) add_straight_row(part, dx, part.y_max - 0.5 * dx, points);
    for (const Point2& q : rotated)
      if (q[1] >= part.y_min + clearance && q[1] < part.y_max - clearance) points.push_back(q);
    const std::vector<double> areas = voronoi_areas(points, part);
    result.points.insert(result.points.end(), points.begin(), points.end());
    result.areas.insert(result.areas.end(), areas.begin(), areas.end());
  }
  return result;
}

std::vector<double> voronoi_areas(const std::vector<Point2>& points, const Rectangle& box) {
  const std::vector<std::vector<Point2>> cells = voronoi_cells_in_rectangle(points, box);
  std::vector<double> areas(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) areas[k] = polygon_area(cells[k]);
  return areas;
}

AreaSpread voronoi_area_spread(const std::vector<Point2>& points, const Rectangle& box,
                               double target_area) {
  const std::vector<double> areas = voronoi_areas(points, box);
  AreaSpread spread;
  double sum = 0.0, sum2 = 0.0;
  for (const double area : areas) {
    const double ratio = area / target_area;
    spread.max_deviation = std::max(spread.max_deviation, std::abs(ratio - 1.0));
    sum += ratio;
    sum2 += ratio * ratio;
  }
  const double n = static_cast<double>(areas.size());
  spread.mean_ratio = sum / n;
  spread.std_deviation = std::sqrt(std::max(0.0, sum2 / n - spread.mean_ratio * spread.mean_ratio));
  return spread;
}

}  // namespace rockfrac
