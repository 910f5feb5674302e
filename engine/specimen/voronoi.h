// Voronoi cells of seed points clipped to a rectangle, Eq. (5) [P] (docs/specimen.md §3):
//   V(p_i) = { x in box : |x - p_i| <= |x - p_j| for all j != i }.
//
// CGAL-free interface; the only implementation is voronoi_cgal.cpp (library rockfrac_voronoi,
// which links CGAL privately, tooling.md section 4).
#pragma once

#include <vector>

#include "engine/specimen/polygon.h"

namespace rockfrac {

// Cell i of sites[i] (convex, counter-clockwise, clipped to box) for every site. Throws
// std::invalid_argument if sites is empty, a site lies outside box, or two sites coincide.
std::vector<std::vector<Point2>> voronoi_cells_in_rectangle(const std::vector<Point2>& sites,
                                                            const Rectangle& box);

// Where p lies relative to a simple polygon, decided with CGAL's exact predicates (unlike the
// crossing test, it recognises points exactly on the boundary).
enum class PolygonSide { inside, boundary, outside };
PolygonSide exact_polygon_side(const std::vector<Point2>& polygon, const Point2& p);

}  // namespace rockfrac
