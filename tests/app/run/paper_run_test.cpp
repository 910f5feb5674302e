// The README's main job at the paper's resolution (label long, ~40 s on two cores): the
// default Brazilian disc through the real executable, as `bash scripts/quickstart.sh` runs it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/run/run_loop.h"
#include "render/png_io.h"
#include "tests/app/support/run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;

TEST(PaperRun, DefaultBrazilianDiscSplitsAndIsAnimated) {
  test::ScratchDir dir;
  const fs::path run = dir.path() / "brazilian";
  const test::ExeResult r =
      test::run_executable({"run", (test::source_dir() / "scenarios" / "brazilian.toml").string(),
                            "--out", run.string()},
                           dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(test::read_text(run / "summary.json"));
  // The default square lattice's disc: the paper's count (docs/specimen.md §7; the hexagonal
  // lattice gives 12277, docs/discretisation.md).
  EXPECT_EQ(s["particles"], 12281);
  EXPECT_EQ(s["status"], "complete");
  // the disc fails: a post-peak criterion (force below 0.1 of the peak, or 3 x the strain of
  // the peak: docs/usage.md "Stop criteria") ends it long before the 6e-3 strain stop
  const std::string stop = s["stop_reason"];
  EXPECT_TRUE(stop == "post_peak_fraction" || stop == "post_peak_strain") << stop;
  EXPECT_LT(s["nominal_strain_at_peak"].get<double>(), 2e-3);
  EXPECT_TRUE(s["first_crack_time_s"].is_number());
  // split in two (at least): fragments of 10 particles or more
  EXPECT_GE(s["fragments"]["count"].get<int>(), 2);
  // a frame every 2e-5 strain (scenarios/base/granite.toml): dozens of frames, 1024 x 1024
  const int frames = s["frames"].get<int>();
  EXPECT_GE(frames, 20);
  for (const char* field : {"damage", "mineral"}) {
    const render::Image last = render::read_png(frame_path(run, field, frames - 1).string());
    EXPECT_EQ(last.width, 1024);
    EXPECT_EQ(last.height, 1024);
  }
  if (std::system("ffmpeg -version > /dev/null 2>&1") == 0) {
    EXPECT_GT(fs::file_size(run / "animation.mp4"), 10000u);
  }
  EXPECT_TRUE(test::temporary_files(run).empty());
}

}  // namespace
}  // namespace rockfrac::app
