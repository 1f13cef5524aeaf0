//! \file PngWriter.hpp
//! A minimal PNG encoder (8-bit RGB, uncompressed deflate blocks): enough for preview pictures,
//! without a dependency on libpng or zlib.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace trimps {

//! Writes width x height pixels, rgb holding 3 bytes per pixel row by row from the top. Throws
//! std::invalid_argument on a size mismatch and std::runtime_error naming the path when the file
//! cannot be written.
void writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace trimps
