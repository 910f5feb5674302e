#include "render/png_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tests/render/render_test_files.h"

namespace rockfrac::render {
namespace {

Image pattern(int w, int h) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) {
    image.rgb[i] = static_cast<std::uint8_t>((i * 37) % 251);
  }
  return image;
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Lossless round trip, row order kept (row 0 is the top row of the file).
TEST(PngIo, RoundTripIsExact) {
  const auto folder = test::scratch_folder();
  const Image image = pattern(33, 17);
  write_png((folder / "a.png").string(), image);
  const Image back = read_png((folder / "a.png").string());
  EXPECT_EQ(back.width, 33);
  EXPECT_EQ(back.height, 17);
  EXPECT_EQ(back.rgb, image.rgb);
}

// libpng writes no time chunk: the same image gives the same bytes.
TEST(PngIo, SameImageGivesSameBytes) {
  const auto folder = test::scratch_folder();
  write_png((folder / "a.png").string(), pattern(40, 30));
  write_png((folder / "b.png").string(), pattern(40, 30));
  EXPECT_EQ(file_bytes(folder / "a.png"), file_bytes(folder / "b.png"));
}

// The temporary file is renamed away: only the target remains in the folder.
TEST(PngIo, WriteLeavesNoTemporaryFile) {
  const auto folder = test::scratch_folder();
  write_png((folder / "frame.png").string(), pattern(8, 8));
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    EXPECT_EQ(entry.path().filename(), "frame.png");
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(PngIo, ErrorsNameTheFile) {
  const auto folder = test::scratch_folder();
  const std::string missing = (folder / "missing.png").string();
  try {
    read_png(missing);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string text = (folder / "text.png").string();
  std::ofstream(text) << "not a png";
  EXPECT_THROW(read_png(text), std::runtime_error);
  EXPECT_THROW(write_png((folder / "no_such_dir" / "a.png").string(), pattern(2, 2)),
               std::runtime_error);
}

}  // namespace
}  // namespace rockfrac::render
