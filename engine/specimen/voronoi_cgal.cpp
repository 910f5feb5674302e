// Voronoi cells by CGAL's Delaunay triangulation (the one CGAL translation unit, tooling.md 4).
//
// Method: the Delaunay triangulation of the sites plus four far sentinel points; the cell of a
// site is the polygon of the circumcentres of its incident triangles (the Voronoi vertices,
// in counter-clockwise order), clipped to the box by Sutherland-Hodgman (polygon.h).
// The sentinels lie 10 (w + h) from the box centre, so every real site is interior to the
// convex hull (its cell is bounded) and no point of the box is nearer to a sentinel than to
// its nearest site (that distance is at most the box diagonal < w + h): the clipped cells are
// those of the sites alone.
#include <array>
#include <stdexcept>
#include <string>
#include <utility>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "engine/specimen/voronoi.h"

namespace rockfrac {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using DataStructure =
    CGAL::Triangulation_data_structure_2<VertexBase, CGAL::Triangulation_face_base_2<Kernel>>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, DataStructure>;
using CgalPoint = Kernel::Point_2;

constexpr int kSentinel = -1;  // vertex info of the four far points

std::vector<std::pair<CgalPoint, int>> triangulation_input(const std::vector<Point2>& sites,
                                                           const Rectangle& box) {
  std::vector<std::pair<CgalPoint, int>> input;
  input.reserve(sites.size() + 4);
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (!box.contains(sites[i]))
      throw std::invalid_argument("voronoi: site " + std::to_string(i) + " lies outside the box");
    input.emplace_back(CgalPoint(sites[i][0], sites[i][1]), static_cast<int>(i));
  }
  const double cx = 0.5 * (box.x_min + box.x_max), cy = 0.5 * (box.y_min + box.y_max);
  const double far = 10.0 * (box.width() + box.height());
  constexpr std::array<Point2, 4> corners = {{{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}};
  for (const Point2& corner : corners)
    input.emplace_back(CgalPoint(cx + corner[0] * far, cy + corner[1] * far), kSentinel);
  return input;
}

// Circumcentres of the triangles around v, counter-clockwise: the unclipped Voronoi cell.
std::vector<Point2> unclipped_cell(const Delaunay& dt, Delaunay::Vertex_handle v) {
  std::vector<Point2> cell;
  Delaunay::Face_circulator face = dt.incident_faces(v), first = face;
  do {
    if (dt.is_infinite(face))
      throw std::logic_error("voronoi: a site lies on the convex hull despite the sentinels");
    const CgalPoint c = dt.dual(face);
    cell.push_back({c.x(), c.y()});
  } while (++face != first);
  return cell;
}

}  // namespace

std::vector<std::vector<Point2>> voronoi_cells_in_rectangle(const std::vector<Point2>& sites,
                                                            const Rectangle& box) {
  if (sites.empty()) throw std::invalid_argument("voronoi: no sites");
  if (!(box.width() > 0.0 && box.height() > 0.0))
    throw std::invalid_argument("voronoi: the box has no area");
  const auto input = triangulation_input(sites, box);
  const Delaunay dt(input.begin(), input.end());
  if (dt.number_of_vertices() != input.size())
    throw std::invalid_argument("voronoi: two sites coincide");
  std::vector<std::vector<Point2>> cells(sites.size());
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    if (v->info() != kSentinel)
      cells[static_cast<std::size_t>(v->info())] = clip_convex_polygon(unclipped_cell(dt, v), box);
  return cells;
}

PolygonSide exact_polygon_side(const std::vector<Point2>& polygon, const Point2& p) {
  std::vector<CgalPoint> vertices;
  vertices.reserve(polygon.size());
  for (const Point2& q : polygon) vertices.emplace_back(q[0], q[1]);
  switch (CGAL::bounded_side_2(vertices.begin(), vertices.end(), CgalPoint(p[0], p[1]), Kernel())) {
    case CGAL::ON_BOUNDED_SIDE: return PolygonSide::inside;
    case CGAL::ON_BOUNDARY: return PolygonSide::boundary;
    case CGAL::ON_UNBOUNDED_SIDE: return PolygonSide::outside;
  }
  return PolygonSide::outside;
}

}  // namespace rockfrac
