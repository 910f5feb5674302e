// Resources before allocation (issue 13, "Why"): seed generations that would never end,
// runs larger than this machine's memory and an out-of-memory failure each end with exit 2
// (refused by check) or 1 (a runtime failure) and a message naming the keys to change;
// SIGTERM stops a long seed generation with exit 130.
#include "app/sys/resources.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/cli/cli.h"
#include "app/config/memory_estimate.h"
#include "app/sys/process.h"
#include "engine/specimen/lattice.h"
#include "engine/specimen/seeds.h"
#include "tests/app/support/check_refusal.h"
#include "tests/app/support/test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::expect_check_refuses;
using test::ScratchDir;

std::string scenario_path(const std::string& name) {
  return (test::source_dir() / "scenarios" / name).string();
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SeedLimits, TinyMinSeedDistanceIsRefusedByCheckWithTheValueThatFits) {
  expect_check_refuses(
      {scenario_path("brazilian.toml"), "--set", "polycrystal.min_seed_distance=1e-6 mm"},
      {"--set polycrystal.min_seed_distance=1e-6 mm: error: polycrystal.min_seed_distance = "
       "1e-06 mm would put about 3.48e+15 seeds",
       "raise polycrystal.min_seed_distance to at least 0.187 mm"});
}

TEST(SeedLimits, HugeRejectionCountIsRefusedByCheck) {
  expect_check_refuses(
      {scenario_path("brazilian.toml"), "--set",
       "polycrystal.max_consecutive_rejections=1000000000"},
      {"polycrystal.max_consecutive_rejections = 1000000000: out of range", "value <= 10000000"});
  expect_check_refuses(
      {scenario_path("brazilian.toml"), "--set", "polycrystal.max_consecutive_rejections=1e9"},
      {"polycrystal.max_consecutive_rejections = 1e9: expected an integer"});
}

// A lower bound of the work before it starts: the last 1e7 trials, each against ~3940 seeds
// (l_max / l_min = 25), exceed the budget of 2e9 distance checks.
TEST(SeedLimits, FinalStretchBeyondTheBudgetIsRefusedByCheck) {
  expect_check_refuses({scenario_path("brazilian.toml"), "--set",
                        "polycrystal.min_seed_distance=0.2 mm", "--set",
                        "polycrystal.max_consecutive_rejections=10000000"},
                       {"--set polycrystal.min_seed_distance=0.2 mm: error: "
                        "polycrystal.max_consecutive_rejections = 10000000 trials of ~3.92e+03 "
                        "distance checks each",
                        "exceed the 2e+09 the seed generation makes"});
}

// The paper's default: 384 seeds, the estimate 0.697 A / l_min^2 says 387.
TEST(SeedLimits, SeedCountEstimateMatchesTheDefaultSpecimen) {
  const SimulationConfig config;
  const Rectangle box = lattice_rectangle(n1_lattice(config.lattice));
  const SeedPoints seeds = generate_seed_points(config.polycrystal, box);
  EXPECT_EQ(seeds.points.size(), 384u);
  EXPECT_NEAR(estimated_seed_count(config.polycrystal, box), 384.0, 0.02 * 384);
}

