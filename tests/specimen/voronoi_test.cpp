// Voronoi cells clipped to the rectangle, Eq. (5) (docs/specimen.md §3), and the polygon helpers.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/specimen/lattice.h"
#include "engine/specimen/seeds.h"
#include "engine/specimen/voronoi.h"

namespace rockfrac {
namespace {

TEST(Polygon, AreaOfACounterClockwiseUnitSquareIsOne) {
  const std::vector<Point2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_DOUBLE_EQ(polygon_area(square), 1.0);
  const std::vector<Point2> clockwise(square.rbegin(), square.rend());
  EXPECT_DOUBLE_EQ(polygon_area(clockwise), -1.0);
}

TEST(Polygon, CrossingTestInsideOutside) {
  const std::vector<Point2> triangle = {{0, 0}, {4, 0}, {0, 4}};
  EXPECT_TRUE(crossing_test(triangle, {1, 1}));
  EXPECT_FALSE(crossing_test(triangle, {3, 3}));
  EXPECT_FALSE(crossing_test(triangle, {-1, 1}));
  EXPECT_FALSE(crossing_test(triangle, {1, 5}));
}

// A point on an edge shared by two cells is counted in exactly one of them (either edge
// direction), so a tiling assigns it once.
TEST(Polygon, PointOnASharedEdgeIsInExactlyOneCell) {
  const std::vector<Point2> left = {{0, 0}, {0.3, 0}, {0.7, 1}, {0, 1}};
  const std::vector<Point2> right = {{0.3, 0}, {1, 0}, {1, 1}, {0.7, 1}};
  for (double y : {0.1, 0.25, 0.5, 0.8}) {
    const Point2 on_edge = {0.3 + 0.4 * y, y};
    EXPECT_EQ(crossing_test(left, on_edge) + crossing_test(right, on_edge), 1) << y;
  }
}

TEST(Polygon, ClippingABigTriangleToTheBoxGivesTheBox) {
  const Rectangle box{0, 0, 2, 1};
  const std::vector<Point2> triangle = {{-10, -10}, {20, -10}, {-10, 20}};
  const std::vector<Point2> clipped = clip_convex_polygon(triangle, box);
  EXPECT_EQ(clipped.size(), 4u);
  EXPECT_DOUBLE_EQ(polygon_area(clipped), 2.0);
}

TEST(Voronoi, TwoSitesSplitTheBoxAtTheBisector) {
  const Rectangle box{0, 0, 1, 1};
  const auto cells = voronoi_cells_in_rectangle({{0.25, 0.5}, {0.75, 0.5}}, box);
  ASSERT_EQ(cells.size(), 2u);
  // Bisector x = 0.5: each half has area 0.5 (1e-15: rounding of the circumcentres).
  EXPECT_NEAR(polygon_area(cells[0]), 0.5, 1e-15);
  EXPECT_NEAR(polygon_area(cells[1]), 0.5, 1e-15);
  for (const Point2& v : cells[0]) EXPECT_LE(v[0], 0.5 + 1e-15);
  for (const Point2& v : cells[1]) EXPECT_GE(v[0], 0.5 - 1e-15);
}

// Acceptance 2: the clipped cells of N1 tile the rectangle and hold their own seeds.
TEST(Voronoi, N1CellsTileTheRectangleAndContainTheirSeeds) {
  const Rectangle box = lattice_rectangle(n1_lattice(LatticeConfig{}));
  const SeedPoints seeds = generate_seed_points(PolycrystalConfig{}, box);
  const auto cells = voronoi_cells_in_rectangle(seeds.points, box);
  ASSERT_EQ(cells.size(), seeds.points.size());
  double total = 0.0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double area = polygon_area(cells[i]);
    EXPECT_GT(area, 0.0) << "cell " << i << " is empty or clockwise";
    total += area;
    EXPECT_EQ(exact_polygon_side(cells[i], seeds.points[i]), PolygonSide::inside) << i;
    EXPECT_TRUE(crossing_test(cells[i], seeds.points[i])) << i;
  }
  // The tiling is exact up to rounding of the vertex coordinates: 1e-9 relative.
  EXPECT_NEAR(total / box.area(), 1.0, 1e-9);
  std::printf("sum of %zu cell areas / box area - 1 = %.3g\n", cells.size(), total / box.area() - 1);
}

// Every vertex of every cell is at least as near to its own seed as to any other (Eq. 5).
TEST(Voronoi, CellVerticesAreNoNearerToAnotherSeed) {
  const Rectangle box{0, 0, 20e-3, 20e-3};
  const SeedPoints seeds = generate_seed_points(PolycrystalConfig{}, box);
  const auto cells = voronoi_cells_in_rectangle(seeds.points, box);
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (const Point2& v : cells[i]) {
      const double own = std::hypot(v[0] - seeds.points[i][0], v[1] - seeds.points[i][1]);
      for (const Point2& s : seeds.points)
        // 1e-12 m: circumcentres are constructed in floating point (Epick).
        ASSERT_LE(own, std::hypot(v[0] - s[0], v[1] - s[1]) + 1e-12);
    }
}

TEST(Voronoi, RejectsCoincidentAndOutsideSites) {
  const Rectangle box{0, 0, 1, 1};
  EXPECT_THROW(voronoi_cells_in_rectangle({{0.5, 0.5}, {0.5, 0.5}}, box), std::invalid_argument);
  EXPECT_THROW(voronoi_cells_in_rectangle({{0.5, 1.5}}, box), std::invalid_argument);
  EXPECT_THROW(voronoi_cells_in_rectangle({}, box), std::invalid_argument);
}

TEST(Voronoi, ExactSideRecognisesTheBoundary) {
  const std::vector<Point2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(exact_polygon_side(square, {0.5, 0.5}), PolygonSide::inside);
  EXPECT_EQ(exact_polygon_side(square, {1.0, 0.5}), PolygonSide::boundary);
  EXPECT_EQ(exact_polygon_side(square, {1.5, 0.5}), PolygonSide::outside);
}

}  // namespace
}  // namespace rockfrac
