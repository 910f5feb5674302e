#include "render/png_io.h"

#include <png.h>
#include <unistd.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <vector>

namespace rockfrac::render {
namespace {

// libpng reports errors by longjmp; this frame holds only trivially destructible locals, and
// the caller owns every C++ object, so the jump skips no destructor.
struct PngWriteJob {
  std::FILE* file;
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
  png_init_io(png, job->file);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(job->image->width),
               static_cast<png_uint_32>(job->image->height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_set_rows(png, info, job->rows->data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

std::string temporary_path_for(const std::string& path) {
  // pid and thread make the name unique among concurrent writers of the same path
  return path + ".tmp-" + std::to_string(::getpid()) + "-" +
         std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
}

}  // namespace

void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::runtime_error("write_png: " + path + ": image has inconsistent size");
  }
  const std::string temporary = temporary_path_for(path);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error("write_png: cannot create " + temporary + ": " +
                             std::strerror(errno));
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int row = 0; row < image.height; ++row) {
    rows[static_cast<std::size_t>(row)] =
        const_cast<png_bytep>(image.rgb.data() + image.offset(0, row));
  }
  PngWriteJob job{file, &image, &rows, {}};
  const bool encoded = encode_png(&job);
  const bool closed = std::fclose(file) == 0;
  if (!encoded || !closed) {
    std::remove(temporary.c_str());
    throw std::runtime_error("write_png: " + path + ": " +
                             (encoded ? std::string("close failed") : std::string(job.error)));
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::remove(temporary.c_str());
    throw std::runtime_error("write_png: cannot rename " + temporary + " to " + path + ": " +
                             error.message());
  }
}

Image read_png(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error(path + ": no such file");
  }
  png_image header;
  std::memset(&header, 0, sizeof header);
  header.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&header, path.c_str()) == 0) {
    const std::string why = header.message;
    png_image_free(&header);
    throw std::runtime_error(path + ": not a readable PNG (" + why + ")");
  }
  header.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(header.width), static_cast<int>(header.height));
  if (png_image_finish_read(&header, nullptr, image.rgb.data(), 0, nullptr) == 0) {
    const std::string why = header.message;
    png_image_free(&header);
    throw std::runtime_error(path + ": corrupt PNG (" + why + ")");
  }
  return image;
}

}  // namespace rockfrac::render
