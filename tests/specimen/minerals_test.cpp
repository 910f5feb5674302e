// Mineral classification of the grains to the 6:3:1 targets (docs/specimen.md §5).
#include <gtest/gtest.h>

#include <numeric>

#include "engine/specimen/minerals.h"
#include "engine/specimen/random.h"
#include "tests/specimen/specimen_fixture.h"

namespace rockfrac {
namespace {

void print_fractions(const char* label, const std::vector<double>& f) {
  std::printf("%-26s feldspar %.4f  quartz %.4f  biotite %.4f\n", label, f[0], f[1], f[2]);
}

// Acceptance 4: N1's fractions within 0.01 of 0.6 / 0.3 / 0.1 by the measure the draws met
// (particle count, the default), and reported for the other measure and the cut samples.
TEST(Minerals, N1FractionsMeetTheTargetsAndTheSamplesAreReported) {
  const testing::DefaultSamples s;
  const std::vector<double> targets = s.config.polycrystal.target_fractions;
  const std::vector<double> by_count = mineral_fractions(s.n1, 3);
  const std::vector<double> by_area = mineral_area_fractions(*s.n1.polycrystal, 3);
  print_fractions("N1 (particle count)", by_count);
  print_fractions("N1 (clipped cell area)", by_area);
  print_fractions("disc (particle count)", mineral_fractions(s.disc, 3));
  print_fractions("block (particle count)", mineral_fractions(s.block, 3));
  std::printf("classification draws: %d\n", s.n1.polycrystal->classification_draws);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(std::abs(by_count[k] - targets[k]), s.config.polycrystal.fraction_tolerance) << k;
    // Particle and area fractions differ only by the lattice discretisation of the grain
    // boundaries: a few 1e-3 for 0.4 mm particles in ~4 mm grains.
    EXPECT_NEAR(by_area[k], by_count[k], 0.01) << k;
  }
}

// With fraction_measure = polygon_area the draws meet the targets by clipped cell area. A
// tolerance of 0.003 (below the few-1e-3 count/area discrepancy) makes the measure matter.
TEST(Minerals, AreaMeasureMeetsTheTargetsByArea) {
  SimulationConfig config;
  config.polycrystal.fraction_measure = FractionMeasure::polygon_area;
  config.polycrystal.fraction_tolerance = 0.003;
  const Specimen n1 = build_n1_specimen(config);
  EXPECT_EQ(n1.polycrystal->fraction_measure, FractionMeasure::polygon_area);
  const std::vector<double> by_area = mineral_area_fractions(*n1.polycrystal, 3);
  print_fractions("N1 by area, tol 0.003", by_area);
  print_fractions("  its particle counts", mineral_fractions(n1, 3));
  std::printf("  draws: %d\n", n1.polycrystal->classification_draws);
  for (int k = 0; k < 3; ++k)
    EXPECT_LE(std::abs(by_area[k] - config.polycrystal.target_fractions[k]), 0.003) << k;
}

// The first draw maps u < 0.6 to feldspar, u < 0.9 to quartz, else biotite [P].
TEST(Minerals, OneUniformPerGrainMapsToTheCumulativeTargets) {
  PolycrystalConfig config;
  config.fraction_tolerance = 1.0;  // accept the first draw
  const std::vector<double> weights(500, 1.0);
  const MineralClassification c = classify_grains(weights, config, 3);
  ASSERT_EQ(c.draws, 1);
  UniformStream random(config.seed, RandomStream::minerals);
  for (std::size_t g = 0; g < weights.size(); ++g) {
    const double u = random.half_open();
    EXPECT_EQ(c.grain_mineral[g], u < 0.6 ? 0 : u < 0.9 ? 1 : 2) << g;
  }
}

TEST(Minerals, UnreachableToleranceEndsWithAClearError) {
  SimulationConfig config;
  // A 50 x 100 mm rectangle with l_min = 30 mm holds a handful of grains: their fractions come
  // in coarse steps that cannot all lie within 1e-6 of 0.6 / 0.3 / 0.1.
  config.polycrystal.min_seed_distance = 30e-3;
  config.polycrystal.max_seed_distance = 50e-3;
  config.polycrystal.fraction_tolerance = 1e-6;
  config.polycrystal.max_classification_draws = 500;
  try {
    build_n1_specimen(config);
    FAIL() << "an unreachable tolerance was met";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("polycrystal.fraction_tolerance"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("polycrystal.max_classification_draws = 500"),
              std::string::npos);
  }
}

TEST(Minerals, RejectsBadTargetsNamingTheParameter) {
  PolycrystalConfig config;
  const std::vector<double> weights(10, 1.0);
  config.target_fractions = {0.6, 0.3, 0.2};
  try {
    classify_grains(weights, config, 3);
    FAIL() << "fractions summing to 1.1 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("polycrystal.target_fractions sum to 1.1"),
              std::string::npos) << e.what();
  }
  config.target_fractions = {0.6, 0.4};
  EXPECT_THROW(classify_grains(weights, config, 3), std::invalid_argument);
  config.target_fractions = {0.6, 0.5, -0.1};
  EXPECT_THROW(classify_grains(weights, config, 3), std::invalid_argument);
  config = PolycrystalConfig{};
  config.fraction_tolerance = -0.01;
  EXPECT_THROW(classify_grains(weights, config, 3), std::invalid_argument);
  config = PolycrystalConfig{};
  config.max_classification_draws = 0;
  EXPECT_THROW(classify_grains(weights, config, 3), std::invalid_argument);
}

}  // namespace
}  // namespace rockfrac
