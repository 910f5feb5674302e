// The commands besides run: specimen (files, Table 2, Figure 4), bench, material-point and
// sweep (child runs, strengths table, skipping complete runs) and report (tables, figures).
#include "app/cli/commands.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "render/png_io.h"
#include "tests/app/support/run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

using test::CliResult;

// `rockfrac <args>` in-process with every hook wired as in main.cpp.
CliResult rockfrac(const std::vector<std::string>& args) {
  return test::run_rockfrac(args, [](std::ostream& out, std::ostream& err) {
    return standard_hooks(out, err, ROCKFRAC_EXECUTABLE);
  });
}

std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The paper's specimen (the paper preset's square lattice): N1 (31250 particles), the disc
// (12281) and the block (9375).
TEST(SpecimenCommand, WritesGrainsParticlesTableTwoAndMineralMaps) {
  ScratchDir dir;
  const fs::path out = dir.path() / "specimen";
  const CliResult r = rockfrac(
      {"specimen", (test::source_dir() / "scenarios" / "paper" / "brazilian_paper.toml").string(),
       "--out", out.string()});
  ASSERT_EQ(r.code, exit_ok) << r.err;
  // particles.csv: a header and one row per disc particle (the paper's 12281)
  EXPECT_EQ(line_count(test::read_text(out / "particles.csv")), 12282u);
  EXPECT_GT(line_count(test::read_text(out / "grains.csv")), 300u);  // ~384 grains x vertices
  const std::string table = test::read_text(out / "mineral_fractions.md");
  for (const char* row : {"| target |", "| N1 (particle count) | 31250 |",
                          "| disc (particle count) | 12281 |", "| block (particle count) | 9375 |"})
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
  EXPECT_NE(table.find("- grains: "), std::string::npos);
  // Figure 4: N1 is twice as high as wide, the disc square (plus the legend column)
  const render::Image n1 = render::read_png((out / "minerals_n1.png").string());
  const render::Image disc = render::read_png((out / "minerals_disc.png").string());
  EXPECT_GT(n1.height, n1.width);
  EXPECT_EQ(disc.height, 1024 + 16);
  EXPECT_NE(r.out.find("N1 31250 particles, disc 12281 particles"), std::string::npos) << r.out;
}

