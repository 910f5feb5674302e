#include "render/png_io.h"

#include "render/file_target.h"

#include <png.h>
#include <zlib.h>

#include <cctype>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace rockfrac::render {
namespace {

// libpng reports errors by longjmp; this frame holds only trivially destructible locals, and
// the caller owns every C++ object, so the jump skips no destructor.
struct PngWriteJob {
  std::string* bytes;  // the encoded file
  const Image* image;
  std::vector<png_bytep>* rows;  // sized by the caller
  char error[256];
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* job = static_cast<PngWriteJob*>(png_get_error_ptr(png));
  std::snprintf(job->error, sizeof job->error, "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

void append_png_bytes(png_structp png, png_bytep data, png_size_t size) {
  auto* job = static_cast<PngWriteJob*>(png_get_io_ptr(png));
  job->bytes->append(reinterpret_cast<const char*>(data), size);
}

void flush_nothing(png_structp) {}

bool encode_png(PngWriteJob* job) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, job, on_png_error,
                                            on_png_warning);
  if (png == nullptr) {
    std::snprintf(job->error, sizeof job->error, "libpng could not create a write struct");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, job, append_png_bytes, flush_nothing);
  // Level 1 and no row filter: the frames are flat colour fields and text, which deflate's
  // matches already catch; on the main job's 1024 x 1024 frames NONE encodes about 20 % and
  // decodes (ffmpeg, rockfrac diff) about 2 times faster than SUB at the same size
  // (docs/performance.md "Frames"). tooling.md's SUB was chosen on a noisy test frame.
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(job->image->width),
               static_cast<png_uint_32>(job->image->height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_set_rows(png, info, job->rows->data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

std::uint32_t big_endian_32(const unsigned char* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 |
         std::uint32_t{p[3]};
}

std::uint32_t chunk_crc(const unsigned char* type_and_data, std::size_t size) {
  return static_cast<std::uint32_t>(crc32_z(crc32_z(0, nullptr, 0), type_and_data, size));
}

// A chunk type for a message: its four bytes, or their hex codes when not letters.
std::string printable(const std::string& type) {
  for (const char c : type)
    if (!std::isalpha(static_cast<unsigned char>(c))) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%02x%02x%02x%02x", type[0] & 0xff, type[1] & 0xff,
                    type[2] & 0xff, type[3] & 0xff);
      return hex;
    }
  return type;
}

// Bits per pixel of an IHDR colour type and bit depth (PNG spec 11.2.2).
int bits_per_pixel(int colour_type, int bit_depth) {
  switch (colour_type) {
    case 0:
      return bit_depth;  // grey
    case 2:
      return 3 * bit_depth;  // RGB
    case 3:
      return bit_depth;  // palette
    case 4:
      return 2 * bit_depth;  // grey + alpha
    case 6:
      return 4 * bit_depth;  // RGBA
    default:
      throw std::runtime_error("corrupt PNG: colour type " + std::to_string(colour_type));
  }
}

void read_header_chunk(const std::string& type, const unsigned char* data, std::uint32_t length,
                       PngLayout& layout) {
  if (type != "IHDR" || length != 13)
    throw std::runtime_error("corrupt PNG: the first chunk is not a 13-byte IHDR");
  layout.width = big_endian_32(data);
  layout.height = big_endian_32(data + 4);
  const int depth = data[8];
  if (depth != 1 && depth != 2 && depth != 4 && depth != 8 && depth != 16)
    throw std::runtime_error("corrupt PNG: bit depth " + std::to_string(depth));
  layout.bits_per_pixel = bits_per_pixel(data[9], depth);
}

// The whole file, refused beyond kMaxPngFileBytes (read in pieces, so /dev/zero stops there).
std::vector<unsigned char> read_file_bytes(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("no such file");
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error("is a folder");
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr)
    throw std::runtime_error(std::string("cannot open: ") + std::strerror(errno));
  std::vector<unsigned char> bytes;
  constexpr std::size_t piece = 1 << 20;
  bool too_large = false;
  while (!too_large) {
    const std::size_t old_size = bytes.size();
    bytes.resize(old_size + piece);
    const std::size_t n = std::fread(bytes.data() + old_size, 1, piece, file);
    bytes.resize(old_size + n);
    too_large = bytes.size() > kMaxPngFileBytes;
    if (n < piece) break;
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) throw std::runtime_error("read error");
  if (too_large)
    throw std::runtime_error("larger than " + std::to_string(kMaxPngFileBytes) +
                             " bytes, the most rockfrac reads as a PNG");
  return bytes;
}

}  // namespace

