//! \file PngFileReader.hpp
//! Reads a PNG back with libpng's simplified API, for the tests of the PNG and preview writers.
#pragma once

#include <png.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace trimps_test {

struct PngFile {
  int width = 0, height = 0;
  bool rgb8 = false;              //!< stored as 8-bit RGB without alpha or palette
  std::vector<std::uint8_t> rgb;  //!< 3 bytes per pixel, row by row from the top

  //! The colour of pixel (x, y) as 0xRRGGBB.
  std::uint32_t at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) throw std::out_of_range("PngFile::at: outside the picture");
    const std::size_t k = 3 * (static_cast<std::size_t>(y) * width + x);
    return (std::uint32_t{rgb[k]} << 16) | (std::uint32_t{rgb[k + 1]} << 8) | rgb[k + 2];
  }
};

inline PngFile readPngFile(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    throw std::runtime_error("readPngFile: cannot read '" + path + "': " + image.message);
  }
  PngFile file;
  file.width = static_cast<int>(image.width);
  file.height = static_cast<int>(image.height);
  file.rgb8 = image.format == PNG_FORMAT_RGB && (image.flags & PNG_IMAGE_FLAG_COLORSPACE_NOT_sRGB) == 0 &&
              PNG_IMAGE_SAMPLE_COMPONENT_SIZE(image.format) == 1;
  image.format = PNG_FORMAT_RGB;
  file.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, file.rgb.data(), 0, nullptr)) {
    const std::string message = image.message;
    png_image_free(&image);
    throw std::runtime_error("readPngFile: cannot decode '" + path + "': " + message);
  }
  return file;
}

}  // namespace trimps_test