TEST(BenchCommand, PrintsThroughputAndEveryStage) {
  const CliResult r = rockfrac(
      {"bench", (test::source_dir() / "scenarios" / "fast" / "rectangle_fast.toml").string(),
       "--steps", "20", "--set", "run.threads=1"});
  ASSERT_EQ(r.code, exit_ok) << r.err;
  EXPECT_NE(r.out.find("rectangle_fast: 650 particles, 20 steps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("particle-steps/s"), std::string::npos);
  for (const char* stage : {"predict", "neighbours", "pair sums", "material", "time step"})
    EXPECT_NE(r.out.find("  " + std::string(stage) + " "), std::string::npos) << stage;
}

TEST(MaterialPointCommand, PrintsOneRowPerIncrementAndRejectsBadOptions) {
  const CliResult r =
      rockfrac({"material-point", "--mineral", "quartz", "--path", "uniaxial_tension",
                "--final-strain", "0.001", "--increments", "10"});
  ASSERT_EQ(r.code, exit_ok) << r.err;
  // the header and increments 0..10
  EXPECT_EQ(line_count(r.out), 12u);
  EXPECT_EQ(r.out.rfind("increment,exx,eyy,exy,sxx_Pa", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\n0,0,0,0,0,0,0,"), std::string::npos) << r.out;

  ScratchDir dir;
  const fs::path file = dir.path() / "mp.csv";
  EXPECT_EQ(rockfrac({"material-point", "--path", "pure_shear", "--increments", "5", "--out",
                      file.string(), "--set", "minerals.feldspar.tensile_strength=12 MPa"})
                .code,
            exit_ok);
  EXPECT_EQ(line_count(test::read_text(file)), 7u);

  const CliResult bad = rockfrac({"material-point", "--increments", "zero"});
  EXPECT_EQ(bad.code, exit_usage);
  EXPECT_NE(bad.err.find("--increments zero: expected a number"), std::string::npos) << bad.err;
  const CliResult unknown = rockfrac({"material-point", "--mineral", "mica"});
  EXPECT_EQ(unknown.code, exit_usage);
  EXPECT_NE(unknown.err.find("--mineral mica: not a mineral of the table"), std::string::npos);
  EXPECT_EQ(rockfrac({"material-point", "--help"}).code, exit_ok);
}

// Two short elastic runs at 50 and 100 /s, two at once; then the sweep again skips them.
TEST(SweepCommand, RunsEveryRunAndWritesTheStrengthsTable) {
  ScratchDir dir;
  test::write_resolved_scenario(dir, "base.toml", "brazilian_fast",
                                {"stop.nominal_strain=3e-4", "output.frame_strain_interval=1e-4"});
  const fs::path sweep = dir.write("rates.toml",
                                   "schema_version = 1\n[sweep]\nbase = \"base.toml\"\nrun_name = "
                                   "\"disc_{loading.strain_rate}\"\n"
                                   "[set]\noutput.animation = false\n"
                                   "[vary]\nloading.strain_rate = [\"50 /s\", \"100 /s\"]\n");
  const fs::path out = dir.path() / "sweep";
  const CliResult r = rockfrac({"sweep", sweep.string(), "--out", out.string(), "--jobs", "2"});
  ASSERT_EQ(r.code, exit_ok) << r.err << r.out;
  const auto rows = test::read_csv(out / "strengths.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][0], "run");
  EXPECT_EQ(rows[0][1], "loading.strain_rate");
  EXPECT_EQ(rows[0][2], "strain_rate_per_s");
  EXPECT_EQ(rows[1][0], "disc_50");
  EXPECT_EQ(rows[1][2], "50");
  EXPECT_EQ(rows[2][2], "100");
  const auto status = std::find(rows[0].begin(), rows[0].end(), "status") - rows[0].begin();
  ASSERT_LT(status, static_cast<long>(rows[0].size()));
  for (std::size_t i = 1; i < 3; ++i) {
    EXPECT_EQ(rows[i][status], "complete") << rows[i][0];
    EXPECT_GT(std::stod(rows[i][4]), 0.0);  // strength
  }
  // with --jobs 2 each run is single-threaded
  EXPECT_NE(test::read_text(out / "disc_50" / "scenario.toml").find("threads = 1"),
            std::string::npos);
  EXPECT_NE(test::read_text(out / "strengths.md").find("| disc_100 | 100 /s | 100 |"),
            std::string::npos)
      << test::read_text(out / "strengths.md");

  // again, one at a time (so with the scenario's thread count): both are complete already
  const CliResult again = rockfrac({"sweep", sweep.string(), "--out", out.string()});
  EXPECT_EQ(again.code, exit_ok);
  EXPECT_NE(again.out.find("skipped disc_50: complete"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("skipped disc_100: complete"), std::string::npos);
}

// `rockfrac calibrate` on the fast elastic block and disc (scenarios/fast/): E is fitted by the
// minerals' E scale, 64 GPa from the block's 20-50 % slope of about 69 GPa (homogeneous
// feldspar) in one undamped step; then the command again resumes: both iterations are skipped.
TEST(CalibrateCommand, FitsTheModulusWritesTheReportAndResumes) {
  ScratchDir dir;
  const fs::path fast = test::source_dir() / "scenarios" / "fast";
  const fs::path targets = dir.write(
      "fast_targets.toml",
      "schema_version = 1\n[calibration]\nucs = \"" + (fast / "ucs_fast.toml").string() +
          "\"\nbrazilian = \"" + (fast / "brazilian_fast.toml").string() +
          "\"\nmax_iterations = 3\ndamping = 1\n"
          "[set]\nstop.nominal_strain = 5e-4\noutput.animation = false\noutput.fields = [\"damage\"]\n"
          "[targets.youngs_modulus]\nvalue = \"64 GPa\"\nrelative_tolerance = 0.01\n"
          "[parameters.youngs_modulus_scale]\ntarget = \"youngs_modulus\"\nstart = 1\n"
          "min = 0.5\nmax = 1.5\n");
  const fs::path out = dir.path() / "calibration";
  const CliResult r = rockfrac({"calibrate", targets.string(), "--out", out.string()});
  ASSERT_EQ(r.code, exit_ok) << r.err << r.out;
  EXPECT_NE(r.out.find("Converged at iteration 2"), std::string::npos) << r.out;
  const auto rows = test::read_csv(out / "iterations.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][1], "youngs_modulus_scale");
  EXPECT_EQ(rows[0][5], "youngs_modulus_Pa");
  EXPECT_EQ(rows[1][1], "1");
  const double e1 = std::stod(rows[1][5]), e2 = std::stod(rows[2][5]);
  EXPECT_NEAR(e1 / 69e9, 1.0, 0.1);  // the slope of the elastic feldspar block
  EXPECT_NEAR(e2 / 64e9, 1.0, 0.01);
  EXPECT_NEAR(std::stod(rows[2][1]), 64e9 / e1, 1e-9);  // one step: scale = 64 / E_1
  EXPECT_EQ(rows[2][8], "1");                            // youngs_modulus_within
  EXPECT_TRUE(rows[1][6].empty());                       // ucs is not a target here
  const std::string report = test::read_text(out / "report.md");
  EXPECT_NE(report.find("| youngs_modulus | 64 GPa | 0.64 GPa |"), std::string::npos) << report;
  EXPECT_NE(report.find("| 2 | "), std::string::npos) << report;
  // granite.toml: the second iteration's minerals, an include a scenario can use
  const fs::path granite = out / "granite.toml";
  const LoadedScenario s = load_scenario(fast / "ucs_fast.toml");
  const fs::path with = dir.write("with.toml", "schema_version = 1\ninclude = [\"" +
                                                   (fast / "ucs_fast.toml").string() + "\", \"" +
                                                   granite.string() + "\"]\n");
  const LoadedScenario calibrated = load_scenario(with);
  EXPECT_NEAR(calibrated.config.simulation.minerals[0].youngs_modulus /
                  s.config.simulation.minerals[0].youngs_modulus,
              std::stod(rows[2][1]), 1e-12);
  // again: the same levers, every run complete already
  const CliResult again = rockfrac({"calibrate", targets.string(), "--out", out.string()});
  EXPECT_EQ(again.code, exit_ok) << again.err;
  EXPECT_NE(again.out.find("skipped ucs: complete"), std::string::npos) << again.out;
  EXPECT_EQ(again.out.find("started "), std::string::npos) << again.out;
  EXPECT_EQ(test::read_csv(out / "iterations.csv"), rows);
}

// The report of a small study (tests/app/data/report_*_sweep.toml: a reference at 4 /s and two
// dynamic rates per test, dx = 2 mm): every table and figure, both DIF normalisations.
TEST(ReportCommand, MakesEveryTableAndFigureOfASmallStudy) {
  ScratchDir dir;
  for (const std::string kind : {"brazilian", "ucs"}) {
    const fs::path sweep = test::source_dir() / "tests/app/data" / ("report_" + kind + "_sweep.toml");
    const CliResult r = rockfrac({"sweep", sweep.string(), "--out", (dir.path() / kind).string(),
                                  "--jobs", "2"});
    ASSERT_EQ(r.code, exit_ok) << r.err << r.out;
  }
  const fs::path experiments =
      test::source_dir() / "data/experiments/granite_dynamic_tensile.csv";
  const CliResult r = rockfrac({"report", dir.path().string(), "--experiments", experiments.string()});
  ASSERT_EQ(r.code, exit_ok) << r.err << r.out;
  EXPECT_NE(r.out.find("2 tests, 9 figures"), std::string::npos) << r.out;
  const fs::path report = dir.path() / "report";
  for (const char* png : {"fig06_brazilian_force_displacement", "fig07_brazilian_fracture_process",
                          "fig09_brazilian_failure_patterns", "fig10_ucs_stress_strain",
                          "fig11_ucs_fracture_process", "fig12_ucs_all_curves",
                          "fig13_ucs_failure_patterns", "fig14_dif", "fragments"}) {
    const render::Image image = render::read_png((report / (std::string(png) + ".png")).string());
    EXPECT_GT(image.width, 600) << png;
    EXPECT_NE(test::read_text(report / "README.md").find(std::string(png) + ".png"),
              std::string::npos) << png;
  }
  // strengths.csv: the reference first in each test, DIF 1 at each normalising run
  const auto rows = test::read_csv(report / "strengths.csv");
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0][8], "dif_by_lowest");
  EXPECT_EQ(rows[0][9], "dif_by_reference");
  for (std::size_t i : {1u, 4u}) {
    EXPECT_EQ(rows[i][3], "true") << rows[i][1];   // 4 /s is a tenth of 40 /s: the reference
    EXPECT_EQ(rows[i][9], "1.0000") << rows[i][1];
    EXPECT_EQ(rows[i + 1][3], "false");
    EXPECT_EQ(rows[i + 1][8], "1.0000") << rows[i + 1][1];  // the lowest dynamic rate
    EXPECT_GT(std::stod(rows[i + 2][8]), 1.0);  // 400 /s is stronger than 40 /s
  }
  // the sequence tiles: 5 frames of each dynamic run, cut to the specimen
  int tiles = 0;
  for (const auto& entry : fs::directory_iterator(report / "tiles")) tiles += entry.is_regular_file();
  EXPECT_GE(tiles, 4 * 5);
  const std::string checks = test::read_text(report / "checks.md");
  for (const char* id : {"| 2-brazilian |", "| 3a |", "| 3b |", "| 4-ucs |", "| 5-brazilian |",
                         "| 6-ucs |"})
    EXPECT_NE(checks.find(id), std::string::npos) << id << "\n" << checks;
  EXPECT_TRUE(fs::exists(report / "figures" / "fig14_dif.gp"));
  EXPECT_TRUE(fs::exists(report / "fragments.csv"));

  // A study assembled from links to runs made elsewhere reports the same runs.
  const fs::path linked = dir.path() / "linked";
  fs::create_directories(linked);
  for (const char* kind : {"brazilian", "ucs"})
    fs::create_directory_symlink(dir.path() / kind, linked / kind);
  const CliResult again = rockfrac({"report", linked.string()});
  ASSERT_EQ(again.code, exit_ok) << again.err << again.out;
  EXPECT_NE(again.out.find("2 tests, 9 figures"), std::string::npos) << again.out;
}

// An ensemble (issue 15): the block at dx = 2 mm, 3 seeds x 2 rates; the report aggregates the
// seeds per rate (app/study/ensemble_report.h) and keeps the first seed's own figures.
TEST(ReportCommand, AggregatesAnEnsembleOverSeeds) {
  ScratchDir dir;
  const fs::path sweep = dir.write(
      "ensemble.toml",
      "schema_version = 1\n[sweep]\nbase = \"" +
          (test::source_dir() / "scenarios/base/compression_block.toml").string() +
          "\"\nrun_name = \"ucs_{loading.strain_rate}_seed{polycrystal.seed}\"\n[set]\n"
          "lattice.spacing = \"2 mm\"\noutput.image_width = 400\noutput.image_height = 400\n"
          "output.frame_strain_interval = 2e-4\noutput.animation = false\n"
          "stop.nominal_strain = 0.02\n[vary]\nloading.strain_rate = [\"40 /s\", \"400 /s\"]\n"
          "polycrystal.seed = [1, 2, 3]\n");
  const CliResult run = rockfrac({"sweep", sweep.string(), "--out", (dir.path() / "ucs").string(),
                                  "--jobs", "2"});
  ASSERT_EQ(run.code, exit_ok) << run.err << run.out;
  const CliResult r = rockfrac({"report", dir.path().string()});
  ASSERT_EQ(r.code, exit_ok) << r.err << r.out;
  EXPECT_NE(r.out.find("an ensemble of 3 seeds, 2 rows"), std::string::npos) << r.out;
  const fs::path report = dir.path() / "report";
  const auto rows = test::read_csv(report / "strengths.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][4], "strength_Pa_mean");
  for (std::size_t i : {1u, 2u}) {
    EXPECT_EQ(rows[i][3], "3") << "seeds";
    const double mean = std::stod(rows[i][4]), low = std::stod(rows[i][6]), high = std::stod(rows[i][7]);
    EXPECT_GT(std::stod(rows[i][5]), 0.0) << "the seeds give different strengths";
    EXPECT_LT(low, mean);
    EXPECT_NEAR(high - mean, mean - low, 1e-6 * mean);
  }
  EXPECT_EQ(test::read_csv(report / "runs.csv").size(), 7u);
  for (const char* png : {"fig14_dif_ensemble", "fig10_ucs_curves_ensemble",
                          "seed_1/fig10_ucs_stress_strain"}) {
    const render::Image image = render::read_png((report / (std::string(png) + ".png")).string());
    EXPECT_GT(image.width, 600) << png;
  }
  EXPECT_NE(test::read_text(report / "checks.md").find("of 3 seeds]"), std::string::npos);
}

TEST(ReportCommand, RefusesAFolderWithoutRunsNamingIt) {
  ScratchDir dir;
  const CliResult none = rockfrac({"report", (dir.path() / "nothing").string()});
  EXPECT_EQ(none.code, exit_usage);
  EXPECT_NE(none.err.find("nothing: no such folder"), std::string::npos) << none.err;
  const CliResult empty = rockfrac({"report", dir.path().string()});
  EXPECT_EQ(empty.code, exit_usage);
  EXPECT_NE(empty.err.find("no run folders (summary.json)"), std::string::npos) << empty.err;
}

}  // namespace
}  // namespace rockfrac::app
