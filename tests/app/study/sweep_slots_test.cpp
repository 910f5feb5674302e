// The scheduling pieces of the sweep runner (app/study/sweep_slots.h): the cost estimate and
// the longest-first order, the threads per run, and the folder lock of app/sys/process.h.
#include "app/study/sweep_slots.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/sys/process.h"
#include "tests/app/support/test_support.h"

namespace rockfrac::app {
namespace {

PlannedRun planned(double rate, double spacing, double cost_seed = 0) {
  PlannedRun p;
  p.config.simulation.loading.strain_rate = rate;
  p.config.simulation.lattice.spacing = spacing;
  p.cost = run_cost(p.config) + cost_seed;
  return p;
}

TEST(SweepSlots, SlowerAndFinerRunsCostMore) {
  const double base = planned(10, 0.4e-3).cost;
  EXPECT_GT(base, 0);
  EXPECT_NEAR(planned(1, 0.4e-3).cost / base, 10.0, 1e-9);  // ten times the simulated time
  // half the spacing: four times the particles (about), twice the steps
  EXPECT_NEAR(planned(10, 0.2e-3).cost / base, 8.0, 0.2);
  ScenarioConfig capped = planned(1, 0.4e-3).config;
  capped.stop.max_steps = 10;
  EXPECT_LT(run_cost(capped), base);
}

TEST(SweepSlots, LongestFirstSkipsTheDoneAndKeepsThePlanOrderOfTies) {
  std::vector<PlannedRun> runs = {planned(50, 0.4e-3), planned(1, 0.4e-3), planned(10, 0.4e-3),
                                  planned(1, 0.4e-3), planned(0.1, 0.4e-3)};
  runs[4].exit_code = 0;  // complete already
  EXPECT_EQ(longest_first(runs), (std::vector<std::size_t>{1, 3, 2, 0}));
}

TEST(SweepSlots, ThreadsPerRunShareTheCores) {
  cpu_set_t set;
  ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  const int cores = CPU_COUNT(&set);
  EXPECT_EQ(threads_per_run(1, 1), 0);  // alone: the run's own setting
  EXPECT_EQ(threads_per_run(2, 1), std::max(1, cores / 2));
  EXPECT_EQ(threads_per_run(cores * 4, 1), 1);
  EXPECT_GE(threads_per_run(1, 2), 1);
}

TEST(SweepSlots, AFolderLockWaitsForTheChildThatHoldsIt) {
  test::ScratchDir dir;
  FolderLock lock(dir.path());
  std::string error;
  // A child inherits the lock and holds it for 0.3 s after this process lets go of it.
  const pid_t child = start_supervised_process({"/bin/sleep", "0.3"}, "", error);
  ASSERT_GT(child, 0) << error;
  lock.hand_over();
  bool waited = false;
  FolderLock again(dir.path(), &waited);
  EXPECT_TRUE(waited);
  EXPECT_EQ(wait_process(child), 0);
  again.hand_over();
  FolderLock free(dir.path(), &waited);
  EXPECT_FALSE(waited);
}

TEST(SweepSlots, ASupervisedChildThatCannotStartExitsWith127) {
  std::string error;
  const pid_t child = start_supervised_process({"/nonexistent/rockfrac"}, "", error);
  ASSERT_GT(child, 0);
  EXPECT_EQ(wait_process(child), 127);
}

}  // namespace
}  // namespace rockfrac::app
