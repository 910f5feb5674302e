// PNG files: fast deterministic writing (zlib level 1, no row filter, RGB8, no time chunk;
// tooling.md section 2, docs/performance.md "Frames") and reading of any PNG as RGB8 for
// image diffs.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "render/image.h"

namespace rockfrac::render {

// Encodes in memory, then writes by the rule of render/file_target.h: a regular file (or
// nothing) is replaced atomically (temporary file in the same folder, renamed onto path once
// complete, so a reader never sees a half-written frame), a character device or FIFO is
// written into, anything else is refused. Throws std::runtime_error naming the file on failure
// (a full disk included); a file that was at path is then unchanged.
void write_png(const std::string& path, const Image& image);

// The two halves of write_png: the file's bytes (`path` only names it in the error), and
// their writing by the same rule. Both throw std::runtime_error as write_png does.
std::string encode_png(const Image& image, const std::string& path);
void write_png_bytes(const std::string& path, std::string_view bytes);

// Limits of the PNGs rockfrac reads (docs/usage.md "rockfrac diff"), checked before any pixel
// memory is allocated. 2^26 pixels are 192 MiB as RGB8.
inline constexpr std::uint32_t kMaxPngSide = 16384;  // [pixels]
inline constexpr std::uint64_t kMaxPngPixels = std::uint64_t{1} << 26;
inline constexpr std::size_t kMaxPngFileBytes = std::size_t{1} << 30;  // 1 GiB
inline constexpr std::uint64_t kMaxDeflateRatio = 1032;  // deflate's best: 1032 bytes per byte

// What the chunk walk of check_png_layout finds.
struct PngLayout {
  std::uint32_t width = 0, height = 0;  // from IHDR [pixels]
  int bits_per_pixel = 0;               // from IHDR's colour type and bit depth
  std::uint64_t compressed_bytes = 0;   // sum of the IDAT chunk lengths
};

// Walks the chunks of an in-memory PNG: the signature, IHDR first, every chunk inside the
// buffer with a correct CRC, up to IEND. Throws std::runtime_error saying what is wrong (a
// file truncated anywhere before the end of IEND included).
PngLayout check_png_layout(std::span<const unsigned char> bytes);

// Throws std::runtime_error when the header's dimensions exceed the caps above, or when the
// IDAT data is too small to hold them (a header that lies about the size).
void check_png_limits(const PngLayout& layout);

// Decodes an in-memory PNG of any colour type or bit depth to 8-bit RGB (an alpha channel is
// composited over black by libpng's simplified API), after check_png_layout and
// check_png_limits. Throws std::runtime_error (no file name) on any input that is not a
// valid PNG within the limits; never allocates more than the limits allow. For fuzzing.
Image decode_png(std::span<const unsigned char> bytes);

// Reads the file (at most kMaxPngFileBytes) and decodes it with decode_png. Throws
// std::runtime_error starting with the path when it is missing, too large or not a valid PNG.
Image read_png(const std::string& path);

}  // namespace rockfrac::render
