// Interrupts at the end of a run: a SIGINT during the last frame's steps or during the
// animation encoding ends the run "interrupted" with exit 130 (it used to be ignored: exit 0,
// "complete"), leaves no animation under its final name that is not whole, and --resume
// makes what is missing without a step, ending in the uninterrupted run's state.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/cli/cli.h"
#include "app/run/checkpoint.h"
#include "tests/app/support/run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

nlohmann::json summary_of(const fs::path& dir) {
  return nlohmann::json::parse(test::read_text(dir / "summary.json"));
}

// The 2 mm disc (494 particles), elastic, 8 frames to its strain stop: about a second.
fs::path small_disc(const ScratchDir& dir) {
  return test::write_resolved_scenario(dir, "small.toml", "brazilian_fast",
                                       {"lattice.spacing=2 mm", "stop.nominal_strain=1.2e-3",
                                        "output.checkpoint_every=0", "run.threads=1"});
}

// A stand-in for ffmpeg: `-version` works; an encoding reads its input to the end (the
// frames a run streams to it, or nothing), writes part of each output file (the argument
// after `-f FORMAT` that is not an option: one process may write an mp4 and a gif), marks
// that it started, and then either hangs (`hang`) or completes them.
fs::path fake_ffmpeg(const ScratchDir& dir, const std::string& name, bool hang) {
  const fs::path started = dir.path() / (name + ".started");
  const std::string script =
      "#!/bin/sh\n"
      "[ \"$1\" = -version ] && exit 0\n"
      "cat > /dev/null\n"
      "before=; previous=\n"
      "for a; do\n"
      "  if [ \"$before\" = -f ]; then\n"
      "    case \"$a\" in -*) ;; *)\n"
      "    printf 'partial' > \"$a\"\n" +
      std::string(hang ? "" : "    printf ' and whole' >> \"$a\"\n") +
      "    ;; esac\n"
      "  fi\n"
      "  before=$previous; previous=$a\n"
      "done\n"
      "touch " +
      started.string() + "\n" + (hang ? "sleep 60\n" : "") + "exit 0\n";
  const fs::path file = dir.write(name, script);
  fs::permissions(file, fs::perms::owner_all);
  return file;
}

class EndOfRunInterrupt : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = small_disc(dir_);
    const test::CliResult r =
        test::run_loop_in_process(scenario_, straight_, {.render = true, .ffmpeg = ""});
    ASSERT_EQ(r.code, exit_ok) << r.err;
    frames_ = summary_of(straight_)["frames"].get<std::int64_t>();
  }
  ScratchDir dir_;
  fs::path scenario_;
  fs::path straight_ = dir_.path() / "straight";
  std::int64_t frames_ = 0;
};

TEST_F(EndOfRunInterrupt, DuringTheLastFrameEndsInterruptedAndResumesWithoutAStep) {
  const fs::path run = dir_.path() / "run";
  // after frames_ - 1 frames are written, the interrupt comes on the 9th step of the last
  // frame: the frame is finished, the stop criterion holds, and the run is still interrupted
  test::LoopOptions interrupted{.render = true, .interrupt_after = frames_ - 1};
  interrupted.ffmpeg = "";
  const test::CliResult b = test::run_loop_in_process(scenario_, run, interrupted);
  EXPECT_EQ(b.code, exit_interrupted) << b.err;
  const nlohmann::json sb = summary_of(run);
  EXPECT_EQ(sb["status"], "interrupted");
  EXPECT_EQ(sb["stop_reason"], "nominal_strain");
  EXPECT_EQ(sb["checkpoint_frame"], frames_);
  EXPECT_NE(b.out.find("continue with: rockfrac run"), std::string::npos) << b.out;
  const RunCheckpoint ck = read_checkpoint(run / "checkpoint.bin");
  EXPECT_EQ(ck.tracker.stop, StopReason::nominal_strain);
  EXPECT_EQ(ck.next_frame, frames_);

  // a new run into the folder is refused: the interrupted run is unfinished
  EXPECT_EQ(test::run_loop_in_process(scenario_, run, {.render = true}).code, exit_usage);

  const test::CliResult c =
      test::run_loop_in_process(scenario_, run, {.resume = true, .render = true, .ffmpeg = ""});
  ASSERT_EQ(c.code, exit_ok) << c.err;
  EXPECT_NE(c.err.find("its steps are done (stop: nominal_strain)"), std::string::npos) << c.err;
  const nlohmann::json sc = summary_of(run), sa = summary_of(straight_);
  EXPECT_EQ(sc["status"], "complete");
  EXPECT_EQ(sc["state_hash"], sa["state_hash"]);
  EXPECT_EQ(sc["steps"], sa["steps"]);
  EXPECT_EQ(sc["frames"], sa["frames"]);
  EXPECT_EQ(test::read_text(run / "curves.csv"), test::read_text(straight_ / "curves.csv"));
  EXPECT_TRUE(test::temporary_files(run).empty());

  // now it is complete, and resuming it again is refused as before
  const test::CliResult again = test::run_loop_in_process(scenario_, run, {.resume = true});
  EXPECT_EQ(again.code, exit_usage);
  EXPECT_NE(again.err.find("is complete (stop: nominal_strain)"), std::string::npos) << again.err;
}

TEST_F(EndOfRunInterrupt, DuringTheEncodingKillsTheEncoderAndKeepsNoHalfAnimation) {
  const fs::path run = dir_.path() / "run";
  const fs::path hanging = fake_ffmpeg(dir_, "ffmpeg-hangs", true);
  test::LoopOptions options{.render = true};
  options.ffmpeg = hanging.string();
  // the interrupt arrives once the encoder has started writing its output
  bool sent = false;
  options.interrupts = [&] {
    if (sent || !fs::exists(dir_.path() / "ffmpeg-hangs.started")) return 0;
    sent = true;
    return 1;
  };
  const auto t0 = std::chrono::steady_clock::now();
  const test::CliResult b = test::run_loop_in_process(scenario_, run, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(b.code, exit_interrupted) << b.err;
  EXPECT_TRUE(sent);
  EXPECT_LT(seconds, 30.0) << "the encoder was waited for instead of killed";
  EXPECT_FALSE(fs::exists(run / "animation.mp4"));
  EXPECT_FALSE(fs::exists(run / "animation.gif"));
  EXPECT_TRUE(test::temporary_files(run).empty());
  EXPECT_NE(b.err.find("interrupt: writing the checkpoint and the summary, no animation"),
            std::string::npos)
      << b.err;
  EXPECT_EQ(summary_of(run)["status"], "interrupted");
  EXPECT_EQ(read_checkpoint(run / "checkpoint.bin").tracker.stop, StopReason::nominal_strain);

  // --resume with a working encoder makes the animations, and nothing else changes
  test::LoopOptions resume{.resume = true, .render = true};
  resume.ffmpeg = fake_ffmpeg(dir_, "ffmpeg-works", false).string();
  const test::CliResult c = test::run_loop_in_process(scenario_, run, resume);
  ASSERT_EQ(c.code, exit_ok) << c.err;
  EXPECT_EQ(test::read_text(run / "animation.mp4"), "partial and whole");
  EXPECT_EQ(test::read_text(run / "animation_syy.mp4"), "partial and whole");
  EXPECT_EQ(summary_of(run)["state_hash"], summary_of(straight_)["state_hash"]);
  EXPECT_EQ(summary_of(run)["status"], "complete");
}

}  // namespace
}  // namespace rockfrac::app
