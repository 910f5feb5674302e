// `rockfrac run` end to end, through the real executable: the small Brazilian disc
// (1976 particles, homogeneous feldspar, UTSS damage) until the force falls after the peak,
// with frames, overlay, VTK and animations. Checks what a user's scripts rely on: the frame
// files, the columns of curves.csv, the keys of summary.json, the animation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "app/run/curves.h"
#include "app/run/run_loop.h"
#include "render/png_io.h"
#include "tests/app/support/run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

// The probes of every step (the strength) against the rows of the curves, and the formula.
void expect_strength_from_every_step(const nlohmann::json& summary,
                                     const std::vector<std::vector<std::string>>& rows) {
  double max_row_force = 0;
  for (std::size_t r = 1; r < rows.size(); ++r)
    max_row_force = std::max(max_row_force, std::stod(rows[r][5]));
  const double peak = summary["peak_force_N_per_m"].get<double>();
  // rows sample 10 steps per frame: the every-step peak is at least their maximum
  EXPECT_GE(peak, max_row_force);
  // and within 5 % of it: rows come every ~30 steps of a peak that builds over ~1600
  EXPECT_GT(max_row_force, 0.95 * peak);
  // Eq. 8: sigma_t = 2 P / (pi D), D = 50 mm, to rounding (1e-12)
  const double d = summary["loaded_width_m"].get<double>();
  EXPECT_NEAR(d, 0.05, 1e-12);
  EXPECT_NEAR(summary["strength_Pa"].get<double>(), 2 * peak / (std::numbers::pi * d),
              1e-12 * peak);
}

TEST(RunEndToEnd, SmallDiscWritesFramesCurvesSummaryAndAnimation) {
  ScratchDir dir;
  const fs::path scenario = test::write_resolved_scenario(
      dir, "e2e.toml", "brazilian_fast",
      {"solver.material=utss_damage", "stop.nominal_strain=3e-3", "output.overlay=true",
       "output.image_width=480", "output.image_height=400", "output.vtk_every=3", "run.threads=1"});
  const fs::path run = dir.path() / "run";
  const test::ExeResult r =
      test::run_executable({"run", scenario.string(), "--out", run.string()}, dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(run / "summary.json"));

  // summary.json: every documented key is there
  for (const char* key : {"scenario",
                          "test",
                          "strain_rate_per_s",
                          "particles",
                          "steps",
                          "dt_s",
                          "peak_force_N_per_m",
                          "strength_Pa",
                          "time_of_peak_s",
                          "first_crack_time_s",
                          "first_crack_fraction_of_peak",
                          "wall_seconds",
                          "particle_steps_per_second",
                          "version",
                          "config",
                          "config_toml",
                          "mean_pressure_at_peak_Pa",
                          "nominal_strain_at_peak",
                          "fragments",
                          "state_hash",
                          "stop_reason",
                          "status"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["scenario"], "brazilian_fast");
  EXPECT_EQ(summary["test"], "brazilian");
  EXPECT_EQ(summary["status"], "complete");
  // the disc splits: the force falls below 0.2 of its peak before the 3e-3 strain stop
  EXPECT_EQ(summary["stop_reason"], "post_peak_fraction");
  EXPECT_EQ(summary["particles"], 1976);
  EXPECT_EQ(summary["config"]["solver.material"], "utss_damage");
  EXPECT_EQ(summary["state_hash"].get<std::string>().size(), 16u);
  // a pipeline check, not a physics test: a homogeneous disc of sigma_t = 10 MPa splits at a
  // Brazilian strength near sigma_t (30 % either way)
  EXPECT_NEAR(summary["strength_Pa"].get<double>() / 10e6, 1.0, 0.3);
  // the crack shows near the peak: from half the peak force on the way up to the peak on
  // the way down
  const double fraction = summary["first_crack_fraction_of_peak"].get<double>();
  EXPECT_GT(fraction, 0.2);
  EXPECT_LE(fraction, 1.0);
  EXPECT_GE(summary["fragments"]["count"].get<int>(), 1);

  // curves.csv: the fixed columns, complete rows of numbers, at least one per frame
  const auto rows = test::read_csv(run / "curves.csv");
  ASSERT_GE(rows.size(), 2u);
  const std::vector<std::string> fixed = {"time_s",
                                          "platen_displacement_m",
                                          "nominal_strain",
                                          "force_top_N_per_m",
                                          "force_bottom_N_per_m",
                                          "force_avg_N_per_m",
                                          "stress_avg_Pa",
                                          "mean_pressure_Pa",
                                          "damaged_fraction",
                                          "kinetic_energy_J_per_m"};
  EXPECT_EQ(std::vector<std::string>(rows[0].begin(), rows[0].begin() + 10), fixed);
  EXPECT_EQ(rows[0], curve_columns());
  const int frames = summary["frames"].get<int>();
  EXPECT_GE(rows.size() - 1, static_cast<std::size_t>(frames));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size()) << "row " << i;
    for (const std::string& cell : rows[i]) EXPECT_TRUE(std::isfinite(std::stod(cell))) << cell;
  }
  expect_strength_from_every_step(summary, rows);

  // frames: one sequence per field, every file a 480 x 400 PNG
  ASSERT_GE(frames, 5);
  for (const char* field : {"damage", "syy"})
    for (int k = 0; k < frames; ++k) {
      const render::Image image = render::read_png(frame_path(run, field, k).string());
      EXPECT_EQ(image.width, 480);
      EXPECT_EQ(image.height, 400);
    }
  EXPECT_FALSE(fs::exists(frame_path(run, "damage", frames)));

  // VTK every 3 frames, indexed by states.pvd
  const std::string pvd = test::read_text(run / "states.pvd");
  for (int k = 0; k < frames; k += 3) {
    char name[32];
    std::snprintf(name, sizeof name, "vtk/state_%05d.vtu", k);
    EXPECT_NE(pvd.find(name), std::string::npos) << name;
    EXPECT_NE(test::read_text(run / name).find("NumberOfPoints=\"1976\""), std::string::npos);
  }

  // the animations, when ffmpeg is installed (it is on the project machines)
  if (std::system("ffmpeg -version > /dev/null 2>&1") == 0) {
    for (const char* file : {"animation.mp4", "animation.gif", "animation_syy.mp4"})
      EXPECT_GT(fs::file_size(run / file), 1000u) << file;
    const fs::path probe = dir.path() / "probe.txt";
    const std::string command =
        "ffprobe -v error -count_frames -select_streams v:0 "
        "-show_entries stream=nb_read_frames,width,height -of csv=p=0 " +
        (run / "animation.mp4").string() + " > " + probe.string();
    ASSERT_EQ(std::system(command.c_str()), 0);
    EXPECT_EQ(test::read_text(probe), "480,400," + std::to_string(frames) + "\n");
  } else {
    EXPECT_NE(r.err.find("ffmpeg is not installed"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(test::temporary_files(run).empty());

  // drawing never touches the state: without frames the run ends in the same state, bit
  // for bit
  const fs::path headless = dir.path() / "headless";
  ASSERT_EQ(test::run_executable(
                {"run", scenario.string(), "--out", headless.string(), "--no-render"}, dir.path())
                .code,
            0);
  const nlohmann::json plain = nlohmann::json::parse(test::read_text(headless / "summary.json"));
  EXPECT_EQ(plain["state_hash"], summary["state_hash"]);
  EXPECT_FALSE(fs::exists(headless / "frames"));
}

}  // namespace
}  // namespace rockfrac::app
