// Acceptance 9 (issue 2): the state hash after 200 steps is identical for 1 and 2 OpenMP
// threads and between two runs; a checkpoint round trip restores the state bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <sstream>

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
