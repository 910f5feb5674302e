// run_processes (app/sys/process.h): results per command in list order, a program that cannot
// start, the parallel bound, and a stop that kills every running child.
#include "app/sys/process.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> shell(const std::string& script) { return {"sh", "-c", script}; }

TEST(RunProcesses, GivesEachCommandsExitCodeInListOrder) {
  std::vector<std::string> errors;
  const std::vector<int> codes = run_processes(
      {shell("exit 0"), shell("exit 3"), {"rockfrac-no-such-program"}, shell("exit 7")}, "", 2,
      errors);
  ASSERT_EQ(codes.size(), 4u);
  EXPECT_EQ(codes[0], 0);
  EXPECT_EQ(codes[1], 3);
  EXPECT_EQ(codes[2], -1);
  EXPECT_NE(errors[2].find("cannot start rockfrac-no-such-program"), std::string::npos)
      << errors[2];
  EXPECT_EQ(codes[3], 7);
  EXPECT_TRUE(errors[0].empty() && errors[1].empty() && errors[3].empty());
}

// One at a time: the second command starts only after the first has ended, so it sees the
// file the first wrote last.
TEST(RunProcesses, OneAtATimeRunsThemInOrder) {
  const fs::path folder = fs::temp_directory_path() / ("rockfrac-run-processes-" +
                                                      std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  const std::string marker = (folder / "first-done").string();
  std::vector<std::string> errors;
  const std::vector<int> codes = run_processes(
      {shell("sleep 0.2; touch " + marker), shell("test -e " + marker)}, "", 1, errors);
  EXPECT_EQ(codes, (std::vector<int>{0, 0}));
  fs::remove_all(folder);
}

// A stop kills the running children (and reaps them) and starts no further one.
TEST(RunProcesses, StopKillsEveryRunningChild) {
  int asked = 0;
  std::vector<std::string> errors;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<int> codes = run_processes(
      {shell("sleep 30"), shell("sleep 30"), shell("exit 0")}, "", 2, errors,
      [&] { return ++asked > 5; });  // after about 100 ms
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(codes, (std::vector<int>{process_stopped, process_stopped, process_stopped}));
  EXPECT_LT(seconds, 20.0) << "the children were waited for instead of killed";
}

}  // namespace
}  // namespace rockfrac::app
