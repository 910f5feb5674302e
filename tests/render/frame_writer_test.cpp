#include "render/frame_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "render/png_io.h"
#include "tests/render/render_test_files.h"

namespace rockfrac::render {
namespace {

// "<prefix><k>.png", appended piecewise: `"f" + std::to_string(k)` trips a false -Wrestrict
// in g++ 12 (GCC bug 105329).
std::string frame_name(const char* prefix, int k) {
  std::string name = prefix;
  name += std::to_string(k);
  name += ".png";
  return name;
}

Image numbered(int k) {
  Image image(16, 9);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) {
    image.rgb[i] = static_cast<std::uint8_t>(k * 11 + i);
  }
  return image;
}

// 12 frames through a queue of 2: submit blocks when full, flush waits, every frame is on
// disk with its own content afterwards.
TEST(AsyncFrameWriter, WritesEveryFrameInFull) {
  const auto folder = test::scratch_folder();
  AsyncFrameWriter writer(2);
  for (int k = 0; k < 12; ++k) {
    writer.submit((folder / frame_name("f", k)).string(), numbered(k));
  }
  writer.flush();
  EXPECT_EQ(writer.frames_written(), 12u);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(read_png((folder / frame_name("f", k)).string()).rgb,
              numbered(k).rgb)
        << "frame " << k;
  }
}

// A failing frame is reported by flush() with its file name; later frames are still written.
TEST(AsyncFrameWriter, FlushReportsTheFailedFile) {
  const auto folder = test::scratch_folder();
  AsyncFrameWriter writer;
  const std::string bad = (folder / "missing_dir" / "x.png").string();
  writer.submit(bad, numbered(1));
  writer.submit((folder / "ok.png").string(), numbered(2));
  try {
    writer.flush();
    FAIL() << "flush did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.png"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::exists(folder / "ok.png"));
  EXPECT_NO_THROW(writer.flush());  // the error is reported once
}

// The destructor finishes queued frames.
TEST(AsyncFrameWriter, DestructorDrainsTheQueue) {
  const auto folder = test::scratch_folder();
  {
    AsyncFrameWriter writer(8);
    for (int k = 0; k < 5; ++k) {
      writer.submit((folder / frame_name("d", k)).string(), numbered(k));
    }
  }
  for (int k = 0; k < 5; ++k) {
    EXPECT_TRUE(std::filesystem::exists(folder / frame_name("d", k)));
  }
}

}  // namespace
}  // namespace rockfrac::render
