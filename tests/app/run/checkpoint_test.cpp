// Checkpoints and resume: an interrupted run continued with --resume ends in the same state
// (bit for bit: the state hash) and with the same curves.csv as an uninterrupted run; a run of
// the real executable stopped by SIGINT leaves only complete files and exits 130.
#include "app/run/checkpoint.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/run/run_loop.h"
#include "app/sys/atomic_file.h"
#include "render/png_io.h"
#include "tests/app/support/run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

using test::CliResult;

CliResult run_loop(const fs::path& scenario, const fs::path& out_dir, bool resume,
                   std::int64_t interrupt_after = 0, int signals = 1) {
  return test::run_loop_in_process(scenario, out_dir, {resume, false, interrupt_after, signals});
}

nlohmann::json summary_of(const fs::path& dir) {
  return nlohmann::json::parse(test::read_text(dir / "summary.json"));
}

class Checkpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    // the small damaged disc to its post-peak stop, 5e-5 strain per frame (~14 frames)
    scenario_ = test::write_resolved_scenario(
        dir_, "disc.toml", "brazilian_fast",
        {"solver.material=utss_damage", "stop.nominal_strain=3e-3",
         "output.frame_strain_interval=5e-5", "output.checkpoint_every=0", "run.threads=1"});
  }
  ScratchDir dir_;
  fs::path scenario_;
};

TEST_F(Checkpoint, InterruptedAndResumedRunEqualsTheUninterruptedRun) {
  const fs::path straight = dir_.path() / "straight", resumed = dir_.path() / "resumed";
  const CliResult a = run_loop(scenario_, straight, false);
  ASSERT_EQ(a.code, exit_ok) << a.err;

  // SIGINT after frame 4: the frame in progress is finished, then checkpoint and exit 130
  const CliResult b = run_loop(scenario_, resumed, false, 5);
  ASSERT_EQ(b.code, exit_interrupted) << b.err;
  EXPECT_NE(b.err.find("interrupt: finishing frame 5"), std::string::npos) << b.err;
  EXPECT_EQ(summary_of(resumed)["status"], "interrupted");
  const RunCheckpoint ck = read_checkpoint(resumed / "checkpoint.bin");
  EXPECT_EQ(ck.next_frame, 6);
  EXPECT_EQ(ck.tracker.stop, StopReason::interrupted);

  // a new run into the same folder is refused: it would destroy the unfinished one
  const CliResult refused = run_loop(scenario_, resumed, false);
  EXPECT_EQ(refused.code, exit_usage);
  EXPECT_NE(refused.err.find("holds an unfinished run"), std::string::npos) << refused.err;

  const CliResult c = run_loop(scenario_, resumed, true);
  ASSERT_EQ(c.code, exit_ok) << c.err;
  EXPECT_NE(c.err.find("resuming " + resumed.string() + " at frame 6"), std::string::npos);
  const nlohmann::json sa = summary_of(straight), sc = summary_of(resumed);
  // bitwise the same end state, and so the same strength, peak time and crack
  EXPECT_EQ(sc["state_hash"], sa["state_hash"]);
  EXPECT_EQ(sc["steps"], sa["steps"]);
  EXPECT_EQ(sc["strength_Pa"], sa["strength_Pa"]);
  EXPECT_EQ(sc["first_crack_time_s"], sa["first_crack_time_s"]);
  EXPECT_EQ(sc["frames"], sa["frames"]);
  EXPECT_EQ(sc["sessions"], 2);
  // the curves of the two sessions join into exactly the uninterrupted file
  EXPECT_EQ(test::read_text(resumed / "curves.csv"), test::read_text(straight / "curves.csv"));

  // resuming a complete run does nothing unless a stop criterion was raised
  const CliResult again = run_loop(scenario_, resumed, true);
  EXPECT_EQ(again.code, exit_usage);
  EXPECT_NE(again.err.find("is complete (stop: post_peak_fraction)"), std::string::npos)
      << again.err;
}

// A second interrupt stops at once: the checkpoint holds the start of the abandoned frame,
// and the resumed run still ends bit for bit where the uninterrupted one does.
TEST_F(Checkpoint, SecondInterruptStopsAtOnceAndStillResumesExactly) {
  const fs::path straight = dir_.path() / "straight", resumed = dir_.path() / "resumed";
  ASSERT_EQ(run_loop(scenario_, straight, false).code, exit_ok);
  const CliResult b = run_loop(scenario_, resumed, false, 3, 2);
  ASSERT_EQ(b.code, exit_interrupted) << b.err;
  EXPECT_NE(b.err.find("second interrupt: stopping now, at the start of frame 3"),
            std::string::npos)
      << b.err;
  EXPECT_EQ(read_checkpoint(resumed / "checkpoint.bin").next_frame, 3);
  ASSERT_EQ(run_loop(scenario_, resumed, true).code, exit_ok);
  EXPECT_EQ(summary_of(resumed)["state_hash"], summary_of(straight)["state_hash"]);
  EXPECT_EQ(test::read_text(resumed / "curves.csv"), test::read_text(straight / "curves.csv"));
}

