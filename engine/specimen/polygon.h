// Plane geometry of the grain cells: points, the specimen rectangle, polygon area, the
// crossing (even-odd ray) test and the clipping of a convex cell to the rectangle.
//
//   area (shoelace):  A = 1/2 sum_i (x_i y_{i+1} - x_{i+1} y_i)   (> 0 counter-clockwise)
//   crossing test [P, docs/specimen.md §4; Shimrat 1962, Haines 1994]: a ray from p towards +x
//     crosses the boundary an odd number of times iff p is inside.
//   clipping: Sutherland-Hodgman against the four half-planes of the rectangle (the Voronoi
//     cells are convex, so the result is the exact intersection).
//
// Header-only and CGAL-free: both the CGAL translation unit (voronoi_cgal.cpp) and the
// engine use it.
//
// Bit-consistency between neighbouring cells: every edge computation (ray crossing
// abscissa, clip intersection) orders the two endpoints canonically first, so an edge shared
// by two cells (stored a->b in one and b->a in the other) gives bit-identical numbers in both.
// A particle on a shared edge is then counted in exactly one of the two cells.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace rockfrac {

using Point2 = std::array<double, 2>;  // (x, y) [m]

// Axis-aligned rectangle [x_min, x_max] x [y_min, y_max] [m].
struct Rectangle {
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;

  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
  double area() const { return width() * height(); }
  bool contains(const Point2& p) const {
    return p[0] >= x_min && p[0] <= x_max && p[1] >= y_min && p[1] <= y_max;
  }
};

// Signed shoelace area [m^2]: positive for a counter-clockwise polygon.
inline double polygon_area(const std::vector<Point2>& polygon) {
  double twice_area = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    twice_area += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5 * twice_area;
}

// Diameter of the circle of the same area, d = sqrt(4 A / pi) [m].
inline double equivalent_diameter(double area) { return std::sqrt(4.0 * area / std::numbers::pi); }

// Crossing test: true iff p is inside the polygon by the even-odd rule. Edges are taken
// half-open in y (lower endpoint included, upper excluded); a point exactly on a non-horizontal
// edge belongs to the cell on the edge's +x side, so a tiling counts every point once.
inline bool crossing_test(const std::vector<Point2>& polygon, const Point2& p) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    Point2 lo = polygon[i];
    Point2 hi = polygon[(i + 1) % n];
    if (hi[1] < lo[1] || (hi[1] == lo[1] && hi[0] < lo[0])) std::swap(lo, hi);
    if (!(lo[1] <= p[1] && p[1] < hi[1])) continue;
    const double x_cross = lo[0] + (p[1] - lo[1]) * (hi[0] - lo[0]) / (hi[1] - lo[1]);
    if (p[0] < x_cross) inside = !inside;
  }
  return inside;
}

namespace polygon_detail {

// One Sutherland-Hodgman pass against the half-plane {q : side * (q[axis] - bound) >= 0}.
inline std::vector<Point2> clip_half_plane(const std::vector<Point2>& polygon, int axis,
                                           double bound, double side) {
  std::vector<Point2> out;
  out.reserve(polygon.size() + 2);
  const auto inside = [&](const Point2& q) { return side * (q[axis] - bound) >= 0.0; };
  const auto intersection = [&](Point2 a, Point2 b) {
    if (b < a) std::swap(a, b);  // canonical order: shared edges give identical points
    const double t = (bound - a[axis]) / (b[axis] - a[axis]);
    Point2 q;
    q[axis] = bound;
    q[1 - axis] = a[1 - axis] + t * (b[1 - axis] - a[1 - axis]);
    return q;
  };
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& current = polygon[i];
    const Point2& next = polygon[(i + 1) % n];
    const bool current_in = inside(current), next_in = inside(next);
    if (current_in) out.push_back(current);
    if (current_in != next_in) out.push_back(intersection(current, next));
  }
  return out;
}

// Drop consecutive repeated vertices (a vertex on a clip line is emitted twice).
inline void remove_repeated_vertices(std::vector<Point2>& polygon) {
  std::vector<Point2> out;
  out.reserve(polygon.size());
  for (const Point2& q : polygon)
    if (out.empty() || q != out.back()) out.push_back(q);
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  polygon = std::move(out);
}

}  // namespace polygon_detail

// The part of a convex polygon inside the rectangle (same orientation; empty if disjoint).
inline std::vector<Point2> clip_convex_polygon(const std::vector<Point2>& polygon,
                                               const Rectangle& box) {
  using polygon_detail::clip_half_plane;
  std::vector<Point2> clipped = clip_half_plane(polygon, 0, box.x_min, +1.0);
  clipped = clip_half_plane(clipped, 0, box.x_max, -1.0);
  clipped = clip_half_plane(clipped, 1, box.y_min, +1.0);
  clipped = clip_half_plane(clipped, 1, box.y_max, -1.0);
  polygon_detail::remove_repeated_vertices(clipped);
  return clipped;
}

}  // namespace rockfrac
