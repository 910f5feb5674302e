// The output building blocks of the game loop, without GL or a solver run: atomic files,
// curve rows, the checkpoint file, the frame schedule, the progress line, the strengths table.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "app/config/config_schema.h"
#include "app/run/checkpoint.h"
#include "app/run/curves.h"
#include "app/run/frame_files.h"
#include "app/run/frame_schedule.h"
#include "app/run/progress.h"
#include "app/run/vtk_output.h"
#include "app/study/sweep_runner.h"
#include "app/sys/atomic_file.h"
#include "tests/app/support/test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, ReplacesWholeFilesAndLeavesNoTemporary) {
  ScratchDir dir;
  const fs::path file = dir.path() / "a.txt";
  write_file_atomically(file, "first");
  write_file_atomically(file, [](std::ostream& out) { out << "second " << 2; });
  EXPECT_EQ(read(file), "second 2");
  EXPECT_EQ(remove_temporary_files(dir.path()), 0);
  // a temporary left by a killed writer is recognised and removed
  dir.write("b.png.tmp-123-456", "half");
  EXPECT_TRUE(is_temporary_file(dir.path() / "b.png.tmp-123-456"));
  EXPECT_EQ(remove_temporary_files(dir.path()), 1);
  EXPECT_THROW(write_file_atomically(dir.path() / "missing" / "x.txt", "x"), OutputError);
}

TEST(AtomicFile, AppendFileGrowsByWholeRecords) {
  ScratchDir dir;
  AppendFile f;
  f.create(dir.path() / "c.csv", "h\n");
  f.append("1\n");
  f.append("2\n");
  f.close();
  EXPECT_EQ(read(dir.path() / "c.csv"), "h\n1\n2\n");
  EXPECT_THROW(f.append("3\n"), OutputError);  // closed: refused, file unchanged
  EXPECT_EQ(read(dir.path() / "c.csv"), "h\n1\n2\n");
}

TEST(AtomicFile, OutputFolderProblemsNameThePath) {
  ScratchDir dir;
  const fs::path blocker = dir.write("file", "x");
  try {
    prepare_output_folder(blocker / "sub");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("cannot create the output folder " + (blocker / "sub").string()),
        std::string::npos)
        << e.what();
  }
}

TEST(Curves, FixedColumnsFirstAndExactNumbers) {
  const std::vector<std::string>& c = curve_columns();
  ASSERT_GE(c.size(), 10u);
  EXPECT_EQ(c[0], "time_s");
  EXPECT_EQ(c[9], "kinetic_energy_J_per_m");
  EXPECT_EQ(curves_header().back(), '\n');
  CurveRow row;
  row.time = 1.0 / 3.0;
  row.force_top = -0.0;  // written as 0, not -0
  row.step = 42;
  const std::string line = format_curve_row(row);
  EXPECT_EQ(line.rfind("0.3333333333333333,0,0,0,", 0), 0u) << line;
  EXPECT_NE(line.find(",42,"), std::string::npos);
  // the shortest decimals read back to the same double
  EXPECT_EQ(std::stod(line.substr(0, line.find(','))), row.time);
}

TEST(CheckpointFile, RoundTripsEveryRecordExactly) {
  ScratchDir dir;
  RunCheckpoint c;
  c.version = "v";
  c.scenario_file = "s.toml";
  c.config_toml = "schema_version = 1\n";
  c.specimen_hash = 0x1234abcd5678ef90ull;
  c.next_frame = 17;
  c.wall_seconds = 12.5;
  c.sessions = 3;
  c.tracker.peak = {1.5e6, 2.1e7, 3.3e-5, 4.4e-4, 1.1e7, 1234};
  c.tracker.first_crack = {true, 4e-5, 5e-4, 1.2e6, 1500, 17};
  c.tracker.stop = StopReason::interrupted;
  CurveRow row;
  row.time = 1e-6;
  row.step = 3;
  row.any_damage_fraction = 0.25;
  c.curves = {row, row};
  c.vtk_files = {{0.0, "vtk/state_00000.vtu"}};
  // a state the checks of read_checkpoint accept: positive densities, a step count and a
  // particle count that cover the crack record (step 1500, 17 particles)
  c.state.resize(17);
  for (int i = 0; i < 17; ++i) c.state.x[i] = i + 1;
  c.state.rho.assign(17, 2600.0);
  c.state.step = 1500;
  c.state.time = 7e-6;
  write_checkpoint(dir.path() / "c.bin", c);
  const RunCheckpoint r = read_checkpoint(dir.path() / "c.bin");
  EXPECT_EQ(r.config_toml, c.config_toml);
  EXPECT_EQ(r.specimen_hash, c.specimen_hash);
  EXPECT_EQ(r.next_frame, 17);
  EXPECT_EQ(r.sessions, 3);
  EXPECT_EQ(r.tracker, c.tracker);
  EXPECT_EQ(r.curves, c.curves);
  EXPECT_EQ(r.vtk_files, c.vtk_files);
  EXPECT_EQ(state_hash(r.state), state_hash(c.state));
  // a truncated file is rejected naming the file
  const std::string bytes = read(dir.path() / "c.bin");
  dir.write("t.bin", bytes.substr(0, bytes.size() / 2));
  try {
    read_checkpoint(dir.path() / "t.bin");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir.path() / "t.bin").string()), std::string::npos);
  }
}

