// Particle arrangements besides the square lattice (docs/discretisation.md): the hexagonal
// lattice and the relaxed blue noise, each particle of area dx^2; the specimen cuts and the
// crossing-test grain assignment on every arrangement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/specimen/arrangement.h"
#include "engine/specimen/lattice.h"
#include "engine/specimen/point_grid.h"
#include "engine/specimen/specimen.h"
#include "engine/specimen/voronoi.h"
#include "tests/support/arrangements.h"

namespace rockfrac {
namespace {

constexpr double kSpacing = 0.4e-3;  // dx [m]

// Distance from each point to its nearest other point [m].
std::vector<double> nearest_distances(const std::vector<Point2>& points, const Rectangle& box) {
  PointGrid grid(box, kSpacing);
  for (const Point2& p : points) grid.insert(p);
  std::vector<double> nearest(points.size(), 1e9);
  for (std::size_t k = 0; k < points.size(); ++k)
    grid.for_each_near(points[k], 3, [&](int j, const Point2& q) {
      if (j != static_cast<int>(k))
        nearest[k] = std::min(nearest[k], std::hypot(q[0] - points[k][0], q[1] - points[k][1]));
    });
  return nearest;
}

TEST(HexagonalArrangement, SitesAreATriangularLatticeOfAreaDxSquaredEach) {
  const Rectangle box{0, 0, 20e-3, 40e-3};
  const std::vector<Point2> points = hexagonal_points(box, kSpacing);
  const double a = kSpacing * std::sqrt(2.0 / std::sqrt(3.0));
  for (const Point2& p : points) ASSERT_TRUE(box.contains(p));
  for (double d : nearest_distances(points, box)) ASSERT_NEAR(d, a, 1e-12);
  // N dx^2 fills the rectangle up to the rounding of the column and row counts.
  const double filled = points.size() * kSpacing * kSpacing / box.area();
  std::printf("[measured] hexagonal: %zu sites, N dx^2 / area = %.5f\n", points.size(), filled);
  EXPECT_NEAR(filled, 1.0, 0.01);
  // Interior cells are hexagons of area a (sqrt(3)/2) a = dx^2; only the edge cells differ.
  const AreaSpread spread = voronoi_area_spread(points, box, kSpacing * kSpacing);
  std::printf("[measured] hexagonal Voronoi area / dx^2: rms %.4f, max |dev| %.4f (edge cells)\n",
              spread.std_deviation, spread.max_deviation);
  int exact = 0;
  for (const auto& cell : voronoi_cells_in_rectangle(points, box))
    exact += std::abs(polygon_area(cell) / (kSpacing * kSpacing) - 1.0) < 1e-9;
  EXPECT_GE(exact, static_cast<int>(0.9 * points.size()));
}

TEST(BlueNoiseArrangement, IsDeterministicFromItsSeed) {
  const Rectangle box{0, 0, 8e-3, 8e-3};
  EXPECT_EQ(blue_noise_points(box, kSpacing, 7, 5), blue_noise_points(box, kSpacing, 7, 5));
  EXPECT_NE(blue_noise_points(box, kSpacing, 7, 5), blue_noise_points(box, kSpacing, 8, 5));
}

// Lloyd relaxation evens the cells out from the jittered start (rms 25 %), but a centroidal
// tessellation keeps the area differences of its 5- and 7-sided cells (about 5 % rms even
// after 200 iterations): the particles therefore carry their Voronoi areas, not dx^2.
TEST(BlueNoiseArrangement, LloydRelaxationEvensTheVoronoiAreasAndSpacing) {
  const Rectangle box{0, 0, 20e-3, 40e-3};
  const double target = kSpacing * kSpacing;
  const AreaSpread jittered = voronoi_area_spread(blue_noise_points(box, kSpacing, 1, 0), box, target);
  const std::vector<Point2> points = blue_noise_points(box, kSpacing, 1, 30);
  const AreaSpread relaxed = voronoi_area_spread(points, box, target);
  const std::vector<double> nearest = nearest_distances(points, box);
  const double closest = *std::min_element(nearest.begin(), nearest.end());
  std::printf("[measured] blue noise, 30 Lloyd iterations: %zu sites, Voronoi area / dx^2: "
              "rms %.4f, max |dev| %.4f (jittered start: rms %.4f, max %.4f); closest pair "
              "%.3f dx\n",
              points.size(), relaxed.std_deviation, relaxed.max_deviation,
              jittered.std_deviation, jittered.max_deviation, closest / kSpacing);
  EXPECT_EQ(points.size(), 50u * 100u);  // the square count: mean area exactly dx^2
  EXPECT_NEAR(relaxed.mean_ratio, 1.0, 1e-9);
  EXPECT_LT(relaxed.std_deviation, 0.25 * jittered.std_deviation);
  EXPECT_LT(relaxed.std_deviation, 0.07);
  EXPECT_LT(relaxed.max_deviation, 0.30);
  EXPECT_GT(closest, 0.7 * kSpacing);  // blue noise: no clumped pairs
}

TEST(BlueNoiseArrangement, ParticlesCarryTheirVoronoiAreasWhichTileN1) {
  SimulationConfig c;
  c.lattice.width = 8e-3;
  c.lattice.height = 8e-3;
  c.lattice.arrangement = Arrangement::blue_noise;
  c.polycrystal.enabled = false;
  const Specimen n1 = build_n1_specimen(c);
  ASSERT_EQ(n1.area.size(), n1.size());
  double total = 0.0;
  for (double a : n1.area) total += a;
  EXPECT_NEAR(total / (8e-3 * 8e-3), 1.0, 1e-12);
  c.lattice.arrangement = Arrangement::hexagonal;
  EXPECT_TRUE(build_n1_specimen(c).area.empty());  // regular: dx^2 each
}

// A small polycrystalline N1 (20 x 40 mm, about 5000 particles) on each arrangement.
SimulationConfig small_polycrystal(Arrangement arrangement, SampleShape shape) {
  SimulationConfig c = testing::small_polycrystal(arrangement, shape, 20e-3, 40e-3);
  c.sample.disc_diameter = 16e-3;
  c.sample.disc_centre = {10e-3, 20e-3};
  c.sample.block_y_min = 12e-3;
  c.sample.block_y_max = 28e-3;
  return c;
}

class EveryArrangement : public ::testing::TestWithParam<Arrangement> {};

TEST_P(EveryArrangement, CrossingTestAssignsEveryParticleToItsVoronoiGrain) {
  const Specimen n1 = build_n1_specimen(small_polycrystal(GetParam(), SampleShape::n1));
  const Polycrystal& pc = *n1.polycrystal;
  std::printf("[measured] %zu particles, %zu grains; %d in no cell, %d in several, %d "
              "disagreements with the nearest seed\n",
              n1.size(), pc.grains.size(), pc.particles_without_polygon,
              pc.particles_in_several_polygons, pc.nearest_seed_disagreements);
  for (int g : n1.grain) ASSERT_GE(g, 0);
  EXPECT_LE(pc.particles_without_polygon + pc.particles_in_several_polygons,
            static_cast<int>(n1.size()) / 1000);
  EXPECT_LE(pc.nearest_seed_disagreements, static_cast<int>(n1.size()) / 1000);
  int assigned = 0;
  for (const Grain& g : pc.grains) assigned += g.particle_count;
  EXPECT_EQ(assigned, static_cast<int>(n1.size()));
}

double total_area(const Specimen& s) {
  if (s.area.empty()) return s.size() * s.spacing * s.spacing;
  double total = 0.0;
  for (double a : s.area) total += a;
  return total;
}

// The disc's area within 1 %; the block's within one particle row (the hexagonal row pitch
// 0.93 dx is not a divisor of the 16 mm: 2.3 % of the block per row).
TEST_P(EveryArrangement, DiscAndBlockCutsHaveTheirArea) {
  const Specimen disc = build_specimen(small_polycrystal(GetParam(), SampleShape::disc));
  const Specimen block = build_specimen(small_polycrystal(GetParam(), SampleShape::block));
  const double disc_ratio = total_area(disc) / (std::numbers::pi * 8e-3 * 8e-3);
  const double block_ratio = total_area(block) / (20e-3 * 16e-3);
  std::printf("[measured] disc D = 16 mm: %zu particles, area sum / (pi D^2/4) = %.4f; block "
              "20 x 16 mm: %zu particles, area sum / area = %.4f\n",
              disc.size(), disc_ratio, block.size(), block_ratio);
  EXPECT_NEAR(disc_ratio, 1.0, 0.01);
  EXPECT_NEAR(block_ratio, 1.0, 0.93 * kSpacing / 16e-3);
  for (std::size_t k = 0; k < disc.size(); ++k)
    ASSERT_LE(std::hypot(disc.x[k] - 10e-3, disc.y[k] - 20e-3), 8e-3 * (1 + 1e-9));
  for (std::size_t k = 0; k < block.size(); ++k) {
    ASSERT_GE(block.y[k], 12e-3 - 1e-9);
    ASSERT_LT(block.y[k], 28e-3);
  }
}

INSTANTIATE_TEST_SUITE_P(Arrangements, EveryArrangement, testing::every_arrangement(),
                         testing::arrangement_name);

// lattice.rotation_degrees (rotated_points_in_bands): a block cut from a rotated square lattice
// has its particle areas tiling it, one straight row of round(W/dx) particles dx/2 inside each
// face, and an interior whose nearest-neighbour directions are the lattice's turned by theta.
// A frame draws each particle as a square of half-width splat_half_width around its centre,
// each pixel showing the nearest centre (render/splat.h): intact material shows no gap when
// every point of the interior lies within that square of its nearest centre. Checked on 20,000
// points of the interior of a 20 x 40 mm N1 (2 mm from the edges, where cells are whole), on
// every arrangement and turned by 30 degrees; the square lattice's dx/2 must stay exact.
TEST_P(EveryArrangement, FrameSplatsCoverEveryParticlesVoronoiCell) {
  for (const double degrees : {0.0, 30.0}) {
    LatticeConfig config = small_polycrystal(GetParam(), SampleShape::n1).lattice;
    config.rotation_degrees = degrees;
    const Lattice lattice = n1_lattice(config);
    const Rectangle box = lattice_rectangle(lattice);
    PointGrid grid(box, kSpacing);
    for (int k = 0; k < lattice.size(); ++k) grid.insert({lattice.x(k), lattice.y(k)});
    const double half = splat_half_width(config);
    double worst = 0.0;  // the largest max(|dx|, |dy|) to the nearest centre [m]
    std::uint64_t u = 12345;
    for (int sample = 0; sample < 20000; ++sample) {
      u = u * 6364136223846793005ULL + 1442695040888963407ULL;
      const double fx = static_cast<double>(u >> 11) * 0x1.0p-53;
      u = u * 6364136223846793005ULL + 1442695040888963407ULL;
      const double fy = static_cast<double>(u >> 11) * 0x1.0p-53;
      const Point2 p{box.x_min + 2e-3 + fx * (box.width() - 4e-3),
                     box.y_min + 2e-3 + fy * (box.height() - 4e-3)};
      double best = 1e9, extent = 0.0;
      grid.for_each_near(p, 3, [&](int, const Point2& q) {
        const double d = std::hypot(q[0] - p[0], q[1] - p[1]);
        if (d < best) {
          best = d;
          extent = std::max(std::abs(q[0] - p[0]), std::abs(q[1] - p[1]));
        }
      });
      worst = std::max(worst, extent);
    }
    std::printf("[measured] %s, turned %g deg: farthest cell point %.4f dx, splat half-width %.4f dx\n",
                testing::arrangement_label(GetParam()), degrees, worst / kSpacing, half / kSpacing);
    EXPECT_LE(worst, half) << degrees;
    if (GetParam() == Arrangement::square && degrees == 0.0) EXPECT_EQ(half, 0.5 * kSpacing);
  }
}

TEST(RotatedArrangement, BlockHasFlatFacesAreasThatTileItAndARotatedInterior) {
  for (const double degrees : {15.0, 30.0, 45.0}) {
    SimulationConfig c;
    c.lattice.width = 16e-3;
    c.lattice.height = 24e-3;
    c.lattice.rotation_degrees = degrees;
    c.polycrystal.enabled = false;
    c.sample.shape = SampleShape::block;
    c.sample.block_y_min = 7e-3;
    c.sample.block_y_max = 17e-3;
    const Specimen block = build_specimen(c);
    ASSERT_EQ(block.area.size(), block.size());
    double total = 0.0;
    int top = 0, bottom = 0;
    for (std::size_t k = 0; k < block.size(); ++k) {
      total += block.area[k];
      top += std::abs(block.y[k] - (17e-3 - 0.5 * kSpacing)) < 1e-12;
      bottom += std::abs(block.y[k] - (7e-3 + 0.5 * kSpacing)) < 1e-12;
      ASSERT_GE(block.y[k], 7e-3 + 0.5 * kSpacing - 1e-12);
      ASSERT_LE(block.y[k], 17e-3 - 0.5 * kSpacing + 1e-12);
    }
    EXPECT_NEAR(total / (16e-3 * 10e-3), 1.0, 1e-12) << degrees;
    EXPECT_EQ(top, 40) << degrees;
    EXPECT_EQ(bottom, 40) << degrees;
    // An interior particle: its four nearest neighbours at dx in the directions theta + k 90 deg.
    const double cx = 8e-3, cy = 12e-3;
    std::size_t centre = 0;
    for (std::size_t k = 0; k < block.size(); ++k)
      if (std::hypot(block.x[k] - cx, block.y[k] - cy) <
          std::hypot(block.x[centre] - cx, block.y[centre] - cy))
        centre = k;
    int at_lattice_angle = 0;
    for (std::size_t k = 0; k < block.size(); ++k) {
      const double dx = block.x[k] - block.x[centre], dy = block.y[k] - block.y[centre];
      if (k == centre || std::abs(std::hypot(dx, dy) - kSpacing) > 1e-9) continue;
      const double angle = std::atan2(dy, dx) * 180.0 / std::numbers::pi - degrees;
      at_lattice_angle += std::abs(std::remainder(angle, 90.0)) < 1e-6;
    }
    EXPECT_EQ(at_lattice_angle, 4) << degrees;
  }
}

}  // namespace
}  // namespace rockfrac
