// Fragments and cracks as connected sets (issue 7 definitions, engine/analysis.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/analysis.h"
#include "tests/engine/engine_fixtures.h"

namespace rockfrac {
namespace {

testing::Simulation block() {
  return testing::Simulation(
      testing::homogeneous_config(SampleShape::block, LoadingTest::none));  // 125 x 75
}

TEST(Fragments, AnIntactBlockIsOneFragment) {
  testing::Simulation sim = block();
  const FragmentSummary f = find_fragments(sim.model, sim.state);
  EXPECT_EQ(f.fragments, 1);
  EXPECT_EQ(f.largest, 9375);
}

TEST(Fragments, AFullyDamagedBandSplitsTheBlockInTwo) {
  testing::Simulation sim = block();
  // One column of fully damaged particles at x = 20.2 mm: 50 columns left, 74 right.
  for (std::size_t i = 0; i < sim.state.size(); ++i)
    if (std::abs(sim.state.x[i] - 20.2e-3) < 1e-5) sim.state.damage[i] = 1.0;
  const FragmentSummary f = find_fragments(sim.model, sim.state);
  ASSERT_EQ(f.fragments, 2);
  EXPECT_EQ(f.sizes[0], 74 * 75);
  EXPECT_EQ(f.sizes[1], 50 * 75);
  EXPECT_EQ(largest_crack(sim.model, sim.state), 75);  // the band is one connected crack
}

TEST(Fragments, SmallPiecesAreBelowTheMinimumSize) {
  testing::Simulation sim = block();
  // Isolate a 2 x 2 corner by damaging the particles around it.
  for (std::size_t i = 0; i < sim.state.size(); ++i) {
    const double x = sim.state.x[i], y = sim.state.y[i];
    const bool ring = (x < 1.3e-3 && y < 36.3e-3) && !(x < 0.7e-3 && y < 35.7e-3);
    if (ring) sim.state.damage[i] = 1.0;
  }
  const FragmentSummary all = find_fragments(sim.model, sim.state, 0.99, 1);
  const FragmentSummary big = find_fragments(sim.model, sim.state, 0.99, 10);
  EXPECT_EQ(all.fragments, 2);
  EXPECT_EQ(all.sizes.back(), 4);
  EXPECT_EQ(big.fragments, 1);
}

TEST(Fragments, ADiagonalStaircaseCrackOneParticleWideSeparates) {
  testing::Simulation sim = block();  // 125 x 75: x = (i + 0.5) dx, y = 35 mm + j dx
  const double dx = sim.model.spacing;
  // Cracked particles on the diagonal i - j = 20 (8-connected through corners only).
  int cracked = 0;
  for (std::size_t i = 0; i < sim.state.size(); ++i) {
    const long col = std::lround(sim.state.x[i] / dx - 0.5);
    const long row = std::lround((sim.state.y[i] - 35e-3) / dx);  // first row at y = 35.0 mm
    if (col - row == 20) {
      sim.state.damage[i] = 1.0;
      ++cracked;
    }
  }
  ASSERT_EQ(cracked, 75);
  EXPECT_EQ(largest_crack(sim.model, sim.state), 75);  // one crack through the corners
  const FragmentSummary f = find_fragments(sim.model, sim.state);
  ASSERT_EQ(f.fragments, 2);
  EXPECT_EQ(f.particles_in_fragments, 9375 - 75);
}

TEST(Cracks, ScatteredDamageIsNotOneCrack) {
  testing::Simulation sim = block();
  EXPECT_EQ(largest_crack(sim.model, sim.state), 0);
  // Every 10th particle of a row cracked: isolated particles, each its own set.
  int cracked = 0;
  for (std::size_t i = 0; i < sim.state.size(); ++i)
    if (std::abs(sim.state.y[i] - 50.2e-3) < 1e-5 && (cracked++ % 10 == 0))
      sim.state.damage[i] = 0.995;
  EXPECT_EQ(largest_crack(sim.model, sim.state), 1);
  EXPECT_EQ(largest_crack(sim.model, sim.state, 0.999), 0);  // below the threshold
}

// crack_planes (issue 11 acceptance 2) on hand-made tensile cracks of the 125 x 75 block: the
// plane angle comes from each particle's crack normal, the span from the largest connected set.
void crack_column(testing::Simulation& sim, double x, double nx, double ny) {
  for (std::size_t i = 0; i < sim.state.size(); ++i)
    if (std::abs(sim.model.x0[i] - x) < 1e-5) {
      sim.state.tensile_damage[i] = 1.0;
      sim.state.crack_normal_x[i] = nx;
      sim.state.crack_normal_y[i] = ny;
    }
}

TEST(Cracks, CrackPlanesOfAnAxialColumnAreAlongTheLoadAndSpanTheHeight) {
  testing::Simulation sim = block();
  EXPECT_TRUE(std::isnan(crack_planes(sim.model, sim.state).mean_angle_to_load_degrees));
  crack_column(sim, 20.2e-3, 1.0, 0.0);  // normal along x: the crack plane runs along y
  const CrackPlanes p = crack_planes(sim.model, sim.state);
  EXPECT_EQ(p.particles, 75);
  EXPECT_NEAR(p.mean_angle_to_load_degrees, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.fraction_within_20_degrees, 1.0);
  EXPECT_NEAR(p.largest_span_over_height, 1.0, 1e-12);
  EXPECT_EQ(p.histogram[0], 75);
}

TEST(Cracks, CrackPlanesAverageTheNormalsAndTakeTheLargestSetsSpan) {
  testing::Simulation sim = block();
  const double c30 = std::cos(std::numbers::pi / 6), s30 = std::sin(std::numbers::pi / 6);
  crack_column(sim, 20.2e-3, c30, -s30);  // planes at 30 degrees to y, 75 particles
  // 25 particles of a row with normal along y (planes at 90 degrees), far from the column.
  const double row_y = sim.model.sample_extent.y_min + 10 * sim.model.spacing;
  const double x_min = sim.model.sample_extent.x_min;
  for (std::size_t i = 0; i < sim.state.size(); ++i)
    if (std::abs(sim.model.y0[i] - row_y) < 1e-5 && sim.model.x0[i] > x_min + 30e-3 &&
        sim.model.x0[i] < x_min + 40e-3) {
      sim.state.tensile_damage[i] = 1.0;
      sim.state.crack_normal_y[i] = 1.0;
    }
  const CrackPlanes p = crack_planes(sim.model, sim.state);
  ASSERT_EQ(p.particles, 100);
  EXPECT_NEAR(p.mean_angle_to_load_degrees, (75 * 30.0 + 25 * 90.0) / 100, 1e-9);
  EXPECT_DOUBLE_EQ(p.fraction_within_20_degrees, 0.0);
  EXPECT_NEAR(p.largest_span_over_height, 1.0, 1e-12);  // the column, not the row
  // 30 degrees, on the edge of bins 5 and 6 up to rounding; 90 in the last bin; nothing elsewhere
  EXPECT_EQ(p.histogram[5] + p.histogram[6], 75);
  EXPECT_EQ(p.histogram[crack_plane_bins - 1], 25);
  int total = 0;
  for (int n : p.histogram) total += n;
  EXPECT_EQ(total, p.particles);
  // Shear damage alone (D = 1, no tensile crack) is not a crack plane.
  testing::Simulation shear = block();
  for (double& d : shear.state.damage) d = 1.0;
  EXPECT_EQ(crack_planes(shear.model, shear.state).particles, 0);
}

// crack_orientation on synthetic cracks: straight lines of cracked particles spaced dx along a
// direction alpha from the x axis have their principal axis at 90 - |alpha| to the load axis
// y, for any alpha; two lines far apart are two clusters, and the mean is weighted by size.
TEST(Cracks, OrientationOfSyntheticLinesIsTheirAngleToTheLoadAxis) {
  const double dx = 0.4e-3;
  for (const double alpha : {0.0, 15.0, 30.0, 45.0, 60.0, 90.0, -30.0, 120.0}) {
    std::vector<double> x, y, damage;
    const double a = alpha * std::numbers::pi / 180.0;
    for (int k = 0; k < 20; ++k) {
      x.push_back(10e-3 + k * dx * std::cos(a));
      y.push_back(10e-3 + k * dx * std::sin(a));
      damage.push_back(1.0);
    }
    x.push_back(0.0), y.push_back(0.0), damage.push_back(0.5);  // intact: not in any cluster
    const CrackOrientation o = crack_orientation(x, y, damage, dx);
    ASSERT_EQ(o.sizes.size(), 1u) << alpha;
    EXPECT_EQ(o.sizes[0], 20);
    const double folded = std::abs(std::remainder(alpha, 180.0));  // to the x axis, [0, 90]
    EXPECT_NEAR(o.angles_to_load_degrees[0], 90.0 - folded, 1e-9) << alpha;
  }
  // A horizontal line of 30 and a vertical one of 10, 20 mm apart: (30 * 90 + 10 * 0) / 40.
  std::vector<double> x, y, damage;
  for (int k = 0; k < 30; ++k) x.push_back(k * dx), y.push_back(0.0), damage.push_back(1.0);
  for (int k = 0; k < 10; ++k) x.push_back(0.0), y.push_back(20e-3 + k * dx), damage.push_back(1.0);
  x.push_back(30e-3), y.push_back(30e-3), damage.push_back(1.0);  // a lone particle: under 3
  const CrackOrientation o = crack_orientation(x, y, damage, dx);
  ASSERT_EQ(o.sizes.size(), 2u);
  EXPECT_EQ(o.particles, 40);
  EXPECT_NEAR(o.mean_angle_to_load_degrees, 67.5, 1e-9);
  EXPECT_TRUE(std::isnan(crack_orientation(x, y, std::vector<double>(x.size(), 0.0), dx)
                             .mean_angle_to_load_degrees));
}

// loading_modulus (docs/materials.md §7.6): the slope between 20 and 50 % of the peak, blind to
// a soft start below 20 %, to the softened curve near the peak and to the post-peak branch.
TEST(LoadingModulus, IsTheSlopeBetweenTwentyAndFiftyPercentOfThePeak) {
  std::vector<double> strain, stress;
  const double e = 66.5e9;  // [Pa]
  for (int i = 0; i <= 200; ++i) {
    const double eps = 1e-5 * i;
    double s = eps < 2e-4 ? 0.5 * e * eps : e * (eps - 1e-4);  // soft start, then slope E
    if (eps > 1.5e-3) s = e * 1.4e-3 - 0.2 * e * (eps - 1.5e-3);  // softened, post-peak falls
    strain.push_back(eps);
    stress.push_back(s);
  }
  // peak 93.1 MPa at 1.5e-3; 20 % = 18.6 MPa lies past the soft start (6.65 MPa at 2e-4).
  EXPECT_NEAR(loading_modulus(strain, stress) / e, 1.0, 1e-9);
}

TEST(LoadingModulus, IsNaNWithoutEnoughSamplesOrLoad) {
  EXPECT_TRUE(std::isnan(loading_modulus({}, {})));
  EXPECT_TRUE(std::isnan(loading_modulus({0, 1e-3, 2e-3}, {0, -1, -2})));
  EXPECT_TRUE(std::isnan(loading_modulus({0, 1e-3, 2e-3}, {0, 3e7, 1e8})));  // one in window
}

}  // namespace
}  // namespace rockfrac
