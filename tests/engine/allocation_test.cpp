// Issue 2: nothing is allocated inside step(). This executable replaces the global
// operator new with a counting one; the count is compared across many loaded steps.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/engine/engine_fixtures.h"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace rockfrac {
namespace {

TEST(StepAllocations, LoadedDiscStepsAllocateNothing) {
  SimulationConfig c = testing::homogeneous_config(SampleShape::disc, LoadingTest::brazilian);
  c.loading.strain_rate = 200.0;
  testing::Simulation sim(c);
  sim.run(1);  // the first parallel region starts the OpenMP thread pool (runtime, not ours)
  const long before = allocations.load();
  sim.run(500);
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_EQ(sim.scratch.neighbours.regrowths, 0);
}

}  // namespace
}  // namespace rockfrac
