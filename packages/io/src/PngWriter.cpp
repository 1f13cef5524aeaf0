//! \file PngWriter.cpp
//! libpng reports errors by longjmp: the encoding runs in a function whose locals are all trivial
//! (no destructor is skipped by the jump), and the error handler keeps libpng's message for the
//! exception thrown once back in C++.
#include "trimps/io/PngWriter.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace trimps {

namespace {

struct PngError {
  char message[256];
};

void onPngError(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof(error->message), "%s", message ? message : "libpng error");
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

//! Encodes into file; returns false with error->message set on failure. Only trivial locals here.
bool encode(std::FILE* file, int width, int height, png_bytep* rows, PngError* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, onPngError, onPngWarning);
  if (!png) {
    std::snprintf(error->message, sizeof(error->message), "png_create_write_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(error->message, sizeof(error->message), "png_create_info_struct failed");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<size_t>(width) * height * 3) {
    throw std::invalid_argument("writePng: the pixel buffer does not hold width x height RGB pixels");
  }
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  for (int y = 0; y < height; ++y) {
    // libpng only reads the rows it writes.
    rows[y] = const_cast<png_bytep>(rgb.data() + static_cast<size_t>(y) * 3 * width);
  }
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) {
    throw std::runtime_error("writePng: cannot write '" + path + "': " + std::strerror(errno));
  }
  PngError error{};
  const bool encoded = encode(file, width, height, rows.data(), &error);
  const bool written = encoded && !std::ferror(file);
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    throw std::runtime_error("writePng: cannot write '" + path + "'" +
                             (encoded ? std::string() : std::string(": ") + error.message));
  }
}

}  // namespace trimps