TEST(FrameSchedule, FramesAreWholeStepsOfTheConfiguredInterval) {
  ScenarioConfig c;
  Model m;
  m.dt = 1.8e-8;
  c.simulation.loading.strain_rate = 10.0;
  c.output.frame_strain_interval = 1e-4;  // 10 us at 10 /s: 555.6 steps -> 556
  EXPECT_DOUBLE_EQ(frame_time_interval(c), 1e-5);
  EXPECT_EQ(steps_per_frame(c, m), 556);
  c.output.frame_every = FrameSchedule::time;
  c.output.frame_time_interval = 1e-9;  // shorter than dt: one step per frame
  EXPECT_EQ(steps_per_frame(c, m), 1);
  // the ramp: eps = rate t^2 / (2 t0) up to t0, then rate (t - t0 / 2)
  EXPECT_DOUBLE_EQ(time_at_nominal_strain(2e-3, 10.0, 2e-5), 2e-4 + 1e-5);
  EXPECT_DOUBLE_EQ(time_at_nominal_strain(0.5 * 10.0 * 2e-5 / 4, 10.0, 2e-5), 1e-5);
}

TEST(Progress, TerminalRedrawsOneLinePlainOutputPrintsDeciles) {
  std::ostringstream tty, log;
  ProgressLine a(tty, true, "run"), b(log, false, "run");
  for (int k = 1; k <= 20; ++k) {
    ProgressSample p;
    p.time = k * 1e-5;
    p.expected_end = 2e-4;
    p.frame = k;
    p.steps_per_second = 1000;
    p.eta_seconds = 20 - k;
    a.update(p);
    b.update(p);
  }
  a.finish();
  const std::string redrawn = tty.str(), plain = log.str();
  EXPECT_EQ(std::count(redrawn.begin(), redrawn.end(), '\r'), 20);
  EXPECT_EQ(std::count(redrawn.begin(), redrawn.end(), '\n'), 1);
  // the first sample (5 %) and each 10 % reached after it, up to 100 %: eleven lines
  EXPECT_EQ(std::count(plain.begin(), plain.end(), '\n'), 11);
  EXPECT_NE(plain.find("run  t = 200 us (100%)  frame 20  1000 steps/s"), std::string::npos)
      << plain;
  EXPECT_EQ(format_duration(3725), "1h 02m");
  EXPECT_EQ(format_duration(187), "3m 07s");
}

