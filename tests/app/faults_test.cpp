// Faults and bad input: a solver failure (StepError) names its stage, particle, step and time
// and leaves a last frame and a checkpoint; an output folder that cannot be created and a
// full disk give a clear message naming the path, a non-zero exit and no half-written files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "app/checkpoint.h"
#include "app/commands.h"
#include "app/run_loop.h"
#include "render/png_io.h"
#include "run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

test::CliResult run_in_process(const fs::path& scenario, const fs::path& out_dir, bool render) {
  return test::run_loop_in_process(scenario, out_dir, {false, render});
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

// A full disk, simulated with a 16 KiB file-size limit (ulimit -f 16, SIGXFSZ ignored so
// writes fail with EFBIG): curves.csv outgrows it after a few frames. The run stops naming
// the file; what is on disk is whole.
TEST(Faults, FullDiskStopsTheRunAndLeavesOnlyCompleteFiles) {
  ScratchDir dir;
  const fs::path scenario = test::write_resolved_scenario(
      dir, "disk.toml", "brazilian_fast",
      {"stop.nominal_strain=2e-3", "output.curve_rows_per_frame=40", "run.threads=1"});
  const fs::path run = dir.path() / "run";
  const test::ExeResult r = test::run_executable({"run", scenario.string(), "--out", run.string()},
                                                 dir.path(), "ulimit -f 16; trap '' XFSZ;");
  EXPECT_EQ(r.code, exit_run_failed) << r.err;
  EXPECT_NE(r.err.find("cannot append to " + (run / "curves.csv").string() + ": File too large"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(test::temporary_files(run).empty());
  // curves.csv ends with a complete row, all rows of equal width
  const std::string curves = test::read_text(run / "curves.csv");
  ASSERT_FALSE(curves.empty());
  EXPECT_EQ(curves.back(), '\n');
  const auto rows = test::read_csv(run / "curves.csv");
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  EXPECT_LE(curves.size(), 16u * 1024u);
  // every frame on disk decodes
  for (const auto& e : fs::directory_iterator(run / "frames"))
    EXPECT_EQ(render::read_png(e.path().string()).height, 256) << e.path();
  // summary.json fits in 16 KiB: written, and it says the run failed
  if (fs::exists(run / "summary.json")) {
    const nlohmann::json summary = nlohmann::json::parse(test::read_text(run / "summary.json"));
    EXPECT_EQ(summary["status"], "failed");
    EXPECT_EQ(summary["stop_reason"], "output_error");
  }
}

}  // namespace
}  // namespace rockfrac::app
