// Acceptance 9 (issue 2): the state hash after 200 steps is identical for 1 and 2 OpenMP
// threads and between two runs; a checkpoint round trip restores the state bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <iterator>
#include <sstream>
#include <string>

#include "engine/hash.h"
#include "engine/stages.h"
#include "tests/engine/engine_fixtures.h"

namespace rockfrac {
namespace {

std::uint64_t hash_after_200_steps(int threads) {
  omp_set_num_threads(threads);
  SimulationConfig c =
      testing::homogeneous_config(SampleShape::disc, LoadingTest::brazilian);
  c.loading.strain_rate = 200.0;  // fast platens: the 200 steps see real loading
  testing::Simulation sim(c);
  sim.run(200);
  return state_hash(sim.state);
}

TEST(Determinism, StateHashIsIndependentOfThreadCountAndRun) {
  const int default_threads = omp_get_max_threads();
  const std::uint64_t one = hash_after_200_steps(1);
  const std::uint64_t two = hash_after_200_steps(2);
  const std::uint64_t again = hash_after_200_steps(2);
  omp_set_num_threads(default_threads);
  EXPECT_EQ(hash_hex(one), hash_hex(two));
  EXPECT_EQ(hash_hex(two), hash_hex(again));
}

using testing::kPairOptions;
using testing::PairOptions;

SimulationConfig loaded_disc(const PairOptions& o) {
  SimulationConfig c = testing::homogeneous_config(SampleShape::disc, LoadingTest::brazilian);
  c.loading.strain_rate = 200.0;  // fast platens: the 200 steps see real loading
  o.apply(c);
  return c;
}

// The pair loops' two instruction-set variants (stages.h, PairLoopIsa: SSE2 and AVX2) give the
// same bits, for every option of the pair sums, over 200 loaded steps.
TEST(Determinism, PairLoopsGiveTheSameBitsOnEveryInstructionSet) {
  using stages::PairLoopIsa;
  const PairLoopIsa chosen = stages::pair_loop_isa();
  if (stages::set_pair_loop_isa(PairLoopIsa::avx2) != PairLoopIsa::avx2)
    GTEST_SKIP() << "this CPU has no AVX2: only the baseline variant runs here";
  for (const PairOptions& o : kPairOptions) {
    std::string hashes[2];
    for (const PairLoopIsa isa : {PairLoopIsa::baseline, PairLoopIsa::avx2}) {
      ASSERT_EQ(stages::set_pair_loop_isa(isa), isa);
      testing::Simulation sim(loaded_disc(o));
      sim.run(200);
      hashes[static_cast<int>(isa)] = hash_hex(state_hash(sim.state));
    }
    EXPECT_EQ(hashes[0], hashes[1]) << o.label;
  }
  stages::set_pair_loop_isa(chosen);
}

// Every option: 1 and 2 threads give the same state, and a checkpoint taken after 50 steps
// resumes bit for bit; the options change the result (their hashes differ from none's). On
// the 1 mm lattice (1963 particles), to keep the unit suite short.
SimulationConfig coarse_loaded_disc(const PairOptions& o) {
  SimulationConfig c = loaded_disc(o);
  c.lattice.spacing = 1e-3;
  return c;
}

TEST(Determinism, EveryPairOptionIsThreadIndependentAndResumesBitForBit) {
  const int default_threads = omp_get_max_threads();
  std::string plain;
  for (const PairOptions& o : kPairOptions) {
    std::string hashes[2];
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      testing::Simulation sim(coarse_loaded_disc(o));
      sim.run(100);
      hashes[threads - 1] = hash_hex(state_hash(sim.state));
    }
    omp_set_num_threads(default_threads);
    EXPECT_EQ(hashes[0], hashes[1]) << o.label;
    EXPECT_EQ(hash_hex(testing::hash_after_resume(coarse_loaded_disc(o), 50, 50)), hashes[0])
        << o.label;
    if (o.correction == KernelCorrection::none && o.artificial_stress == 0.0)
      plain = hashes[0];
    else
      EXPECT_NE(hashes[0], plain) << o.label;
  }
}

// Golden state hashes (Box2D style) of every pair option after 200 loaded steps on the 1 mm
// disc, at the fixture's h = dx and at the default discretisation (h = 1.21 dx, 20 neighbours,
// so that the four-pairs-at-a-time loops meet full groups and tails). Pinned 2026-12-25 with the
// pair-by-pair bonet_lok loops, before bonet_lok got the four-pairs-at-a-time loops, which must
// give the same bits. A change here is a change of results: make it a decision and say why.
TEST(Determinism, GoldenStateHashOfEveryPairOption) {
  const char* golden[2][std::size(kPairOptions)] = {
      // h = dx: none, randles_libersky, bonet_lok, artificial stress, bonet_lok with it
      {"424119a84df63a49", "643996037c3a5345", "f17d7684db90b371", "48c12fe66dea7f58",
       "f1d5ae4b5a25f872"},
      // the default discretisation, the same options
      {"0cf197d944753c27", "9fffcef797862716", "df4acb8f146b01af", "015e9f011e9171af",
       "f970b602a6f22534"}};
  for (int with_default = 0; with_default < 2; ++with_default)
    for (std::size_t k = 0; k < std::size(kPairOptions); ++k) {
      SimulationConfig c = coarse_loaded_disc(kPairOptions[k]);
      if (with_default == 1) {
        testing::kDefaultDiscretisation.apply(c);
        kPairOptions[k].apply(c);  // the option on the default's h and C
      }
      testing::Simulation sim(c);
      sim.run(200);
      EXPECT_EQ(hash_hex(state_hash(sim.state)), golden[with_default][k])
          << kPairOptions[k].label << (with_default == 1 ? ", default discretisation" : "");
    }
}

TEST(Determinism, CheckpointRoundTripThenResumeMatchesUninterruptedRun) {
  SimulationConfig c =
      testing::homogeneous_config(SampleShape::disc, LoadingTest::brazilian);
  c.loading.strain_rate = 200.0;
  testing::Simulation straight(c);
  straight.run(100);

  testing::Simulation interrupted(c);
  interrupted.run(50);
  std::stringstream file;
  write_state(file, interrupted.state);
  State restored = read_state(file);
  EXPECT_EQ(state_hash(restored), state_hash(interrupted.state));
  Scratch fresh = make_scratch(interrupted.model);  // scratch is recomputable from State
  for (int k = 0; k < 50; ++k) step(interrupted.model, restored, fresh);
  EXPECT_EQ(hash_hex(state_hash(restored)), hash_hex(state_hash(straight.state)));
}

TEST(Determinism, StateDoesNotDependOnTheVerletSkin) {
  // Neighbour rows are canonical (neighbours.h): rebuilding the candidates every step (skin 0)
  // or rarely (skins 0.2 h, 0.5 h) gives bitwise the same state.
  SimulationConfig c =
      testing::homogeneous_config(SampleShape::disc, LoadingTest::brazilian);
  c.loading.strain_rate = 200.0;
  c.lattice.spacing = 1e-3;
  std::uint64_t hashes[3];
  long rebuilds[3];
  const double skins[3] = {0.0, 0.2, 0.5};
  for (int k = 0; k < 3; ++k) {
    const Model m = build_model(c, build_specimen(c));
    State s = initial_state(m);
    Scratch w = make_scratch(m, skins[k]);
    for (int n = 0; n < 600; ++n) step(m, s, w);
    hashes[k] = state_hash(s);
    rebuilds[k] = w.candidates.rebuilds;
  }
  EXPECT_EQ(hash_hex(hashes[0]), hash_hex(hashes[1]));
  EXPECT_EQ(hash_hex(hashes[0]), hash_hex(hashes[2]));
  EXPECT_EQ(rebuilds[0], 600);
  EXPECT_LT(rebuilds[1], 60);  // the point of the skin
}

// utss_tensile_damage (docs/materials.md §7): the same bits on 1 and 2 threads and after a
// checkpoint round trip of its channel fields, on a disc loaded hard enough to crack.
TEST(Determinism, TensileChannelIsIndependentOfThreadCountAndCheckpoints) {
  SimulationConfig c = testing::homogeneous_config(SampleShape::disc, LoadingTest::brazilian);
  c.loading.strain_rate = 200.0;
  c.lattice.spacing = 1e-3;
  c.solver.material = "utss_tensile_damage";
  const int default_threads = omp_get_max_threads();
  std::uint64_t hashes[2];
  for (int threads = 1; threads <= 2; ++threads) {
    omp_set_num_threads(threads);
    testing::Simulation sim(c);
    sim.run(1000);
    hashes[threads - 1] = state_hash(sim.state);
    if (threads == 1) continue;
    EXPECT_GT(*std::max_element(sim.state.tensile_damage.begin(), sim.state.tensile_damage.end()),
              0.0) << "the test should load the disc until the tensile channel acts";
    std::stringstream file;
    write_state(file, sim.state);
    EXPECT_EQ(hash_hex(state_hash(read_state(file))), hash_hex(hashes[1]));
  }
  omp_set_num_threads(default_threads);
  EXPECT_EQ(hash_hex(hashes[0]), hash_hex(hashes[1]));
}

// The tensile channel's fields enter the hash only where they are non-zero, so the older
// models hash as before the fields existed (the default run's e9e7ed21fa6cc4a2).
TEST(Determinism, TensileChannelFieldsEnterTheHashOnlyWhenNonZero) {
  State s;
  s.resize(4);
  s.rho.assign(4, 2600.0);
  std::uint64_t expected;
  {
    Fnv1a h;  // the hash without the channel's fields
    h.add(s.time);
    h.add(s.step);
    h.add(s.platen_y);
    for (const auto& f : state_fields())
      if (!f.hashed_only_when_nonzero)
        h.add_bytes((s.*f.member).data(), s.size() * sizeof(double));
    expected = h.value();
  }
  EXPECT_EQ(hash_hex(state_hash(s)), hash_hex(expected));
  int marked = 0;
  for (const auto& f : state_fields()) marked += f.hashed_only_when_nonzero;
  EXPECT_EQ(marked, 4);
  s.tensile_damage[2] = 0.25;
  EXPECT_NE(hash_hex(state_hash(s)), hash_hex(expected));
}

TEST(Determinism, CorruptCheckpointIsRejectedWithAMessage) {
  std::stringstream junk("definitely not a checkpoint");
  EXPECT_THROW(
      {
        try {
          read_state(junk);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("bad magic"), std::string::npos);
          throw;
        }
      },
      std::runtime_error);
}

}  // namespace
}  // namespace rockfrac
