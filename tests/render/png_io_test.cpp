#include "render/png_io.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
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

// ------------------------------------------------------------ hostile files (issue 13)

std::string png_bytes(int w, int h) {
  const auto folder = test::scratch_folder();
  write_png((folder / "source.png").string(), pattern(w, h));
  return file_bytes(folder / "source.png");
}

std::string decode_error(const std::string& bytes) {
  try {
    decode_png({reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()});
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "decoded";
  return "";
}

void put_big_endian(std::string& bytes, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) bytes[at + k] = static_cast<char>(v >> (24 - 8 * k));
}

// IHDR (bytes 8..32 of every PNG) with other dimensions and a correct CRC: a header that
// lies about the size, as a hostile file would.
std::string with_dimensions(std::string bytes, std::uint32_t w, std::uint32_t h) {
  put_big_endian(bytes, 16, w);
  put_big_endian(bytes, 20, h);
  const auto crc = static_cast<std::uint32_t>(
      crc32(0, reinterpret_cast<const unsigned char*>(bytes.data() + 12), 17));
  put_big_endian(bytes, 29, crc);
  return bytes;
}

// 30000 x 30000 made `rockfrac diff` allocate 2.6 GB; now refused from the header.
TEST(PngIo, HugeHeaderDimensionsAreRefusedBeforeAllocation) {
  const std::string good = png_bytes(10, 10);
  std::string why = decode_error(with_dimensions(good, 30000, 30000));
  EXPECT_NE(why.find("claims 30000 x 30000 pixels; rockfrac reads at most 16384"),
            std::string::npos)
      << why;
  // within the caps, but far more pixels than its few hundred bytes of data can hold
  why = decode_error(with_dimensions(good, 8000, 8000));
  EXPECT_NE(why.find("claims 8000 x 8000 pixels (192008000 bytes of scanlines), more than its"),
            std::string::npos)
      << why;
  EXPECT_NE(decode_error(with_dimensions(good, 0, 10)).find("claims 0 x 10"), std::string::npos);
}

// Cut after the image data, before IEND, the file used to compare as a match.
TEST(PngIo, APngWithoutIendIsRefused) {
  const std::string good = png_bytes(10, 10);
  ASSERT_EQ(good.substr(good.size() - 8, 4), "IEND");
  const std::string why = decode_error(good.substr(0, good.size() - 12));
  EXPECT_NE(why.find("truncated PNG: the file ends at byte"), std::string::npos) << why;
  EXPECT_NE(why.find("without an IEND chunk"), std::string::npos) << why;
}

TEST(PngIo, EveryTruncationIsRefused) {
  const std::string good = png_bytes(12, 7);
  for (std::size_t n = 0; n < good.size(); ++n) decode_error(good.substr(0, n));
}

TEST(PngIo, ACorruptChunkIsRefused) {
  std::string bad = png_bytes(12, 7);
  bad[45] = static_cast<char>(bad[45] ^ 0x40);  // inside the IDAT data
  EXPECT_NE(decode_error(bad).find("CRC mismatch in chunk IDAT"), std::string::npos)
      << decode_error(bad);
}

TEST(PngIo, ReadErrorsNameTheFileAndTheProblem) {
  const auto folder = test::scratch_folder();
  const std::string good = png_bytes(10, 10);
  const std::string file = (folder / "no_iend.png").string();
  std::ofstream(file, std::ios::binary) << good.substr(0, good.size() - 12);
  try {
    read_png(file);
    FAIL() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).find(file + ": truncated PNG"), 0u) << e.what();
  }
  EXPECT_THROW(read_png(folder.string()), std::runtime_error);  // a folder
}

}  // namespace
}  // namespace rockfrac::render
