// An 8-bit RGB image, rows top-down (the PNG order), 3 bytes per pixel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/colormap.h"

namespace rockfrac::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, row 0 at the top

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}

  std::size_t offset(int column, int row) const {
    return (static_cast<std::size_t>(row) * width + column) * 3;
  }
  Rgb8 pixel(int column, int row) const {
    const std::size_t o = offset(column, row);
    return {rgb[o], rgb[o + 1], rgb[o + 2]};
  }
  void set_pixel(int column, int row, Rgb8 c) {
    const std::size_t o = offset(column, row);
    rgb[o] = c.r;
    rgb[o + 1] = c.g;
    rgb[o + 2] = c.b;
  }
};

}  // namespace rockfrac::render
