// Faults and bad input: a solver failure (StepError) names its stage, particle, step and time
// and leaves a last frame and a checkpoint; an output folder that cannot be created and a
// full disk give a clear message naming the path, a non-zero exit and no half-written files;
// on a full disk the summary says what failed, the last good checkpoint is kept and the
// final message names only files that exist.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/commands.h"
#include "app/run/checkpoint.h"
#include "app/run/run_loop.h"
#include "app/run/run_summary.h"
#include "engine/specimen/specimen.h"
#include "render/png_io.h"
#include "tests/app/support/run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

test::CliResult run_in_process(const fs::path& scenario, const fs::path& out_dir, bool render) {
  return test::run_loop_in_process(scenario, out_dir, {.resume = false, .render = render});
}

// The paths of the result line "  outputs in DIR: a, frames/ (3 files), ..." of `out`.
std::vector<fs::path> listed_outputs(const std::string& out, const fs::path& run) {
  const std::string marker = "  outputs in " + run.string() + ": ";
  const auto at = out.find(marker);
  if (at == std::string::npos) return {};
  std::stringstream line(out.substr(at + marker.size(), out.find('\n', at) - at - marker.size()));
  std::vector<fs::path> paths;
  for (std::string name; std::getline(line, name, ',');) {
    name.erase(0, name.find_first_not_of(' '));
    name = name.substr(0, name.find_first_of(" /"));  // "frames/ (3 files)" -> "frames"
    if (name != "none") paths.push_back(run / name);
  }
  return paths;
}

void expect_only_existing_files_named(const std::string& out, const fs::path& run) {
  const std::vector<fs::path> listed = listed_outputs(out, run);
  EXPECT_FALSE(listed.empty()) << out;
  for (const fs::path& p : listed)
    EXPECT_TRUE(fs::exists(p)) << p << " is named but missing\n" << out;
}

// No speed budgeted into dt (solver.speed_allowance = 0): the first particle that moves
// violates dt <= C h / (c + |v|), and the engine throws StepError.
TEST(Faults, StepErrorNamesStageParticleStepAndTimeAndCheckpoints) {
  ScratchDir dir;
  const fs::path scenario = test::write_resolved_scenario(
      dir, "cfl.toml", "brazilian_fast",
      {"solver.speed_allowance=0 m/s", "loading.strain_rate=1000 /s", "run.threads=1"});
  const fs::path run = dir.path() / "run";
  const test::CliResult r = run_in_process(scenario, run, true);
  EXPECT_EQ(r.code, exit_run_failed);
  EXPECT_NE(r.err.find("the solver stopped: stage 'time step', particle "), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("CFL condition violated"), std::string::npos);
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(run / "summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["stop_reason"], "step_error");
  EXPECT_EQ(summary["error"]["stage"], "time step");
  const int particle = summary["error"]["particle"].get<int>();
  EXPECT_GE(particle, 0);
  EXPECT_LT(particle, 1976);
  EXPECT_GE(summary["error"]["step"].get<int>(), 0);
  // the checkpoint holds the start of the failed frame (here the initial state, frame 1
  // next), and the broken state was drawn as that frame
  const RunCheckpoint ck = read_checkpoint(run / "checkpoint.bin");
  EXPECT_EQ(ck.next_frame, 1);
  EXPECT_EQ(ck.state.step, 0);
  for (const char* field : {"damage", "syy"}) {
    EXPECT_EQ(render::read_png(frame_path(run, field, 0).string()).width, 256);
    EXPECT_EQ(render::read_png(frame_path(run, field, 1).string()).width, 256);
  }
  EXPECT_TRUE(test::temporary_files(run).empty());
}

TEST(Faults, OutputFolderThatCannotBeCreatedIsNamed) {
  ScratchDir dir;
  const fs::path scenario = test::write_resolved_scenario(dir, "s.toml", "ucs_fast", {});
  const fs::path blocker = dir.write("plain_file", "not a folder");
  const test::CliResult r = run_in_process(scenario, blocker / "run", false);
  EXPECT_EQ(r.code, exit_run_failed);
  EXPECT_NE(r.err.find("cannot create the output folder " + (blocker / "run").string()),
            std::string::npos)
      << r.err;
}

TEST(Faults, MissingScenarioFileIsNamed) {
  const test::CliResult r = test::run_rockfrac(
      {"run", "/nonexistent/scenario.toml"}, [](std::ostream& out, std::ostream& err) {
        return standard_hooks(out, err, ROCKFRAC_EXECUTABLE);
      });
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("/nonexistent/scenario.toml: error: cannot read "
                       "/nonexistent/scenario.toml"),
            std::string::npos)
      << r.err;
}

