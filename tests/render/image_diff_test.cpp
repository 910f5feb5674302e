#include "render/image_diff.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace rockfrac::render {
namespace {

Image gradient(int w, int h) {
  Image image(w, h);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      image.set_pixel(c, r, {static_cast<std::uint8_t>(c * 7), static_cast<std::uint8_t>(r * 5),
                             static_cast<std::uint8_t>((c + r) % 256)});
    }
  }
  return image;
}

TEST(ImageDiff, IdenticalImagesHaveZeroStatistics) {
  const Image a = gradient(20, 10);
  const DiffStats s = diff_images(a, a, {});
  EXPECT_EQ(s.max_channel_difference, 0);
  EXPECT_EQ(s.differing_pixels, 0u);
  EXPECT_EQ(s.total_pixels, 200u);
  EXPECT_EQ(s.mean_abs_error, 0.0);
  EXPECT_TRUE(s.within);
}

// One pixel changed by (+9, -4, 0) in a 20 x 10 image: max 9; mean abs error 13 / 600;
// it counts as differing below a tolerance of 9 and not at 9.
TEST(ImageDiff, OnePixelStatisticsAreExact) {
  const Image a = gradient(20, 10);
  Image b = a;
  const Rgb8 p = a.pixel(3, 4);
  b.set_pixel(3, 4, {static_cast<std::uint8_t>(p.r + 9), static_cast<std::uint8_t>(p.g - 4), p.b});
  DiffStats s = diff_images(a, b, {8, 0.0});
  EXPECT_EQ(s.max_channel_difference, 9);
  EXPECT_EQ(s.differing_pixels, 1u);
  EXPECT_DOUBLE_EQ(s.differing_fraction, 1.0 / 200.0);
  EXPECT_DOUBLE_EQ(s.mean_abs_error, 13.0 / 600.0);
  EXPECT_FALSE(s.within);
  EXPECT_TRUE(diff_images(a, b, {8, 0.005}).within);  // 1/200 allowed
  s = diff_images(a, b, {9, 0.0});
  EXPECT_EQ(s.differing_pixels, 0u);
  EXPECT_TRUE(s.within);
}

TEST(ImageDiff, DiffImageMarksTheDifferingPixelInRed) {
  const Image a = gradient(8, 8);
  Image b = a;
  b.set_pixel(5, 2, {255, 255, 255});
  Image picture;
  diff_images(a, b, {}, &picture);
  ASSERT_EQ(picture.width, 8);
  EXPECT_GT(picture.pixel(5, 2).r, 200);
  EXPECT_EQ(picture.pixel(5, 2).g, 0);
  const Rgb8 other = picture.pixel(0, 0);
  EXPECT_EQ(other.r, other.g);  // grey
}

TEST(ImageDiff, SizeMismatchIsRejectedWithBothSizes) {
  try {
    diff_images(Image(4, 4), Image(4, 5), {});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("4 x 4 against 4 x 5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rockfrac::render
