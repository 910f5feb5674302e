// The MPI sweep (app/study/sweep_mpi.h; issue 15, acceptance 2): a small sweep run serially
// and under `mpirun -np 2` gives the same state hash in every run; a rank killed midway, the
// same command again, and the hashes are the same once more. Registered only when CMake found
// MPI (tests/app/CMakeLists.txt); the executable and the launcher are children of the test.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/sys/process.h"
#include "tests/app/support/run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// Three runs of the fast disc (scenarios/fast/), a few seconds each.
std::string small_sweep() {
  return "schema_version = 1\n[sweep]\nbase = \"" +
         (test::source_dir() / "scenarios/fast/brazilian_fast.toml").string() +
         "\"\nrun_name = \"disc_{loading.strain_rate}\"\n[set]\noutput.fields = [\"damage\"]\n"
         "output.animation = false\nstop.nominal_strain = 3e-3\n[vary]\n"
         "loading.strain_rate = [\"5 /s\", \"10 /s\", \"20 /s\"]\n";
}

// run name -> state_hash of every complete run below dir.
std::map<std::string, std::string> state_hashes(const fs::path& dir) {
  std::map<std::string, std::string> hashes;
  for (const auto& e : fs::directory_iterator(dir)) {
    const fs::path summary = e.path() / "summary.json";
    if (!fs::exists(summary)) continue;
    const nlohmann::json j = nlohmann::json::parse(test::read_text(summary));
    if (j.value("status", "") == "complete") hashes[e.path().filename().string()] = j["state_hash"];
  }
  return hashes;
}

std::vector<std::string> mpirun(const fs::path& sweep, const fs::path& out) {
  return {ROCKFRAC_MPIEXEC, "--oversubscribe", "-np", "2", ROCKFRAC_EXECUTABLE, "sweep",
          sweep.string(), "--out", out.string()};
}

// The children of `parent` (from /proc/*/stat).
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> found;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string text((std::istreambuf_iterator<char>(stat)), {});
    const std::size_t close = text.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(text.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent) found.push_back(std::stoi(name));
  }
  return found;
}

// The rank of an MPI process (OMPI_COMM_WORLD_RANK of its environment), -1 if none.
int rank_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/environ");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string key = std::string("OMPI_COMM_WORLD_RANK=");
  const std::size_t at = text.find(key);
  return at == std::string::npos ? -1 : std::atoi(text.c_str() + at + key.size());
}

class SweepMpi : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);  // mpirun refuses root without them
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    serial_dir_ = fs::temp_directory_path() / ("rockfrac_sweep_mpi_serial_" + std::to_string(getpid()));
    fs::remove_all(serial_dir_);
    fs::create_directories(serial_dir_);
    std::ofstream(serial_dir_ / "small.toml") << small_sweep();
    const test::ExeResult r = test::run_executable(
        {"sweep", (serial_dir_ / "small.toml").string(), "--out", (serial_dir_ / "out").string()},
        serial_dir_);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    serial_ = state_hashes(serial_dir_ / "out");
  }
  static void TearDownTestSuite() { fs::remove_all(serial_dir_); }

  // Runs argv with its output in dir/name.log; the exit code.
  static int run(const std::vector<std::string>& argv, const fs::path& log) {
    std::string error;
    const pid_t pid = start_process(argv, log, false, error);
    EXPECT_GT(pid, 0) << error;
    return pid > 0 ? wait_process(pid) : -1;
  }

  static inline fs::path serial_dir_;
  static inline std::map<std::string, std::string> serial_;
};

TEST_F(SweepMpi, TwoRanksGiveTheSerialStateHashes) {
  ASSERT_EQ(serial_.size(), 3u);
  test::ScratchDir dir;
  const fs::path sweep = dir.write("small.toml", small_sweep());
  ASSERT_EQ(run(mpirun(sweep, dir.path() / "out"), dir.path() / "mpi.log"), 0)
      << test::read_text(dir.path() / "mpi.log");
  EXPECT_EQ(state_hashes(dir.path() / "out"), serial_);
  const std::string log = test::read_text(dir.path() / "mpi.log");
  EXPECT_NE(log.find("2 MPI ranks"), std::string::npos) << log;
  EXPECT_NE(log.find("(rank 1,"), std::string::npos) << "rank 1 ran nothing:\n" << log;
  EXPECT_NE(log.find("(rank 0,"), std::string::npos) << "rank 0 ran nothing:\n" << log;
}

TEST_F(SweepMpi, ARankKilledMidwayAndTheSweepAgainGiveTheSameHashes) {
  ASSERT_EQ(serial_.size(), 3u);
  test::ScratchDir dir;
  const fs::path sweep = dir.write("small.toml", small_sweep());
  const fs::path out = dir.path() / "out";
  std::string error;
  const pid_t launcher = start_process(mpirun(sweep, out), dir.path() / "killed.log", false, error);
  ASSERT_GT(launcher, 0) << error;
  // Rank 1 once its run has computed for a while: SIGKILL, no chance to clean up.
  pid_t rank1 = -1, run1 = -1;
  for (auto waited = 0ms; waited < 120s && run1 < 0; waited += 50ms) {
    std::this_thread::sleep_for(50ms);
    for (pid_t p : children_of(launcher))
      if (rank_of(p) == 1) rank1 = p;
    if (rank1 > 0 && !children_of(rank1).empty()) run1 = children_of(rank1).front();
  }
  ASSERT_GT(run1, 0) << "rank 1 never started a run: " << test::read_text(dir.path() / "killed.log");
  std::this_thread::sleep_for(1000ms);
  ASSERT_EQ(kill(rank1, SIGKILL), 0);
  EXPECT_NE(wait_process(launcher), 0);
  // The killed rank's run had SIGTERM from the kernel (PR_SET_PDEATHSIG) and stops on its own.
  for (auto waited = 0ms; waited < 30s && kill(run1, 0) == 0; waited += 100ms)
    std::this_thread::sleep_for(100ms);
  EXPECT_NE(kill(run1, 0), 0) << "the killed rank's run goes on as an orphan";
  EXPECT_LT(state_hashes(out).size(), 3u) << "the kill came after the sweep had finished";

  ASSERT_EQ(run(mpirun(sweep, out), dir.path() / "again.log"), 0)
      << test::read_text(dir.path() / "again.log");
  EXPECT_EQ(state_hashes(out), serial_) << test::read_text(dir.path() / "again.log");
}

}  // namespace
}  // namespace rockfrac::app
