// run_processes (app/sys/process.h): results per command in list order, a program that cannot
// start, the parallel bound, and a stop that kills every running child; start_piped_process
// and wait_processes (the encoders of the animation stream).
#include "app/sys/process.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "render/file_target.h"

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

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// start_piped_process: the bytes written to the pipe are the child's stdin, the child runs at
// the nice value given, and it ends with the end of its input.
TEST(PipedProcess, FeedsStdinAtTheNiceValueGivenAndEndsWithItsInput) {
  const fs::path folder = fs::temp_directory_path() / ("rockfrac-piped-" +
                                                      std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path got = folder / "got", niceness = folder / "nice";
  std::string error;
  const PipedProcess child = start_piped_process(
      shell("nice > " + niceness.string() + "; cat > " + got.string()), "", 19, error);
  ASSERT_GT(child.pid, 0) << error;
  ASSERT_GE(child.input, 0);
  EXPECT_TRUE(write_all(child.input, "frame one|"));
  EXPECT_TRUE(write_all(child.input, "frame two"));
  ::close(child.input);
  EXPECT_EQ(wait_processes({child.pid}), (std::vector<int>{0}));
  EXPECT_EQ(read_text(got), "frame one|frame two");
  EXPECT_EQ(read_text(niceness), "19\n");
  fs::remove_all(folder);
}

TEST(PipedProcess, AProgramNotInPathStartsNothing) {
  std::string error;
  EXPECT_EQ(start_piped_process({"rockfrac-no-such-program"}, "", 19, error).pid, -1);
  EXPECT_NE(error.find("cannot start rockfrac-no-such-program"), std::string::npos) << error;
  EXPECT_EQ(start_piped_process({""}, "", 19, error).pid, -1);
}

// A stop kills the children still running (their process groups) and reaps them; one that
// ended before keeps its exit code.
TEST(WaitProcesses, StopKillsTheChildrenStillRunning) {
  std::string error;
  const PipedProcess quick = start_piped_process(shell("exit 4"), "", 0, error);
  const PipedProcess slow = start_piped_process(shell("sleep 30"), "", 0, error);
  ASSERT_GT(quick.pid, 0);
  ASSERT_GT(slow.pid, 0);
  int asked = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<int> codes =
      wait_processes({quick.pid, slow.pid}, [&] { return ++asked > 10; });  // about 200 ms
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(codes, (std::vector<int>{4, process_stopped}));
  EXPECT_LT(seconds, 20.0);
  ::close(quick.input);
  ::close(slow.input);
}

}  // namespace
}  // namespace rockfrac::app