// A full disk, simulated with a 24 KiB file-size limit (ulimit -f 24, SIGXFSZ ignored so
// writes fail with EFBIG): curves.csv outgrows it after a few frames. (16 KiB until issue 11:
// a running summary.json, 2 KiB of reserve included, has since grown past 16 KiB, so the
// first summary would fail before any curve row.) The run stops naming
// the file; what is on disk is whole.
TEST(Faults, FullDiskStopsTheRunAndLeavesOnlyCompleteFiles) {
  ScratchDir dir;
  const fs::path scenario = test::write_resolved_scenario(
      dir, "disk.toml", "brazilian_fast",
      {"stop.nominal_strain=2e-3", "output.curve_rows_per_frame=40", "run.threads=1"});
  const fs::path run = dir.path() / "run";
  const test::ExeResult r = test::run_executable({"run", scenario.string(), "--out", run.string()},
                                                 dir.path(), "ulimit -f 24; trap '' XFSZ;");
  EXPECT_EQ(r.code, exit_run_failed) << r.err;
  EXPECT_NE(r.err.find("cannot append to " + (run / "curves.csv").string() + ": File too large"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(test::temporary_files(run).empty());
  expect_only_existing_files_named(r.out, run);
  // curves.csv ends with a complete row, all rows of equal width
  const std::string curves = test::read_text(run / "curves.csv");
  ASSERT_FALSE(curves.empty());
  EXPECT_EQ(curves.back(), '\n');
  const auto rows = test::read_csv(run / "curves.csv");
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  EXPECT_LE(curves.size(), 24u * 1024u);
  // every frame on disk decodes
  for (const auto& e : fs::directory_iterator(run / "frames"))
    EXPECT_EQ(render::read_png(e.path().string()).height, 256) << e.path();
  // summary.json fits in 24 KiB: written, and it says the run failed
  if (fs::exists(run / "summary.json")) {
    const nlohmann::json summary = nlohmann::json::parse(test::read_text(run / "summary.json"));
    EXPECT_EQ(summary["status"], "failed");
    EXPECT_EQ(summary["stop_reason"], "output_error");
  }
}

// A small tmpfs mounted for the test (root only; the test is skipped where mounting is not
// permitted) and unmounted at its end.
class SmallFileSystem {
 public:
  SmallFileSystem(const fs::path& at, const std::string& size) : at_(at) {
    fs::create_directories(at);
    mounted_ = ::mount("tmpfs", at.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
    if (!mounted_) why_not_ = std::strerror(errno);
  }
  ~SmallFileSystem() {
    if (mounted_) ::umount2(at_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& why_not() const { return why_not_; }

 private:
  fs::path at_;
  bool mounted_ = false;
  std::string why_not_;
};

#define SKIP_UNLESS_MOUNTED(fs_)                                          \
  if (!(fs_).mounted())                                                   \
  GTEST_SKIP() << "cannot mount a 200 KB tmpfs here (" << (fs_).why_not() \
               << "): the full-disk tests need root or CAP_SYS_ADMIN"

// The 2 mm disc (494 particles, an 88 KB checkpoint) with 480 x 400 frames (~14 KB each):
// 24 frames need ~340 KB, more than the 200 KB file system holds.
fs::path disc_that_outgrows_200_kb(const ScratchDir& dir) {
  return test::write_resolved_scenario(
      dir, "big_frames.toml", "brazilian_fast",
      {"lattice.spacing=2 mm", "stop.nominal_strain=2e-3", "output.image_width=480",
       "output.image_height=400", "output.checkpoint_every=0", "output.animation=false",
       "run.threads=1"});
}

// A run on a 200 KB file system used to end with no summary.json and no checkpoint, while
// its last line named curves.csv, summary.json and checkpoint.bin. Now the summary says
// what failed (written in place over the running summary, whose trailing spaces reserve
// room), and the last line names only what is there.
TEST(FullDisk, ASmallFileSystemGetsASummarySayingWhatFailed) {
  ScratchDir dir;
  SmallFileSystem small(dir.path() / "small", "200k");
  SKIP_UNLESS_MOUNTED(small);
  const fs::path scenario = disc_that_outgrows_200_kb(dir);
  const fs::path run = dir.path() / "small" / "run";
  const test::ExeResult r =
      test::run_executable({"run", scenario.string(), "--out", run.string()}, dir.path());
  EXPECT_EQ(r.code, exit_run_failed) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(run / "summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  const std::string message = summary["error"]["message"].get<std::string>();
  EXPECT_NE(message.find(run.string()), std::string::npos) << message;
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  expect_only_existing_files_named(r.out, run);
  EXPECT_TRUE(test::temporary_files(run).empty());
  for (const auto& e : fs::directory_iterator(run / "frames"))
    EXPECT_EQ(render::read_png(e.path().string()).height, 400) << e.path();
}

// The previous checkpoint of a resumed run that fills the disk stays as it was, byte for
// byte, and a later resume (after space is made) still ends in the uninterrupted state.
TEST(FullDisk, AResumedRunKeepsItsLastGoodCheckpoint) {
  ScratchDir dir;
  SmallFileSystem small(dir.path() / "small", "200k");
  SKIP_UNLESS_MOUNTED(small);
  const fs::path scenario = disc_that_outgrows_200_kb(dir);
  const fs::path straight = dir.path() / "straight", run = dir.path() / "small" / "run";
  ASSERT_EQ(run_in_process(scenario, straight, false).code, exit_ok);

  // without frames the run fits: interrupted after two frames, checkpoint at frame 3
  test::LoopOptions first{.interrupt_after = 2};
  ASSERT_EQ(test::run_loop_in_process(scenario, run, first).code, exit_interrupted);
  const std::string checkpoint = test::read_text(run / "checkpoint.bin");
  const std::int64_t frame = read_checkpoint(run / "checkpoint.bin").next_frame;

  // resumed with frames, it fills the disk
  const test::CliResult full =
      test::run_loop_in_process(scenario, run, {.resume = true, .render = true});
  EXPECT_EQ(full.code, exit_run_failed) << full.err;
  EXPECT_EQ(test::read_text(run / "checkpoint.bin"), checkpoint);
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(run / "summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["checkpoint_frame"], frame);
  EXPECT_NE(summary["error"]["message"].get<std::string>().find("No space left on device"),
            std::string::npos);
  EXPECT_NE(full.out.find("continue with: rockfrac run " + scenario.string() + " --resume " +
                          run.string() + " (from frame " + std::to_string(frame) + ")"),
            std::string::npos)
      << full.out;
  expect_only_existing_files_named(full.out, run);
  EXPECT_TRUE(test::temporary_files(run).empty());

  // moved where there is room, the run resumes from that checkpoint to the exact end
  const fs::path moved = dir.path() / "moved";
  fs::copy(run, moved, fs::copy_options::recursive);
  ASSERT_EQ(test::run_loop_in_process(scenario, moved, {.resume = true}).code, exit_ok);
  EXPECT_EQ(nlohmann::json::parse(test::read_text(moved / "summary.json"))["state_hash"],
            nlohmann::json::parse(test::read_text(straight / "summary.json"))["state_hash"]);
}

// Fills the file system of `dir` to the last byte: a file grown until the kernel says no.
void fill_file_system(const fs::path& dir) {
  std::FILE* filler = std::fopen((dir / "filler").c_str(), "wb");
  ASSERT_NE(filler, nullptr);
  const std::string block(4096, 'x');
  while (std::fwrite(block.data(), 1, block.size(), filler) == block.size()) {
  }
  std::fclose(filler);
  std::FILE* last = std::fopen((dir / "filler").c_str(), "ab");  // the partial block
  while (last && std::fputc('x', last) != EOF && std::fflush(last) == 0) {
  }
  if (last) std::fclose(last);
}

// The seam of the in-place write: the running summary's trailing spaces hold the final
// summary when not one more byte can be allocated; a summary.json without that room is
// left whole and the failure is reported, not half-written.
TEST(FullDisk, TheRunningSummaryReservesRoomForTheFinalOne) {
  ScratchDir dir;
  SmallFileSystem small(dir.path() / "small", "64k");
  SKIP_UNLESS_MOUNTED(small);
  const fs::path scenario = disc_that_outgrows_200_kb(dir);
  const ScenarioConfig config = load_scenario(scenario).config;
  const Model model = build_model(config.simulation, build_specimen(config.simulation));
  const State state = initial_state(model);
  const TrackerState tracker;
  RunSummaryInputs in;
  in.config = &config;
  in.model = &model;
  in.state = &state;
  in.tracker = &tracker;
  in.status = "running";
  const fs::path summary = dir.path() / "small" / "summary.json";
  const SummaryWrite running = write_run_summary(summary, in);
  ASSERT_TRUE(running.written) << running.error;
  EXPECT_FALSE(running.in_place);
  const std::string tiny = "{\"status\": \"running\"}\n";
  const fs::path other = dir.write("small/other.json", tiny);
  fill_file_system(dir.path() / "small");

  in.status = "failed";
  in.error = "cannot append to curves.csv: No space left on device";
  in.outputs = {"curves.csv", "frames/ (9 files)", "summary.json"};
  const SummaryWrite final_summary = write_run_summary(summary, in);
  EXPECT_TRUE(final_summary.written) << final_summary.error;
  EXPECT_TRUE(final_summary.in_place);
  EXPECT_NE(final_summary.error.find("No space left on device"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(test::read_text(summary));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["error"]["message"], in.error);
  EXPECT_EQ(j["outputs"].size(), 3u);

  const SummaryWrite no_room = write_run_summary(other, in);
  EXPECT_FALSE(no_room.written);
  EXPECT_NE(no_room.error.find("does not fit"), std::string::npos) << no_room.error;
  EXPECT_EQ(test::read_text(other), tiny);
  EXPECT_TRUE(test::temporary_files(dir.path() / "small").empty());
}

}  // namespace
}  // namespace rockfrac::app
