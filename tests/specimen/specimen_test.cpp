// The assembled specimen: particle counts of N1 and its cuts, inheritance, the homogeneous
// path, reproducibility (docs/specimen.md §1, §7, §6).
#include <gtest/gtest.h>

#include "engine/specimen/random.h"
#include "engine/state.h"
#include "tests/specimen/specimen_fixture.h"

namespace rockfrac {
namespace {

// [P] 31250 particles in N1, 12281 in the disc, 9375 in the block (exact counts).
TEST(Specimen, ParticleCountsOfN1TheDiscAndTheBlock) {
  const testing::DefaultSamples s;
  EXPECT_EQ(s.n1.size(), 31250u);
  EXPECT_EQ(s.disc.size(), 12281u);
  EXPECT_EQ(s.block.size(), 9375u);
  EXPECT_EQ(build_specimen(s.config).size(), 12281u);  // config.sample defaults to the disc
}

// [P] "Model parameters follow those of their parent specimen N1": every cut particle carries
// the N1 particle's mineral, grain and Weibull samples, bit for bit.
TEST(Specimen, CutSamplesInheritTheirN1Particles) {
  const testing::DefaultSamples s;
  for (const Specimen* cut : {&s.disc, &s.block}) {
    EXPECT_EQ(cut->polycrystal, s.n1.polycrystal);
    for (std::size_t i = 0; i < cut->size(); ++i) {
      const int k = cut->lattice_index[i];
      ASSERT_EQ(cut->x[i], s.n1.x[k]);
      ASSERT_EQ(cut->y[i], s.n1.y[k]);
      ASSERT_EQ(cut->mineral[i], s.n1.mineral[k]);
      ASSERT_EQ(cut->grain[i], s.n1.grain[k]);
      ASSERT_EQ(cut->strength_scale[i], s.n1.strength_scale[k]);
    }
  }
}

TEST(Specimen, ParticleMineralIsItsGrainsMineral) {
  const testing::DefaultSamples s;
  int counted = 0;
  for (std::size_t i = 0; i < s.n1.size(); ++i)
    ASSERT_EQ(s.n1.mineral[i], s.n1.polycrystal->grains[s.n1.grain[i]].mineral) << i;
  for (const Grain& g : s.n1.polycrystal->grains) counted += g.particle_count;
  EXPECT_EQ(counted, 31250);
}

// Acceptance 6: the same seed gives a bit-identical specimen, another seed a different one.
TEST(Specimen, SameSeedSameHashOtherSeedOtherHash) {
  SimulationConfig config;
  const std::uint64_t first = specimen_hash(build_n1_specimen(config));
  const std::uint64_t again = specimen_hash(build_n1_specimen(config));
  std::printf("N1 hash for seed %llu: %s\n", static_cast<unsigned long long>(config.polycrystal.seed),
              hash_hex(first).c_str());
  EXPECT_EQ(first, again);
  config.polycrystal.seed += 1;
  EXPECT_NE(specimen_hash(build_n1_specimen(config)), first);
}

// The hash sees a one-ulp change of a single Weibull sample.
TEST(Specimen, HashSeesASingleValue) {
  const testing::DefaultSamples s;
  Specimen changed = s.n1;
  changed.strength_scale[12345] = std::nextafter(changed.strength_scale[12345], 2.0);
  EXPECT_NE(specimen_hash(changed), specimen_hash(s.n1));
}

// Independent streams: the Weibull convention changes only the scales, never the grains or
// the minerals; a different stream seed gives different numbers.
TEST(Specimen, StagesDrawFromIndependentStreams) {
  const testing::DefaultSamples s;
  SimulationConfig config;
  config.polycrystal.weibull = WeibullConvention::scale_equals_mean;
  const Specimen other = build_n1_specimen(config);
  EXPECT_EQ(other.mineral, s.n1.mineral);
  EXPECT_EQ(other.grain, s.n1.grain);
  EXPECT_NE(other.strength_scale, s.n1.strength_scale);
  EXPECT_NE(stream_seed(1, RandomStream::minerals), stream_seed(1, RandomStream::strength));
  EXPECT_NE(stream_seed(1, RandomStream::minerals), stream_seed(2, RandomStream::minerals));
}

TEST(Specimen, RecordsHowItWasGenerated) {
  const testing::DefaultSamples s;
  const Polycrystal& p = *s.n1.polycrystal;
  EXPECT_EQ(p.rng_seed, s.config.polycrystal.seed);
  EXPECT_EQ(p.rng_name, "std::mt19937_64");
  EXPECT_EQ(p.rng_streams, kRandomStreamsDescription);
  EXPECT_GT(p.seed_trials, static_cast<std::int64_t>(p.grains.size()));
  EXPECT_GE(p.classification_draws, 1);
}

TEST(Specimen, HomogeneousPathHasOneMineralAndNoScatter) {
  SimulationConfig config;
  config.polycrystal.enabled = false;
  config.polycrystal.homogeneous_mineral = 1;
  const Specimen n1 = build_n1_specimen(config);
  ASSERT_EQ(n1.size(), 31250u);
  EXPECT_EQ(n1.polycrystal, nullptr);
  for (std::size_t i = 0; i < n1.size(); ++i) {
    ASSERT_EQ(n1.mineral[i], 1);
    ASSERT_EQ(n1.grain[i], -1);
    ASSERT_EQ(n1.strength_scale[i], 1.0);
    ASSERT_EQ(n1.modulus_scale[i], 1.0);
  }
  config.sample = testing::sample_of(SampleShape::block);
  EXPECT_EQ(build_specimen(config).size(), 9375u);
  config.polycrystal.homogeneous_mineral = 3;
  EXPECT_THROW(build_n1_specimen(config), std::invalid_argument);
}

// Bad parameters fail before any work, naming the parameter.
TEST(Specimen, ValidationNamesTheParameter) {
  SimulationConfig config;
  config.polycrystal.target_fractions = {0.5, 0.3, 0.1};
  try {
    validate_polycrystal(config.polycrystal, config.minerals);
    FAIL() << "fractions summing to 0.9 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("polycrystal.target_fractions"), std::string::npos);
  }
  config = SimulationConfig{};
  config.polycrystal.min_seed_distance = 6e-3;
  EXPECT_THROW(build_n1_specimen(config), std::invalid_argument);
}

}  // namespace
}  // namespace rockfrac
