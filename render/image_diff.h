// Image comparison for regression tests and `rockfrac diff` (style-anchors.md R13).
#pragma once

#include <cstddef>
#include <string>

#include "render/image.h"

namespace rockfrac::render {

struct DiffTolerance {
  int channel_tolerance = 0;     // a pixel differs when any channel differs by more [levels]
  double max_fraction = 0.0;     // images match when at most this fraction of pixels differ
};

struct DiffStats {
  int max_channel_difference = 0;    // largest |a - b| over all pixels and channels [levels]
  std::size_t differing_pixels = 0;  // pixels with a channel difference > channel_tolerance
  std::size_t total_pixels = 0;
  double differing_fraction = 0.0;   // differing_pixels / total_pixels
  double mean_abs_error = 0.0;       // mean |a - b| over all pixels and channels [levels]
  bool within = true;                // differing_fraction <= max_fraction
};

// Compares two images of the same size (throws std::invalid_argument otherwise, giving both
// sizes). When diff_image is given it receives a picture of the differences: differing
// pixels in red with intensity growing with the difference, the others a dimmed grey of a.
DiffStats diff_images(const Image& a, const Image& b, const DiffTolerance& tolerance,
                      Image* diff_image = nullptr);

// "max channel difference 3, differing pixels 12 of 65536 (0.0183 %), mean abs error 0.0021"
std::string describe(const DiffStats& stats);

}  // namespace rockfrac::render
