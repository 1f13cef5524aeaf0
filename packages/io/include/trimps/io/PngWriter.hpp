//! \file PngWriter.hpp
//! PNG pictures (8-bit RGB) written with libpng, for the preview pictures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace trimps {

//! Writes width x height pixels, rgb holding 3 bytes per pixel row by row from the top, as an
//! 8-bit RGB PNG with libpng's default compression. Throws std::invalid_argument on a size
//! mismatch and std::runtime_error naming the path when the file cannot be written.
void writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace trimps
