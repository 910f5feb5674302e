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

// Every replaceable non-aligned form is replaced, so that each allocation is
// counted and each one is freed by its matching form (std::stable_sort uses the
// nothrow form; AddressSanitizer reports a mismatch if only some are replaced).
namespace {
void* counted_malloc(std::size_t size) noexcept {
  ++allocations;
  return std::malloc(size ? size : 1);
}
void* counted_or_throw(std::size_t size) {
  if (void* p = counted_malloc(size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return counted_or_throw(size); }
void* operator new[](std::size_t size) { return counted_or_throw(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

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

// The damage materials too, past the onset of damage (the tensile channel of
// utss_tensile_damage cracks the disc within these steps at 1 mm), at the paper's h = dx and at
// the default discretisation (whose rows are kept whole while the travel is small).
TEST(StepAllocations, DamageMaterialsAllocateNothing) {
  for (const bool default_discretisation : {false, true})
    for (const char* material : {"utss_damage", "utss_tensile_damage"}) {
      SimulationConfig c = testing::homogeneous_config(SampleShape::disc, LoadingTest::brazilian);
      if (default_discretisation) testing::kDefaultDiscretisation.apply(c);
      c.loading.strain_rate = 200.0;
      c.lattice.spacing = 1e-3;
      c.solver.material = material;
      testing::Simulation sim(c);
      sim.run(1);
      const long before = allocations.load();
      sim.run(1000);
      EXPECT_EQ(allocations.load() - before, 0)
          << material << (default_discretisation ? ", default discretisation" : "");
    }
}

// The same with each pair-sum option of docs/discretisation.md on (their per-particle tensors
// live in Scratch, sized by make_scratch), 200 steps each.
TEST(StepAllocations, EveryPairOptionAllocatesNothing) {
  for (const testing::PairOptions& o : testing::kPairOptions) {
    SimulationConfig c = testing::homogeneous_config(SampleShape::disc, LoadingTest::brazilian);
    c.loading.strain_rate = 200.0;
    o.apply(c);
    testing::Simulation sim(c);
    sim.run(1);
    const long before = allocations.load();
    sim.run(200);
    EXPECT_EQ(allocations.load() - before, 0) << o.label;
  }
}

}  // namespace
}  // namespace rockfrac
