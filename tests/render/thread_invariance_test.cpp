// Frames do not depend on llvmpipe's thread count. LP_NUM_THREADS is read when a process
// makes its first GL context, so each setting runs rockfrac_render_snapshot in a child
// process, which also reports how many llvmpipe threads it really had.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/render/render_test_files.h"

namespace rockfrac::render {
namespace {

struct Snapshot {
  std::string png_bytes;
  std::string output;
  int status = -1;
};

Snapshot snapshot(const std::string& scene, int threads, const std::filesystem::path& png) {
  const std::string command = "LP_NUM_THREADS=" + std::to_string(threads) +
                              " MESA_SHADER_CACHE_DISABLE=true '" ROCKFRAC_SNAPSHOT_EXE "' " +
                              scene + " '" + png.string() + "' 2>&1";
  Snapshot s;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return s;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) s.output += buffer;
  s.status = pclose(pipe);
  std::ifstream in(png, std::ios::binary);
  s.png_bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return s;
}

// Byte-identical PNGs with 1 and 2 rasterizer threads, for a field scene and for the overlay
// scene (ImGui's triangles are binned differently with more threads).
TEST(ThreadInvariance, PngBytesDoNotDependOnLlvmpipeThreads) {
  const auto folder = test::scratch_folder();
  for (const std::string scene : {"minerals", "overlay"}) {
    const Snapshot one = snapshot(scene, 1, folder / (scene + "_1.png"));
    const Snapshot two = snapshot(scene, 2, folder / (scene + "_2.png"));
    ASSERT_EQ(one.status, 0) << one.output;
    ASSERT_EQ(two.status, 0) << two.output;
    // the setting took effect: one and two llvmpipe-<k> threads
    EXPECT_NE(one.output.find("llvmpipe_threads=1"), std::string::npos) << one.output;
    EXPECT_NE(two.output.find("llvmpipe_threads=2"), std::string::npos) << two.output;
    ASSERT_GT(one.png_bytes.size(), 1000u);
    EXPECT_TRUE(one.png_bytes == two.png_bytes) << scene << ": PNGs differ";
  }
}

}  // namespace
}  // namespace rockfrac::render
