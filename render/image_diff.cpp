#include "render/image_diff.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace rockfrac::render {
namespace {

std::string size_text(const Image& image) {
  return std::to_string(image.width) + " x " + std::to_string(image.height);
}

// Red whose brightness grows with the difference (at least 96 so one level is visible).
Rgb8 difference_color(int difference) {
  return {static_cast<std::uint8_t>(std::min(255, 96 + difference * 8)), 0, 0};
}

Rgb8 dimmed(Rgb8 c) {
  const int grey = (c.r + c.g + c.b) / 3;
  const auto level = static_cast<std::uint8_t>(grey / 4 + 32);
  return {level, level, level};
}

}  // namespace

DiffStats diff_images(const Image& a, const Image& b, const DiffTolerance& tolerance,
                      Image* diff_image) {
  if (a.width != b.width || a.height != b.height) {
    throw std::invalid_argument("image sizes differ: " + size_text(a) + " against " +
                                size_text(b));
  }
  DiffStats stats;
  stats.total_pixels = static_cast<std::size_t>(a.width) * a.height;
  if (diff_image != nullptr) *diff_image = Image(a.width, a.height);
  std::uint64_t abs_sum = 0;
  for (int row = 0; row < a.height; ++row) {
    for (int column = 0; column < a.width; ++column) {
      const std::size_t o = a.offset(column, row);
      int pixel_max = 0;
      for (int c = 0; c < 3; ++c) {
        const int d = std::abs(int{a.rgb[o + c]} - int{b.rgb[o + c]});
        pixel_max = std::max(pixel_max, d);
        abs_sum += static_cast<std::uint64_t>(d);
      }
      stats.max_channel_difference = std::max(stats.max_channel_difference, pixel_max);
      const bool differs = pixel_max > tolerance.channel_tolerance;
      if (differs) ++stats.differing_pixels;
      if (diff_image != nullptr) {
        diff_image->set_pixel(column, row,
                              differs ? difference_color(pixel_max) : dimmed(a.pixel(column, row)));
      }
    }
  }
  if (stats.total_pixels > 0) {
    stats.differing_fraction =
        static_cast<double>(stats.differing_pixels) / static_cast<double>(stats.total_pixels);
    stats.mean_abs_error =
        static_cast<double>(abs_sum) / (3.0 * static_cast<double>(stats.total_pixels));
  }
  stats.within = stats.differing_fraction <= tolerance.max_fraction;
  return stats;
}

std::string describe(const DiffStats& stats) {
  char text[256];
  std::snprintf(text, sizeof text,
                "max channel difference %d, differing pixels %zu of %zu (%.4g %%), "
                "mean abs error %.4g",
                stats.max_channel_difference, stats.differing_pixels, stats.total_pixels,
                100.0 * stats.differing_fraction, stats.mean_abs_error);
  return text;
}

}  // namespace rockfrac::render
