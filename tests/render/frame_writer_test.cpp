#include "render/frame_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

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

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A frame large enough to take the encoder some time (so that workers overlap), with content
// that depends on k.
Image large_frame(int k) {
  Image image(320, 200);
  for (int row = 0; row < image.height; ++row)
    for (int column = 0; column < image.width; ++column)
      image.set_pixel(column, row,
                      {static_cast<std::uint8_t>(column / 8 + k), static_cast<std::uint8_t>(row),
                       static_cast<std::uint8_t>((column * row + k * 31) % 251)});
  return image;
}

// Each case runs with the caller's thread only (0 workers), one worker and a pool of three.
class FrameWriterPool : public ::testing::TestWithParam<std::size_t> {};

INSTANTIATE_TEST_SUITE_P(Workers, FrameWriterPool, ::testing::Values(0u, 1u, 3u));

// 12 frames through a queue of 2: submit blocks when full, flush waits, every frame is on
// disk with its own content afterwards.
TEST_P(FrameWriterPool, WritesEveryFrameInFull) {
  const auto folder = test::scratch_folder();
  AsyncFrameWriter writer(2, GetParam());
  EXPECT_EQ(writer.workers(), GetParam());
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

// `then` gets each frame's file bytes once the file is written, before flush() returns; a
// frame that fails is not handed on.
TEST_P(FrameWriterPool, HandsOnTheBytesOfEachFileWritten) {
  const auto folder = test::scratch_folder();
  AsyncFrameWriter writer(2, GetParam());
  std::mutex mutex;
  std::vector<std::string> handed(6);
  std::vector<int> calls(6, 0);
  for (int k = 0; k < 6; ++k) {
    const auto path = k == 3 ? folder / "missing_dir" / "x.png" : folder / frame_name("h", k);
    writer.submit(path.string(), large_frame(k), [&, k](std::string png) {
      const std::lock_guard lock(mutex);
      handed[k] = std::move(png);
      ++calls[k];
    });
  }
  EXPECT_THROW(writer.flush(), std::runtime_error);  // frame 3's folder does not exist
  for (int k = 0; k < 6; ++k) {
    if (k == 3) {
      EXPECT_EQ(calls[k], 0);
      continue;
    }
    EXPECT_EQ(calls[k], 1) << "frame " << k;
    EXPECT_EQ(handed[k], file_bytes(folder / frame_name("h", k))) << "frame " << k;
  }
}

// The pool writes the same files, byte for byte, as one worker.
TEST_P(FrameWriterPool, GivesTheBytesOfOneWorker) {
  const auto folder = test::scratch_folder();
  const auto one_folder = folder / "one";
  const auto pool_folder = folder / "pool";
  std::filesystem::create_directories(one_folder);
  std::filesystem::create_directories(pool_folder);
  {
    AsyncFrameWriter one(4, 1);
    AsyncFrameWriter pool(4, GetParam());
    for (int k = 0; k < 16; ++k) {
      one.submit((one_folder / frame_name("b", k)).string(), large_frame(k));
      pool.submit((pool_folder / frame_name("b", k)).string(), large_frame(k));
    }
    one.flush();
    pool.flush();
  }
  for (int k = 0; k < 16; ++k) {
    const std::string expected = file_bytes(one_folder / frame_name("b", k));
    ASSERT_GT(expected.size(), 1000u) << "frame " << k;
    EXPECT_TRUE(file_bytes(pool_folder / frame_name("b", k)) == expected) << "frame " << k;
  }
}

// A failing frame is reported by flush() with its file name; later frames are still written.
// With two failures the earlier submitted one is reported, whichever worker finished first.
TEST_P(FrameWriterPool, FlushReportsTheFailedFile) {
  const auto folder = test::scratch_folder();
  AsyncFrameWriter writer(4, GetParam());
  writer.submit((folder / "missing_dir" / "x.png").string(), numbered(1));
  writer.submit((folder / "ok.png").string(), numbered(2));
  writer.submit((folder / "missing_dir" / "y.png").string(), numbered(3));
  try {
    writer.flush();
    FAIL() << "flush did not throw";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find((folder / "missing_dir" / "x.png").string()), std::string::npos)
        << message;
  }
  EXPECT_TRUE(std::filesystem::exists(folder / "ok.png"));
  EXPECT_NO_THROW(writer.flush());  // the error is reported once
}

// The destructor finishes queued frames (a run that stops without a flush loses none).
TEST_P(FrameWriterPool, DestructorDrainsTheQueue) {
  const auto folder = test::scratch_folder();
  {
    AsyncFrameWriter writer(8, GetParam());
    for (int k = 0; k < 5; ++k) {
      writer.submit((folder / frame_name("d", k)).string(), large_frame(k));
    }
  }
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(read_png((folder / frame_name("d", k)).string()).rgb, large_frame(k).rgb)
        << "frame " << k;
  }
}

}  // namespace
}  // namespace rockfrac::render
