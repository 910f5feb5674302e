// A run writes only into what it owns (app/run/run_folder.h): a file named `frames` or a folder
// named `summary.json` in a fresh output folder used to be deleted without a word; now the
// run is refused (exit 2) naming the path, and the entry is untouched. The outputs of an
// earlier run are still replaced, and the user's own files next to them are kept.
#include "app/run/run_folder.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli/cli.h"
#include "tests/app/support/run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

// The run is refused before anything is written; the message names `path`.
void expect_refused(const fs::path& scenario, const fs::path& run, const fs::path& path) {
  const std::vector<std::string> before = list_run_outputs(run);
  const test::CliResult r = test::run_loop_in_process(scenario, run);
  EXPECT_EQ(r.code, exit_usage) << r.err;
  EXPECT_NE(r.err.find(path.string()), std::string::npos) << r.err;
  EXPECT_EQ(list_run_outputs(run), before);
}

class RunFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = test::write_resolved_scenario(
        dir_, "s.toml", "brazilian_fast",
        {"lattice.spacing=2 mm", "stop.nominal_strain=4e-4", "run.threads=1"});
    fs::create_directories(run_);
  }
  ScratchDir dir_;
  fs::path scenario_;
  fs::path run_ = dir_.path() / "run";
};

TEST_F(RunFolder, AFileNamedFramesIsRefusedAndKept) {
  const fs::path frames = dir_.write("run/frames", "my notes");
  expect_refused(scenario_, run_, frames);
  EXPECT_EQ(test::read_text(frames), "my notes");
  const test::CliResult r = test::run_loop_in_process(scenario_, run_);
  EXPECT_NE(r.err.find(frames.string() + " is a file, where rockfrac writes its folder frames"),
            std::string::npos)
      << r.err;
}

TEST_F(RunFolder, AFolderNamedSummaryJsonIsRefusedAndKept) {
  const fs::path inside = dir_.write("run/summary.json/data.txt", "keep me");
  expect_refused(scenario_, run_, run_ / "summary.json");
  EXPECT_EQ(test::read_text(inside), "keep me");
}

TEST_F(RunFolder, ALinkNamedCheckpointIsRefused) {
  const fs::path target = dir_.write("elsewhere.bin", "not a checkpoint");
  fs::create_symlink(target, run_ / "checkpoint.bin");
  expect_refused(scenario_, run_, run_ / "checkpoint.bin");
  EXPECT_EQ(test::read_text(target), "not a checkpoint");
}

TEST_F(RunFolder, OutputNamesInAFolderThatIsNoRunFolderAreRefused) {
  const fs::path curves = dir_.write("run/curves.csv", "a,b\n1,2\n");
  expect_refused(scenario_, run_, curves);
  EXPECT_EQ(test::read_text(curves), "a,b\n1,2\n");
  const fs::path json = dir_.write("run2/summary.json", "{\"mine\": true}\n");
  expect_refused(scenario_, dir_.path() / "run2", json);
  EXPECT_EQ(test::read_text(json), "{\"mine\": true}\n");
}

TEST_F(RunFolder, ARunReplacesAnEarlierRunButKeepsTheUsersFiles) {
  ASSERT_EQ(test::run_loop_in_process(scenario_, run_, {.render = true, .ffmpeg = ""}).code,
            exit_ok);
  const fs::path notes = dir_.write("run/notes.txt", "mine");
  const fs::path stale_frame = frame_path(run_, "damage", 99);
  dir_.write("run/frames/damage_00099.png", "an old frame");
  ASSERT_EQ(test::run_loop_in_process(scenario_, run_, {.render = true, .ffmpeg = ""}).code,
            exit_ok);
  EXPECT_EQ(test::read_text(notes), "mine");
  EXPECT_FALSE(fs::exists(stale_frame));  // the earlier run's outputs are replaced
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(run_ / "summary.json"));
  const auto outputs = summary["outputs"].get<std::vector<std::string>>();
  EXPECT_EQ(std::count(outputs.begin(), outputs.end(), "notes.txt"), 0);
  EXPECT_EQ(std::count(outputs.begin(), outputs.end(), "summary.json"), 1);

  // a foreign file inside frames/ is not deleted with the folder
  const fs::path foreign = dir_.write("run/frames/holiday.jpg", "a photo");
  expect_refused(scenario_, run_, foreign);
  EXPECT_EQ(test::read_text(foreign), "a photo");
}

TEST_F(RunFolder, TheRunningSummaryMarksTheFolderFromTheFirstOutput) {
  test::LoopOptions options;
  options.interrupt_after = 1;
  ASSERT_EQ(test::run_loop_in_process(scenario_, run_, options).code, exit_interrupted);
  // the run folder check accepts it for a resume, and a fresh run is refused because it is
  // unfinished, not because it is foreign
  EXPECT_NO_THROW(check_run_folder(run_, false));
  const test::CliResult r = test::run_loop_in_process(scenario_, run_);
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("holds an unfinished run"), std::string::npos) << r.err;
}

TEST(RunFolderList, OnlyOutputsThatExistAndAreOfTheirKind) {
  ScratchDir dir;
  dir.write("curves.csv", "x\n");
  dir.write("notes.txt", "mine");
  dir.write("frames/damage_00000.png", "png");
  dir.write("frames/damage_00001.png.tmp-12", "half");
  dir.write("animation_syy.mp4/inside", "a folder where a file belongs");
  EXPECT_EQ(list_run_outputs(dir.path()),
            (std::vector<std::string>{"curves.csv", "frames/ (1 files)"}));
}

}  // namespace
}  // namespace rockfrac::app
