// The discretisation options of docs/discretisation.md: the smoothing length ratio h/dx and the
// particle arrangements (square, hexagonal, blue noise). Neighbour counts follow the kernel
// support; loaded polycrystal samples run on every arrangement; one small run per arrangement
// has its final state hash pinned (a change of results must be a decision), and the state is
// independent of the thread count and resumes bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>

#include "tests/engine/engine_fixtures.h"
#include "tests/support/arrangements.h"

namespace rockfrac {
namespace {

using testing::arrangement_label;

// A free homogeneous 16 x 16 mm body (1600 particles at dx = 0.4 mm) on `arrangement`.
SimulationConfig free_body(Arrangement arrangement, double smoothing_length_ratio) {
  SimulationConfig c = testing::homogeneous_config(SampleShape::n1, LoadingTest::none);
  c.lattice.width = 16e-3;
  c.lattice.height = 16e-3;
  c.lattice.arrangement = arrangement;
  c.solver.smoothing_length_ratio = smoothing_length_ratio;
  return c;
}

// Sites (i, j) != (0, 0) of a lattice with basis vectors (1, 0) and (shear, rise) times
// `step` [dx] closer than 2h = 2 ratio dx (or as close, `closed`): the neighbours of an
// interior particle. The support is open (W(2h) = 0); sites at exactly 2h are found or not
// depending on the rounding of the coordinates, so both counts bound the search's.
int lattice_sites_within_2h(double ratio, double step, double shear, double rise, bool closed) {
  const double r2 = 4.0 * ratio * ratio;
  int count = 0;
  for (int i = -8; i <= 8; ++i)
    for (int j = -8; j <= 8; ++j) {
      const double x = step * (i + shear * j), y = step * rise * j, d2 = x * x + y * y;
      count += (i != 0 || j != 0) && (closed ? d2 < r2 + 1e-9 : d2 < r2 - 1e-9);
    }
  return count;
}

int square_lattice_neighbours(double ratio, bool closed = false) {
  return lattice_sites_within_2h(ratio, 1.0, 0.0, 1.0, closed);
}

// Triangular lattice of spacing a = sqrt(2/sqrt 3) dx (arrangement.h): 6, 12, 18, 30, ...
int hexagonal_lattice_neighbours(double ratio) {
  return lattice_sites_within_2h(ratio, std::sqrt(2.0 / std::sqrt(3.0)), 0.5,
                                 0.5 * std::sqrt(3.0), false);
}

struct NeighbourCounts {
  double mean = 0.0;
  int min = 1 << 30, max = 0;
};

// Neighbours of the particles farther than 2h + dx from the body's edge, after one step.
NeighbourCounts interior_neighbours(const SimulationConfig& c) {
  testing::Simulation sim(c);
  sim.run(1);
  const Model& m = sim.model;
  const double margin = m.kernel.support() + m.spacing;
  NeighbourCounts counts;
  int interior = 0;
  for (int i = 0; i < m.particle_count; ++i) {
    const double x = m.x0[i], y = m.y0[i];
    if (x - m.sample_extent.x_min < margin || m.sample_extent.x_max - x < margin ||
        y - m.sample_extent.y_min < margin || m.sample_extent.y_max - y < margin)
      continue;
    const int n = sim.scratch.neighbours.count[i];
    counts.mean += n;
    counts.min = std::min(counts.min, n);
    counts.max = std::max(counts.max, n);
    ++interior;
  }
  counts.mean /= interior;
  return counts;
}

void print_counts(const char* arrangement, double ratio, const NeighbourCounts& n) {
  std::printf("[measured] %s, h = %.1f dx: interior neighbours mean %.2f, min %d, max %d "
              "(pi (2h/dx)^2 = %.1f)\n",
              arrangement, ratio, n.mean, n.min, n.max, std::numbers::pi * 4.0 * ratio * ratio);
}

// The regular lattices: every interior particle has exactly its lattice's sites within 2h
// (square: 8, 20, 24 (+4 at exactly 2h); hexagonal: 18 and 30 at h = 1.3 and 1.5 dx).
TEST(SmoothingLength, RegularLatticeNeighboursAreTheSitesWithin2h) {
  EXPECT_EQ(square_lattice_neighbours(1.0), 8);  // the paper's stencil
  for (double ratio : {1.0, 1.3, 1.5}) {
    const NeighbourCounts n = interior_neighbours(free_body(Arrangement::square, ratio));
    print_counts("square", ratio, n);
    EXPECT_EQ(n.min, square_lattice_neighbours(ratio));
    EXPECT_LE(n.max, square_lattice_neighbours(ratio, true));
  }
  for (double ratio : {1.3, 1.5}) {
    const NeighbourCounts n = interior_neighbours(free_body(Arrangement::hexagonal, ratio));
    print_counts("hexagonal", ratio, n);
    EXPECT_EQ(n.min, hexagonal_lattice_neighbours(ratio));
    EXPECT_EQ(n.max, hexagonal_lattice_neighbours(ratio));
  }
}

// Blue noise: the mean interior count is the continuum pi (2h)^2 / dx^2 within 10 % (one
// particle per dx^2 on average; fewer close pairs than a random set).
TEST(SmoothingLength, BlueNoiseMeanNeighbourCountIsTheKernelSupportArea) {
  for (double ratio : {1.3, 1.5}) {
    const NeighbourCounts n = interior_neighbours(free_body(Arrangement::blue_noise, ratio));
    print_counts("blue_noise", ratio, n);
    EXPECT_NEAR(n.mean / (std::numbers::pi * 4.0 * ratio * ratio), 1.0, 0.10);
  }
}

// Largest |L - G| / |G| over all particles (free edges and corners included) after one step
// of a free body given the linear velocity field v = G x [-].
double worst_velocity_gradient_error(Arrangement arrangement, KernelCorrection correction) {
  SimulationConfig c = free_body(arrangement, 1.3);
  c.solver.kernel_correction = correction;
  testing::Simulation sim(c);
  const double g[2][2] = {{100.0, 50.0}, {-30.0, -200.0}};  // [1/s]
  const double norm = std::sqrt(100.0 * 100 + 50.0 * 50 + 30.0 * 30 + 200.0 * 200);
  for (int i = 0; i < sim.model.particle_count; ++i) {
    sim.state.vx[i] = g[0][0] * sim.state.x[i] + g[0][1] * sim.state.y[i];
    sim.state.vy[i] = g[1][0] * sim.state.x[i] + g[1][1] * sim.state.y[i];
  }
  sim.run(1);  // the first step's pair sums see exactly this field (Q* = Q^0)
  const Scratch& w = sim.scratch;
  double worst = 0.0;
  for (int i = 0; i < sim.model.particle_count; ++i) {
    const double exx = w.lxx[i] - g[0][0], exy = w.lxy[i] - g[0][1];
    const double eyx = w.lyx[i] - g[1][0], eyy = w.lyy[i] - g[1][1];
    worst = std::max(worst, std::sqrt(exx * exx + exy * exy + eyx * eyx + eyy * eyy) / norm);
  }
  return worst;
}

// solver.kernel_correction: the corrected velocity gradient of a linear field is exact at
// every particle, free edges and corners included; uncorrected, the edges are far off.
TEST(GradientCorrection, VelocityGradientOfALinearFieldIsExactAtFreeEdges) {
  for (Arrangement a : {Arrangement::square, Arrangement::hexagonal, Arrangement::blue_noise}) {
    const double plain = worst_velocity_gradient_error(a, KernelCorrection::none);
    for (KernelCorrection k : {KernelCorrection::randles_libersky, KernelCorrection::bonet_lok}) {
      const double corrected = worst_velocity_gradient_error(a, k);
      std::printf("[measured] %s, h = 1.3 dx: worst |L - G| / |G| uncorrected %.3f, %s %.2e\n",
                  arrangement_label(a), plain,
                  k == KernelCorrection::bonet_lok ? "bonet_lok" : "randles_libersky", corrected);
      EXPECT_LT(corrected, 1e-9);
    }
    EXPECT_GT(plain, 0.1);  // the test can tell the two apart
  }
}

// A small polycrystal (16 x 24 mm N1) with damage: a D = 12 mm disc or a 16 x 10 mm block at
// 200 /s on `arrangement`.
SimulationConfig small_loaded(Arrangement arrangement, SampleShape shape) {
  SimulationConfig c = testing::small_polycrystal(arrangement, shape, 16e-3, 24e-3);
  c.sample.disc_diameter = 12e-3;
  c.sample.disc_centre = {8e-3, 12e-3};
  c.sample.block_y_min = 7e-3;
  c.sample.block_y_max = 17e-3;
  c.loading.test = shape == SampleShape::disc ? LoadingTest::brazilian : LoadingTest::ucs;
  c.loading.strain_rate = 200.0;
  c.loading.ramp_time = 1e-6;  // [s] short: the 400 steps (8 us) see real platen loading
  c.solver.material = "utss_damage";
  return c;
}

class EveryArrangement : public ::testing::TestWithParam<Arrangement> {};

TEST_P(EveryArrangement, LoadedDiscAndBlockRunFourHundredSteps) {
  for (SampleShape shape : {SampleShape::disc, SampleShape::block}) {
    testing::Simulation sim(small_loaded(GetParam(), shape));
    ASSERT_NO_THROW(sim.run(400)) << arrangement_label(GetParam()) << " " << shape_name(shape);
    const PlatenReading r = read_platens(sim.model, sim.scratch);
    std::printf("[measured] %s %s: %d particles, after 400 steps strain %.2e, stress %.2f MPa\n",
                arrangement_label(GetParam()), shape_name(shape), sim.model.particle_count,
                r.nominal_strain, r.stress / 1e6);
    EXPECT_GT(r.force_top, 0.0);  // the platens load the sample in compression
    EXPECT_GT(r.force_bottom, 0.0);
  }
}

// Verification 6 (docs/verification.md) on a 16 x 20 mm block: the least-squares slope of the
// mean platen stress against the nominal strain over 2e-4..1e-3 at 50 /s, elastic, is E within
// the same 5 %, on every arrangement at h = 1.3 dx. Blue noise needs the flat faces of
// blue_noise_in_bands (arrangement.h): cut through the relaxed interior it gave 0.4 E. Its
// faces still add a compliance worth about 0.5 mm of length (-5.2 % on a 10 mm block, -2.2 %
// on 20 mm; docs/discretisation.md), hence the 20 mm block.
// Slope / E of the elastic 16 x 20 mm block at 50 /s on c's arrangement (and rotation).
double elastic_block_slope_ratio(SimulationConfig c, double smoothing_length_ratio) {
  c.lattice.height = 34e-3;
  c.sample.block_y_max = 27e-3;
  c.polycrystal.enabled = false;
  c.solver.material = "elastic";
  c.solver.smoothing_length_ratio = smoothing_length_ratio;
  c.loading.strain_rate = 50.0;
  c.loading.ramp_time = 0.0;  // derived: two wave transits
  testing::Simulation sim(c);
  const double slope = testing::stress_strain_slope(sim, 2e-4, 1e-3);
  const double E = sim.model.youngs_modulus[0];
  std::printf("[measured] %s rotated %.0f deg, block 16 x 20 mm, h = %.1f dx: slope %.2f GPa, "
              "E = %.2f GPa, error %.2f%%\n",
              arrangement_label(c.lattice.arrangement), c.lattice.rotation_degrees,
              smoothing_length_ratio, slope / 1e9, E / 1e9, 100 * (slope / E - 1));
  return slope / E;
}

TEST_P(EveryArrangement, ElasticBlockSlopeIsYoungsModulus) {
  EXPECT_NEAR(elastic_block_slope_ratio(small_loaded(GetParam(), SampleShape::block), 1.3), 1.0,
              0.05);
}

std::uint64_t hash_after_200_steps(const SimulationConfig& c, int threads) {
  const int default_threads = omp_get_max_threads();
  omp_set_num_threads(threads);
  testing::Simulation sim(c);
  sim.run(200);
  omp_set_num_threads(default_threads);
  return state_hash(sim.state);
}

std::uint64_t disc_hash_after_200_steps(Arrangement arrangement, int threads) {
  return hash_after_200_steps(small_loaded(arrangement, SampleShape::disc), threads);
}

TEST_P(EveryArrangement, StateHashIsIndependentOfTheThreadCount) {
  EXPECT_EQ(hash_hex(disc_hash_after_200_steps(GetParam(), 1)),
            hash_hex(disc_hash_after_200_steps(GetParam(), 2)));
}

TEST_P(EveryArrangement, CheckpointResumeMatchesTheUninterruptedRun) {
  const SimulationConfig c = small_loaded(GetParam(), SampleShape::block);
  testing::Simulation straight(c);
  straight.run(200);
  EXPECT_EQ(hash_hex(testing::hash_after_resume(c, 100, 100)), hash_hex(state_hash(straight.state)));
}

// Golden state hashes (Box2D style): the final state of the 200-step disc on each arrangement.
// A change here is a change of results: make it a decision and say why in the commit.
TEST_P(EveryArrangement, GoldenStateHashOfTheSmallDisc) {
  const std::string golden[] = {"152b65410cff135e", "9b973e918f7ac63b", "50d080876191f5e3"};
  EXPECT_EQ(hash_hex(disc_hash_after_200_steps(GetParam(), 2)),
            golden[static_cast<int>(GetParam())])
      << arrangement_label(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Arrangements, EveryArrangement, testing::every_arrangement(),
                         testing::arrangement_name);

// The hexagonal lattice's lattice-continuing platen ghosts (loading.platen_ghosts = lattice,
// docs/engine.md §5.4): determinism across thread counts, bitwise resume, and their own golden
// hash of the small disc (the mirror's is the hexagonal golden above).
SimulationConfig with_lattice_ghosts(SimulationConfig c) {
  c.loading.platen_ghosts = PlatenGhosts::lattice;
  return c;
}

TEST(LatticePlatenGhosts, AreDeterministicResumableAndPinned) {
  const SimulationConfig disc =
      with_lattice_ghosts(small_loaded(Arrangement::hexagonal, SampleShape::disc));
  const std::string two_threads = hash_hex(hash_after_200_steps(disc, 2));
  EXPECT_EQ(hash_hex(hash_after_200_steps(disc, 1)), two_threads);
  EXPECT_NE(two_threads, hash_hex(disc_hash_after_200_steps(Arrangement::hexagonal, 2)));
  EXPECT_EQ(two_threads, "3f7c94506c624dce");
  const SimulationConfig block =
      with_lattice_ghosts(small_loaded(Arrangement::hexagonal, SampleShape::block));
  testing::Simulation straight(block);
  straight.run(200);
  EXPECT_EQ(hash_hex(testing::hash_after_resume(block, 100, 100)),
            hash_hex(state_hash(straight.state)));
}

// --- lattice.rotation_degrees: the arrangement rotated inside the fixed specimen -----------

SimulationConfig rotated(SimulationConfig c, double degrees) {
  c.lattice.rotation_degrees = degrees;
  return c;
}

struct RotatedCase {
  Arrangement arrangement;
  double degrees;
  double smoothing_length_ratio;
};

std::string rotated_case_name(const ::testing::TestParamInfo<RotatedCase>& info) {
  return std::string(arrangement_label(info.param.arrangement)) + "_" +
         std::to_string(static_cast<int>(info.param.degrees)) + "deg_h" +
         std::to_string(static_cast<int>(std::lround(10 * info.param.smoothing_length_ratio)));
}

class RotatedArrangement : public ::testing::TestWithParam<RotatedCase> {};

// The elastic 16 x 20 mm block of ElasticBlockSlopeIsYoungsModulus on the rotated
// arrangement: the straight rows at the faces (rotated_points_in_bands) keep the platen
// contact as stiff as on the unrotated lattice, slope within the same 5 % of E.
TEST_P(RotatedArrangement, ElasticBlockSlopeIsYoungsModulus) {
  const RotatedCase rc = GetParam();
  EXPECT_NEAR(elastic_block_slope_ratio(
                  rotated(small_loaded(rc.arrangement, SampleShape::block), rc.degrees),
                  rc.smoothing_length_ratio),
              1.0, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Angles, RotatedArrangement,
                         ::testing::Values(RotatedCase{Arrangement::square, 30, 1.0},
                                           RotatedCase{Arrangement::square, 30, 1.3},
                                           RotatedCase{Arrangement::square, 45, 1.3},
                                           RotatedCase{Arrangement::square, 15, 1.3},
                                           RotatedCase{Arrangement::hexagonal, 30, 1.3},
                                           RotatedCase{Arrangement::blue_noise, 30, 1.3}),
                         rotated_case_name);

TEST(RotatedArrangement, StateHashIsIndependentOfTheThreadCount) {
  const SimulationConfig c = rotated(small_loaded(Arrangement::square, SampleShape::block), 30);
  EXPECT_EQ(hash_hex(hash_after_200_steps(c, 1)), hash_hex(hash_after_200_steps(c, 2)));
}

// Golden state hashes of the 200-step disc on the square and hexagonal arrangements rotated by
// 30 degrees (the rotation's own pin; the unrotated goldens above are unchanged by it).
TEST(RotatedArrangement, GoldenStateHashOfTheSmallDisc) {
  EXPECT_EQ(hash_hex(hash_after_200_steps(
                rotated(small_loaded(Arrangement::square, SampleShape::disc), 30), 2)),
            "fa2846f4bc28852d");
  EXPECT_EQ(hash_hex(hash_after_200_steps(
                rotated(small_loaded(Arrangement::hexagonal, SampleShape::disc), 30), 2)),
            "d841232c4946f872");
}

}  // namespace
}  // namespace rockfrac
