// PNG files: fast deterministic writing (zlib level 1, SUB filter, RGB8, no time chunk;
// tooling.md section 2) and reading of any PNG as RGB8 for image diffs.
#pragma once

#include <string>

#include "render/image.h"

namespace rockfrac::render {

// Writes atomically: the bytes go to a temporary file in the same folder, which is renamed
// onto path once complete, so a reader never sees a half-written frame.
// Throws std::runtime_error naming the file on failure.
void write_png(const std::string& path, const Image& image);

// Reads a PNG of any colour type or bit depth, converted to 8-bit RGB (an alpha channel is
// composited over black by libpng's simplified API). Throws std::runtime_error naming the
// file when it is missing or not a valid PNG.
Image read_png(const std::string& path);

}  // namespace rockfrac::render
