// Golden images (style-anchors.md R13): the test scenes against tests/golden/<scene>.png.
//
// Tolerance: a pixel differs when a channel is more than 2 levels off, and at most 0.05 % of
// the pixels may differ. On the recorded renderer frames are byte-identical (tooling.md
// section 2), so this slack is for a rebuilt Mesa of the same version; it is far below what
// a changed colour map gives (see PerturbedColourMapFails). When GL_RENDERER or GL_VERSION
// differs from tests/golden/renderer.txt the comparison is skipped with a message, never
// failed: another llvmpipe may round differently.
//
// Regenerate (after an intended change, then look at the PNGs):
//   cmake --build build --target update_goldens
// which runs this test with ROCKFRAC_UPDATE_GOLDENS=1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "render/colormap.h"
#include "render/image_diff.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "tests/render/render_scenes.h"

namespace rockfrac::render {
namespace {

constexpr DiffTolerance kGoldenTolerance{2, 0.0005};

std::filesystem::path golden_folder() {
  const char* source = std::getenv("ROCKFRAC_SOURCE_DIR");
  return std::filesystem::path(source != nullptr ? source : ".") / "tests" / "golden";
}

bool updating() {
  const char* flag = std::getenv("ROCKFRAC_UPDATE_GOLDENS");
  return flag != nullptr && std::string(flag) == "1";
}

std::string renderer_record(const GlInfo& info) {
  return "GL_RENDERER=" + info.renderer + "\nGL_VERSION=" + info.version + "\n";
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Image render_scene(const test::Scene& scene, GlInfo* info = nullptr) {
  Renderer renderer(scene.width, scene.height);
  if (info != nullptr) *info = renderer.gl_info();
  return renderer.render(scene.view, scene.overlay ? &*scene.overlay : nullptr);
}

// Empty when the goldens apply here; otherwise why not.
std::string renderer_mismatch() {
  GlInfo info;
  Renderer probe(8, 8);
  info = probe.gl_info();
  const std::filesystem::path record = golden_folder() / "renderer.txt";
  if (!std::filesystem::exists(record)) return "";  // missing goldens fail below, loudly
  const std::string recorded = read_text(record);
  if (recorded == renderer_record(info)) return "";
  return "goldens were made with\n" + recorded + "but this machine has\n" + renderer_record(info) +
         "regenerate with `cmake --build build --target update_goldens` to compare here";
}

// Writes actual, expected and diff PNGs next to the test for a person to look at.
void keep_failure_images(const std::string& name, const Image& actual, const Image& expected) {
  const std::filesystem::path folder = std::filesystem::current_path() / "golden_failures";
  std::filesystem::create_directories(folder);
  Image picture;
  diff_images(actual, expected, kGoldenTolerance, &picture);
  write_png((folder / (name + "_actual.png")).string(), actual);
  write_png((folder / (name + "_expected.png")).string(), expected);
  write_png((folder / (name + "_diff.png")).string(), picture);
  std::printf("golden %s: images kept in %s\n", name.c_str(), folder.c_str());
}

TEST(Golden, MatchesStoredImage) {
  if (updating()) {
    GlInfo info;
    for (const test::Scene& scene : test::golden_scenes()) {
      write_png((golden_folder() / (scene.name + ".png")).string(), render_scene(scene, &info));
    }
    std::ofstream(golden_folder() / "renderer.txt") << renderer_record(info);
    std::printf("goldens rewritten in %s\n", golden_folder().c_str());
    return;
  }
  const std::string mismatch = renderer_mismatch();
  if (!mismatch.empty()) GTEST_SKIP() << mismatch;
  for (const test::Scene& scene : test::golden_scenes()) {
    const std::string path = (golden_folder() / (scene.name + ".png")).string();
    ASSERT_TRUE(std::filesystem::exists(path))
        << path << " is missing: run `cmake --build build --target update_goldens`";
    const Image expected = read_png(path);
    const Image actual = render_scene(scene);
    const DiffStats stats = diff_images(actual, expected, kGoldenTolerance);
    EXPECT_TRUE(stats.within) << scene.name << ": " << describe(stats);
    if (!stats.within) keep_failure_images(scene.name, actual, expected);
  }
}

// The goldens catch a changed colour map: viridis with 3 levels added to every red value
// (just beyond the 2-level tolerance) must fail against the stored gap image.
TEST(Golden, PerturbedColourMapFails) {
  if (updating()) GTEST_SKIP() << "updating goldens";
  const std::string mismatch = renderer_mismatch();
  if (!mismatch.empty()) GTEST_SKIP() << mismatch;
  test::Scene scene = test::gap_scene();
  for (Rgb8 c : colormap_table(ColorMap::viridis)) {
    c.r = static_cast<std::uint8_t>(std::min(255, c.r + 3));
    scene.view.scalar.custom_table.push_back(c);
  }
  const Image expected = read_png((golden_folder() / "gap.png").string());
  const DiffStats stats = diff_images(render_scene(scene), expected, kGoldenTolerance);
  EXPECT_FALSE(stats.within) << describe(stats);
  EXPECT_EQ(stats.max_channel_difference, 3);
  // the specimen and the colour-bar strip are a few percent of the frame
  EXPECT_GT(stats.differing_fraction, 0.02) << describe(stats);
}

}  // namespace
}  // namespace rockfrac::render