// Resuming with a different specimen is refused, naming the key.
TEST_F(Checkpoint, ResumeRefusesRestartKeysThatDiffer) {
  const fs::path run = dir_.path() / "run";
  ASSERT_EQ(run_loop(scenario_, run, false, 2).code, exit_interrupted);
  const fs::path other = test::write_resolved_scenario(
      dir_, "other.toml", "brazilian_fast",
      {"solver.material=utss_damage", "stop.nominal_strain=3e-3", "lattice.spacing=1.25 mm",
       "output.frame_strain_interval=5e-5", "output.checkpoint_every=0", "run.threads=1"});
  const CliResult r = run_loop(other, run, true);
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("restart keys differ from the checkpoint's (lattice.spacing 1 mm -> "
                       "1.25 mm)"),
            std::string::npos)
      << r.err;
}

// A corrupt checkpoint.bin is bad input (exit 2) naming the file and the field, and is left as
// it was; before format 3 a NaN coordinate crashed --resume (SIGSEGV) and 12 of 14 flipped
// bytes resumed to "complete" with wrong results (issue 13).
TEST_F(Checkpoint, ACorruptCheckpointIsRefusedWithExitTwoAndKept) {
  const fs::path run = dir_.path() / "run";
  ASSERT_EQ(run_loop(scenario_, run, false, 2).code, exit_interrupted);
  const fs::path file = run / "checkpoint.bin";
  const std::string good = test::read_text(file);
  RunCheckpoint nan = read_checkpoint(file);
  nan.state.x[7] = std::numeric_limits<double>::quiet_NaN();
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x04);
  std::string old_format = good;
  old_format[24] = '2';
  const std::pair<std::string, std::string> cases[] = {
      {encode_checkpoint(nan), "the state: field x, particle 7: nan"},
      {flipped, "the checksum: crc32"},
      {good.substr(0, good.size() - 100), "the header: announces"},
      {old_format, "the header: checkpoint format '2', this rockfrac reads format 4"},
  };
  for (const auto& [bytes, expected] : cases) {
    write_file_atomically(file, bytes);
    const CliResult r = run_loop(scenario_, run, true);
    EXPECT_EQ(r.code, exit_usage) << r.err;
    EXPECT_NE(r.err.find("rockfrac run: checkpoint " + file.string() + ": " + expected),
              std::string::npos)
        << r.err;
    EXPECT_EQ(test::read_text(file), bytes);
    EXPECT_EQ(summary_of(run)["status"], "interrupted");
  }
  write_file_atomically(file, good);
  EXPECT_EQ(run_loop(scenario_, run, true).code, exit_ok);
}

// The real executable under SIGINT: it finishes the frame, flushes, checkpoints, exits 130,
// and leaves only complete files; --resume then completes the run.
TEST(CheckpointExecutable, SigintLeavesCompleteFilesAndExits130) {
  ScratchDir dir;
  // elastic, long enough (4e-3 strain, ~9000 steps) that the signal comes mid-run
  const fs::path scenario = test::write_resolved_scenario(
      dir, "long.toml", "brazilian_fast",
      {"stop.nominal_strain=4e-3", "output.frame_strain_interval=1e-4", "run.threads=1"});
  const fs::path run = dir.path() / "run";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string out = (dir.path() / "child.log").string();
    freopen(out.c_str(), "w", stdout);
    freopen(out.c_str(), "a", stderr);
    execl(ROCKFRAC_EXECUTABLE, "rockfrac", "run", scenario.c_str(), "--out", run.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // wait (at most 60 s) until three frames of each field are on disk
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(frame_path(run, "syy", 2)) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(frame_path(run, "syy", 2))) << test::read_text(dir.path() / "child.log");
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << test::read_text(dir.path() / "child.log");

  EXPECT_TRUE(test::temporary_files(run).empty());
  const RunCheckpoint ck = read_checkpoint(run / "checkpoint.bin");
  // every frame the checkpoint claims decodes, and there is no frame after them
  for (const char* field : {"damage", "syy"}) {
    for (std::int64_t k = 0; k < ck.next_frame; ++k)
      EXPECT_EQ(render::read_png(frame_path(run, field, k).string()).width, 256);
    EXPECT_FALSE(fs::exists(frame_path(run, field, ck.next_frame)));
  }
  // curves.csv: whole rows only, as many as the checkpoint holds
  const std::string curves = test::read_text(run / "curves.csv");
  EXPECT_EQ(curves.back(), '\n');
  const auto rows = test::read_csv(run / "curves.csv");
  EXPECT_EQ(rows.size(), ck.curves.size() + 1);
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(run / "summary.json"));
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_EQ(summary["frames"], ck.next_frame);

  const test::ExeResult resumed =
      test::run_executable({"run", scenario.string(), "--resume", run.string()}, dir.path());
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(nlohmann::json::parse(test::read_text(run / "summary.json"))["status"], "complete");
  EXPECT_TRUE(test::temporary_files(run).empty());
}

}  // namespace
}  // namespace rockfrac::app