// The engine polls the monitor every 1024 trials and stops when it says so; the points it
// would have made are those of a generation without monitor.
TEST(SeedLimits, CancelStopsTheGenerationAtTheNextPoll) {
  const SimulationConfig config;
  const Rectangle box = lattice_rectangle(n1_lattice(config.lattice));
  int polls = 0;
  WorkMonitor monitor;
  monitor.cancelled = [&polls] { return ++polls == 3; };
  try {
    generate_seed_points(config.polycrystal, box, SeedSearch::grid, monitor);
    FAIL() << "not cancelled";
  } catch (const WorkCancelled& e) {
    EXPECT_NE(std::string(e.what()).find("seed generation interrupted ("), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("after 3.07e+03 trial points"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(polls, 3);
  WorkMonitor never;
  never.cancelled = [] { return false; };
  EXPECT_EQ(generate_seed_points(config.polycrystal, box, SeedSearch::grid, never).points,
            generate_seed_points(config.polycrystal, box).points);
}

// A long generation (l_min = 0.2 mm, l_max = 5 mm: ~87000 seeds, each trial compares itself
// with thousands) under `rockfrac run`, which blocks SIGINT/SIGTERM and polls them: SIGTERM
// after 2.5 s ends it with exit 130, after a progress line, within a second or two.
TEST(SeedLimits, SigtermStopsALongSeedGenerationWithExit130) {
  ScratchDir dir;
  const fs::path log = dir.path() / "log.txt";
  std::string error;
  const pid_t pid = start_process(
      {ROCKFRAC_EXECUTABLE, "run", scenario_path("brazilian.toml"), "--no-render", "--out",
       (dir.path() / "run").string(), "--set", "polycrystal.min_seed_distance=0.2 mm"},
      log, false, error);
  ASSERT_GT(pid, 0) << error;
  // Signal once the seeding has reported progress (not after a fixed time: on a loaded machine
  // the process may not have reached the seeding yet), at most 60 s from the start.
  const auto started = std::chrono::steady_clock::now();
  while (read_file(log).find("rockfrac run: seeds: ") == std::string::npos &&
         std::chrono::steady_clock::now() - started < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto sent = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  const int code = wait_process(pid);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  const std::string text = read_file(log);
  EXPECT_EQ(code, exit_interrupted) << text;
  EXPECT_LT(seconds, 5.0);
  EXPECT_NE(text.find("rockfrac run: seeds: "), std::string::npos) << text;
  EXPECT_NE(text.find("rockfrac run: seed generation interrupted ("), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir.path() / "run" / "checkpoint.bin"));
}

TEST(MemoryLimits, MemAvailableIsReadFromMeminfo) {
  ScratchDir dir;
  const fs::path file = dir.write("meminfo",
                                  "MemTotal:       24000000 kB\n"
                                  "MemFree:        20000000 kB\n"
                                  "MemAvailable:   22000000 kB\n");
  EXPECT_EQ(available_memory_bytes(file), 22000000.0 * 1024.0);
  EXPECT_EQ(available_memory_bytes(dir.write("empty", "")), std::nullopt);
  EXPECT_EQ(available_memory_bytes(dir.path() / "missing"), std::nullopt);
}

// The case, on the paper's discretisation: dx = 0.01 mm gives 19.6 M disc particles
// and ~40 GB, refused on a 24 GB machine with the keys that set the size; the paper's job and
// the default job (h = 1.21 dx: more neighbours per particle) fit.
TEST(MemoryLimits, FineLatticeIsRefusedNamingTheKeysAndTheEstimate) {
  const LoadedScenario fine = load_scenario(
      scenario_path("paper/brazilian_paper.toml"),
      {parse_override("lattice.spacing=0.01 mm"), parse_override("sample.disc_centre_y=50 mm")});
  const auto violation = memory_violation(fine.config, 24e9);
  ASSERT_TRUE(violation);
  EXPECT_EQ(violation->keys.front(), "lattice.spacing");
  EXPECT_NE(violation->message.find("the run needs ~39.9 GB for 19635136 sample particles (N1 "
                                    "50000000) at h/dx = 1"),
            std::string::npos)
      << violation->message;
  EXPECT_NE(violation->message.find("lattice.spacing = 0.01 mm, sample.disc_diameter = 50 mm, "
                                    "solver.smoothing_length_ratio = 1"),
            std::string::npos);
  try {
    require_available_memory(fine, 24e9);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics().front().file, "--set lattice.spacing=0.01 mm");
  }
  const LoadedScenario paper = load_scenario(scenario_path("paper/brazilian_paper.toml"));
  EXPECT_FALSE(memory_violation(paper.config, 24e9));
  EXPECT_NEAR(estimate_memory(paper.config).bytes, 150e6, 5e6);  // measured: 150.0 MB
  const LoadedScenario shipped = load_scenario(scenario_path("brazilian.toml"));
  EXPECT_FALSE(memory_violation(shipped.config, 24e9));
  EXPECT_NEAR(estimate_memory(shipped.config).bytes, 155e6, 5e6);  // measured: 155.0 MB
}

// Whatever this machine has: a 700 mm x 700 mm N1 at dx = 0.1 mm and h/dx = 3 needs ~340 GB.
TEST(MemoryLimits, CheckAndRunRefuseARunLargerThanThisMachine) {
  const std::vector<std::string> huge = {scenario_path("fast/ucs_fast.toml"),
                                         "--set",
                                         "lattice.width=700 mm",
                                         "--set",
                                         "lattice.height=700 mm",
                                         "--set",
                                         "lattice.spacing=0.1 mm",
                                         "--set",
                                         "sample.shape=n1",
                                         "--set",
                                         "solver.smoothing_length_ratio=3"};
  const auto available = available_memory_bytes();
  if (!available || *available > 300e9) GTEST_SKIP() << "this machine has over 300 GB";
  std::vector<std::string> check = huge;
  expect_check_refuses(check, {"error: the run needs ~3", "GB for 49000000 sample particles",
                               "available (MemAvailable, /proc/meminfo)"});
  std::vector<std::string> run = {"run"};
  run.insert(run.end(), huge.begin(), huge.end());
  const test::CliResult r = test::run_rockfrac(run);
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("--set lattice.spacing=0.1 mm: error: the run needs"), std::string::npos)
      << r.err;
}

// Under a 800 MB address-space limit (ulimit -v) a 785 k-particle disc passes the memory check
// (MemAvailable knows nothing of the limit) and fails to allocate: exit 1 with the estimate
// and the keys, not a bare "std::bad_alloc".
TEST(MemoryLimits, OutOfMemoryNamesTheKeysThatSetTheSize) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of shadow address space at start-up, which the
  // 800 MB RLIMIT_AS of the child below forbids: the sanitized child dies before main. The
  // Release suite runs this test.
  GTEST_SKIP() << "an address-space limit cannot be combined with AddressSanitizer";
#endif
  ScratchDir dir;
  const fs::path log = dir.path() / "log.txt";
  const std::vector<std::string> args = {ROCKFRAC_EXECUTABLE,
                                         "run",
                                         scenario_path("fast/brazilian_fast.toml"),
                                         "--no-render",
                                         "--out",
                                         (dir.path() / "run").string(),
                                         "--set",
                                         "lattice.spacing=0.05 mm",
                                         "--set",
                                         "sample.disc_centre_y=50 mm",
                                         "--set",
                                         "run.threads=1"};
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const rlimit limit{800u << 20, 800u << 20};
    ::setrlimit(RLIMIT_AS, &limit);
    std::FILE* out = std::freopen(log.c_str(), "w", stderr);
    (void)out;
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string text = read_file(log);
  ASSERT_TRUE(WIFEXITED(status)) << text;
  EXPECT_EQ(WEXITSTATUS(status), exit_run_failed) << text;
  EXPECT_NE(text.find("rockfrac run: out of memory (std::bad_alloc) building or stepping a run "
                      "estimated at ~1.7 GB for 785456 sample particles"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("lattice.spacing = 0.05 mm"), std::string::npos);
}

}  // namespace
}  // namespace rockfrac::app