TEST(Strengths, OneRowPerRunWithMissingResultsMarked) {
  StrengthRow done{"r1", {{"loading.strain_rate", "10 /s"}}, true, {}};
  done.result.strain_rate = 10;
  done.result.strength = 9.5e6;
  done.result.first_crack_time = NAN;
  done.result.first_gap_fraction = 0.8;  // issue 11's columns
  done.result.onset_distance = 0.05;
  done.result.platen_imbalance = 0.031;
  done.result.status = "complete";
  done.result.stop_reason = "post_peak_fraction";
  const StrengthRow missing{"r2", {{"loading.strain_rate", "50 /s"}}, false, {}};
  const std::string csv = strengths_csv({done, missing});
  // SI values, an unknown (NaN) value as an empty cell
  EXPECT_NE(csv.find("\nr1,\"10 /s\",10,0,9.5e6,0,,0,0.8,0.05,0.031,0,0,complete,"
                     "post_peak_fraction\n"),
            std::string::npos)
      << csv;
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "run,loading.strain_rate,strain_rate_per_s,peak_force_N_per_m,strength_Pa,"
            "time_of_peak_s,first_crack_time_s,first_crack_fraction_of_peak,"
            "first_gap_fraction_of_peak,onset_centroid_over_D,platen_imbalance_to_peak,"
            "mean_pressure_at_peak_Pa,fragments,status,stop_reason");
  EXPECT_NE(csv.find("r2,\"50 /s\",,,,,,,,,,,,missing,\n"), std::string::npos) << csv;
  const std::string md = strengths_markdown({done, missing});
  // display units: MPa, us
  EXPECT_NE(
      md.find("| r1 | 10 /s | 10 | 0 | 9.5 | 0 | - | 0 | 0.8 | 0.050 | 3.1 | 0 | 0 | complete "
              "(post_peak_fraction) |"),
      std::string::npos)
      << md;
}

// One name for the frames, the VTK files and the report's tiles, and one reader of it.
TEST(FrameFiles, OneNameAndItsNumber) {
  EXPECT_EQ(numbered_file_name("damage", 12, ".png"), "damage_00012.png");
  EXPECT_EQ(numbered_file_name("state", 123456, ".vtu"), "state_123456.vtu");
  EXPECT_EQ(frame_path("run", "minerals", 3),
            std::filesystem::path("run/frames/minerals_00003.png"));
  EXPECT_EQ(numbered_file_frame("damage_00012.png"), 12);
  EXPECT_EQ(numbered_file_frame("disc_4_damage_00007.png"), 7);
  EXPECT_EQ(numbered_file_frame("state_00003.vtu"), 3);
  EXPECT_EQ(numbered_file_frame(".damage_00012.png.tmp1"), -1);  // a temporary file
  EXPECT_EQ(numbered_file_frame("damage_.png"), -1);
  EXPECT_EQ(numbered_file_frame("curves.csv"), -1);
}

TEST(Vtk, PvdIndexListsEveryFileWithItsTime) {
  const std::string pvd = pvd_index({{0.0, "vtk/state_00000.vtu"}, {1e-5, "vtk/state_00003.vtu"}});
  EXPECT_NE(pvd.find("<DataSet timestep=\"1e-05\" part=\"0\" file=\"vtk/state_00003.vtu\"/>"),
            std::string::npos)
      << pvd;
}

}  // namespace
}  // namespace rockfrac::app

namespace rockfrac::app {
namespace {

// docs/usage.md lists the live keys by name and section (`stop.*`), with exceptions after
// "except"; the list must say exactly what the table says.
TEST(UsageDocs, LiveKeysAreTheSchemasLiveKeys) {
  const std::string doc = read(test::source_dir() / "docs" / "usage.md");
  const std::size_t from = doc.find("Live keys (");
  const std::size_t to = doc.find("A watched run ends", from);
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  const std::string list = doc.substr(from, to - from);
  std::vector<std::string> live, except;
  bool after_except = false;
  for (std::size_t at = 0; at < list.size();) {
    const std::size_t open = list.find('`', at);
    if (open == std::string::npos) break;
    const std::size_t close = list.find('`', open + 1);
    if (list.substr(at, open - at).find("except") != std::string::npos) after_except = true;
    const std::string token = list.substr(open + 1, close - open - 1);
    (after_except ? except : live).push_back(token);
    after_except = after_except && list.substr(close + 1, 6).find(" and ") == 0;
    at = close + 1;
  }
  auto matches = [](const std::string& key, const std::vector<std::string>& patterns) {
    for (const std::string& p : patterns)
      if (p == key || (p.back() == '*' && key.rfind(p.substr(0, p.size() - 1), 0) == 0))
        return true;
    return false;
  };
  for (const Param& p : schema()) {
    const bool documented = matches(p.key, live) && !matches(p.key, except);
    EXPECT_EQ(documented, p.reload == Reload::live) << p.key;
  }
}

}  // namespace
}  // namespace rockfrac::app
