// Particle -> grain by the crossing test, cross-checked against the nearest seed (docs/specimen.md
// §4).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/specimen/assignment.h"
#include "engine/specimen/point_grid.h"
#include "engine/specimen/random.h"
#include "engine/specimen/seeds.h"
#include "engine/specimen/voronoi.h"

namespace rockfrac {
namespace {

int brute_force_nearest(const std::vector<Point2>& points, const Point2& p) {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double dx = points[i][0] - p[0], dy = points[i][1] - p[1];
    if (dx * dx + dy * dy < best_d2) best = static_cast<int>(i), best_d2 = dx * dx + dy * dy;
  }
  return best;
}

// The grid's nearest point is exactly the brute-force one (lowest index on ties), also when the
// query is far from every point (several empty rings).
TEST(PointGrid, NearestIsTheBruteForceNearest) {
  const Rectangle box{0, 0, 3, 1};
  UniformStream random(7, RandomStream::seed_points);
  std::vector<Point2> points;
  PointGrid grid(box, 0.05);
  for (int i = 0; i < 40; ++i) {
    points.push_back({0.5 * random.half_open(), random.half_open()});  // all in x < 0.5
    grid.insert(points.back());
  }
  for (int q = 0; q < 2000; ++q) {
    const Point2 p = {3 * random.half_open(), random.half_open()};
    ASSERT_EQ(grid.nearest(p), brute_force_nearest(points, p)) << q;
  }
}

// Acceptance 3: the crossing test and the nearest seed agree on >= 99.9 % of N1's particles.
// Their disagreement can only come from rounding within ~1e-16 m of a cell edge.
TEST(Assignment, CrossingTestAgreesWithTheNearestSeed) {
  const Lattice lattice = n1_lattice(LatticeConfig{});
  const Rectangle box = lattice_rectangle(lattice);
  const SeedPoints seeds = generate_seed_points(PolycrystalConfig{}, box);
  const auto cells = voronoi_cells_in_rectangle(seeds.points, box);
  const ParticleAssignment a = assign_particles(lattice, seeds.points, cells);
  const std::vector<int> nearest = nearest_seeds(lattice, seeds.points);
  int agree = 0;
  for (int k = 0; k < lattice.size(); ++k) agree += a.grain[k] == nearest[k];
  std::printf("crossing test vs nearest seed: %d of %d agree; %d in no cell, %d in several, "
              "%d disagreements\n",
              agree, lattice.size(), a.without_polygon, a.in_several_polygons,
              a.nearest_seed_disagreements);
  EXPECT_GE(agree, static_cast<int>(std::ceil(0.999 * lattice.size())));
  // The fallbacks are edge cases: at most 0.1 % of particles.
  EXPECT_LE(a.without_polygon + a.in_several_polygons, lattice.size() / 1000);
  for (int g : a.grain) ASSERT_GE(g, 0);
}

TEST(Assignment, NearestSeedsMatchBruteForce) {
  const Lattice lattice = n1_lattice(LatticeConfig{});
  const SeedPoints seeds = generate_seed_points(PolycrystalConfig{}, lattice_rectangle(lattice));
  const std::vector<int> nearest = nearest_seeds(lattice, seeds.points);
  for (int k = 0; k < lattice.size(); k += 7)  // every 7th particle keeps the test fast
    ASSERT_EQ(nearest[k], brute_force_nearest(seeds.points, {lattice.x(k), lattice.y(k)})) << k;
}

// A particle outside every polygon (here: no polygons given at all) falls back to its
// nearest seed and is counted.
TEST(Assignment, ParticlesInNoPolygonFallBackToTheNearestSeedAndAreCounted) {
  LatticeConfig small;
  small.width = 4e-3;
  small.height = 4e-3;
  const Lattice lattice = n1_lattice(small);
  const std::vector<Point2> seeds = {{1e-3, 1e-3}, {3e-3, 3e-3}};
  const std::vector<std::vector<Point2>> no_cells(2);
  const ParticleAssignment a = assign_particles(lattice, seeds, no_cells);
  EXPECT_EQ(a.without_polygon, lattice.size());
  EXPECT_EQ(a.grain, nearest_seeds(lattice, seeds));
}

}  // namespace
}  // namespace rockfrac