std::string encode_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::runtime_error("write_png: " + path + ": image has inconsistent size");
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int row = 0; row < image.height; ++row) {
    rows[static_cast<std::size_t>(row)] =
        const_cast<png_bytep>(image.rgb.data() + image.offset(0, row));
  }
  std::string bytes;
  PngWriteJob job{&bytes, &image, &rows, {}};
  if (!encode_png(&job)) throw std::runtime_error("write_png: " + path + ": " + job.error);
  return bytes;
}

void write_png_bytes(const std::string& path, std::string_view bytes) {
  try {
    write_file_safely(path, bytes, Durability::flushed);
  } catch (const FileWriteError& e) {
    throw std::runtime_error(std::string("write_png: ") + e.what());
  }
}

void write_png(const std::string& path, const Image& image) {
  write_png_bytes(path, encode_png(image, path));
}

PngLayout check_png_layout(std::span<const unsigned char> bytes) {
  static constexpr unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < sizeof signature || std::memcmp(bytes.data(), signature, 8) != 0)
    throw std::runtime_error("not a readable PNG (no PNG signature)");
  PngLayout layout;
  std::size_t at = sizeof signature;
  for (int chunk = 0;; ++chunk) {
    if (bytes.size() - at < 12)
      throw std::runtime_error("truncated PNG: the file ends at byte " + std::to_string(at) +
                               " without an IEND chunk");
    const std::uint32_t length = big_endian_32(bytes.data() + at);
    const std::string type(reinterpret_cast<const char*>(bytes.data() + at + 4), 4);
    if (length > 0x7fffffffu || bytes.size() - at - 12 < length)
      throw std::runtime_error("truncated PNG: chunk " + printable(type) + " at byte " +
                               std::to_string(at) + " announces " + std::to_string(length) +
                               " bytes, the file holds " + std::to_string(bytes.size() - at - 12));
    const unsigned char* data = bytes.data() + at + 8;
    const std::uint32_t stored_crc = big_endian_32(data + length);
    if (stored_crc != chunk_crc(bytes.data() + at + 4, length + 4))
      throw std::runtime_error("corrupt PNG: CRC mismatch in chunk " + printable(type) +
                               " at byte " + std::to_string(at));
    if (chunk == 0) read_header_chunk(type, data, length, layout);
    if (type == "IDAT") layout.compressed_bytes += length;
    at += 12 + std::size_t{length};
    if (type == "IEND") return layout;
  }
}

void check_png_limits(const PngLayout& layout) {
  const std::uint64_t w = layout.width, h = layout.height;
  if (w == 0 || h == 0 || w > kMaxPngSide || h > kMaxPngSide || w * h > kMaxPngPixels)
    throw std::runtime_error("the PNG header claims " + std::to_string(w) + " x " +
                             std::to_string(h) + " pixels; rockfrac reads at most " +
                             std::to_string(kMaxPngSide) + " pixels a side and " +
                             std::to_string(kMaxPngPixels) + " pixels in all");
  // Uncompressed scanlines: a filter byte and ceil(w bits / 8) bytes per row; deflate
  // packs at most 1032 bytes into one (RFC 1951: 258-byte matches in 2 bits), plus the zlib
  // stream's few bytes of header and trailer.
  const std::uint64_t raw = h * (1 + (w * layout.bits_per_pixel + 7) / 8);
  if (raw > kMaxDeflateRatio * layout.compressed_bytes + 1024)
    throw std::runtime_error("the PNG header claims " + std::to_string(w) + " x " +
                             std::to_string(h) + " pixels (" + std::to_string(raw) +
                             " bytes of scanlines), more than its " +
                             std::to_string(layout.compressed_bytes) +
                             " bytes of image data can hold (truncated or corrupt)");
}

Image decode_png(std::span<const unsigned char> bytes) {
  check_png_limits(check_png_layout(bytes));
  png_image header;
  std::memset(&header, 0, sizeof header);
  header.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&header, bytes.data(), bytes.size()) == 0) {
    const std::string why = header.message;
    png_image_free(&header);
    throw std::runtime_error("not a readable PNG (libpng: " + why + ")");
  }
  header.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(header.width), static_cast<int>(header.height));
  if (png_image_finish_read(&header, nullptr, image.rgb.data(), 0, nullptr) == 0) {
    const std::string why = header.message;
    png_image_free(&header);
    throw std::runtime_error("corrupt PNG (libpng: " + why + ")");
  }
  return image;
}

Image read_png(const std::string& path) {
  try {
    const std::vector<unsigned char> bytes = read_file_bytes(path);
    return decode_png(bytes);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace rockfrac::render
