//! \file PngWriterTest.cpp
//! writePng: the pixels read back as written, and the documented errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "PngFileReader.hpp"
#include "ScratchDirectory.hpp"
#include "trimps/io/PngWriter.hpp"

namespace {

namespace fs = std::filesystem;

class PngWriterTest : public trimps_test::ScratchDirectoryTest {
 protected:
};

TEST_F(PngWriterTest, PixelsReadBackAsWritten) {
  // Every byte value in every channel, on a picture wider than tall and not a multiple of 8.
  const int width = 37, height = 11;
  std::vector<std::uint8_t> rgb(3 * width * height);
  for (std::size_t k = 0; k < rgb.size(); ++k) rgb[k] = static_cast<std::uint8_t>((k * 7 + k / 3) % 256);
  const std::string path = (directory_ / "picture.png").string();
  std::ofstream(path) << "an older file, replaced";
  trimps::writePng(path, width, height, rgb);
  const trimps_test::PngFile file = trimps_test::readPngFile(path);
  EXPECT_EQ(file.width, width);
  EXPECT_EQ(file.height, height);
  EXPECT_TRUE(file.rgb8);
  EXPECT_EQ(file.rgb, rgb);
}

TEST_F(PngWriterTest, OnePixel) {
  const std::string path = (directory_ / "pixel.png").string();
  trimps::writePng(path, 1, 1, {195, 55, 40});
  const trimps_test::PngFile file = trimps_test::readPngFile(path);
  ASSERT_EQ(file.width, 1);
  ASSERT_EQ(file.height, 1);
  EXPECT_EQ(file.at(0, 0), 0xc33728u);
}

TEST_F(PngWriterTest, CompressesAUniformPicture) {
  const int width = 1600, height = 1200;
  const std::string path = (directory_ / "white.png").string();
  trimps::writePng(path, width, height, std::vector<std::uint8_t>(3 * width * height, 255));
  EXPECT_LT(fs::file_size(path), 100000u);  // 5.76 MB of pixels
  EXPECT_EQ(trimps_test::readPngFile(path).at(width - 1, height - 1), 0xffffffu);
}

TEST_F(PngWriterTest, RefusesABufferOfTheWrongSize) {
  const std::string path = (directory_ / "bad.png").string();
  EXPECT_THROW(trimps::writePng(path, 2, 2, std::vector<std::uint8_t>(11)), std::invalid_argument);
  EXPECT_THROW(trimps::writePng(path, 0, 1, {}), std::invalid_argument);
  EXPECT_THROW(trimps::writePng(path, 1, -1, {}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(PngWriterTest, ReportsAnUnwritablePath) {
  const std::string path = (directory_ / "missing-directory" / "picture.png").string();
  try {
    trimps::writePng(path, 1, 1, {0, 0, 0});
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

TEST_F(PngWriterTest, ReportsAFullDevice) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  try {
    trimps::writePng("/dev/full", 64, 64, std::vector<std::uint8_t>(3 * 64 * 64, 1));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/dev/full"), std::string::npos) << error.what();
  }
}

}  // namespace
