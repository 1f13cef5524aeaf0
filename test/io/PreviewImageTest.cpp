//! \file PreviewImageTest.cpp
//! writePreviewImage (registered for 1 and 3 ranks): a handful of particles of each kind and a
//! marker, at places whose pixels are known, read back from the PNG: the picture's size, the
//! colours, the dot radius, the order in which overlapping dots show, the cross, and that ghosts
//! and the markers of ranks other than 0 are not drawn. On several ranks the particles are dealt
//! out over the ranks, and the picture must equal one rank's picture of all of them.
#include <gtest/gtest.h>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_DefaultSerialComm.hpp>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "PngFileReader.hpp"
#include "trimps/io/PreviewImage.hpp"
#include "trimps/particles/ParticleSet.hpp"

#ifndef TRIMPS_IO_TEST_OUTPUT_DIR
#error "TRIMPS_IO_TEST_OUTPUT_DIR must name the test output directory (set by test/io/CMakeLists.txt)"
#endif

namespace {

namespace fs = std::filesystem;
using trimps::ParticleKind;
using trimps::PreviewMarker;
using trimps_test::PngFile;

constexpr std::uint32_t white = 0xffffff, blue = 0x286ed7, grey = 0xa5a5a5, red = 0xc33728, black = 0x000000;

struct Point {
  double x, y;
  ParticleKind kind;
};

// Spacing and coordinates are exact binary fractions, so that the picture's geometry is exact:
// the box [-0.125, 1.875] x [-0.125, 1.125] (the particles' extent widened by l0) at
// 800 pixels per metre is 1600 x 1000 pixels, a point (x, y) lands on pixel
// ((x + 0.125) * 800, (1.125 - y) * 800), and the dots' radius is 0.45 * 0.125 * 800 = 45 pixels.
constexpr double spacing = 0.125;
const std::vector<Point> points = {
    {0.25, 0.25, ParticleKind::Fluid},    // pixel (300, 700)
    {0.875, 0.25, ParticleKind::Dummy},   // (800, 700)
    {1.5, 0.25, ParticleKind::Wall},      // (1300, 700)
    {0.25, 0.75, ParticleKind::Fluid},    // (300, 300), under
    {0.3125, 0.75, ParticleKind::Wall},   // (350, 300): the wall shows where they overlap
    {0.875, 0.75, ParticleKind::Fluid},   // (800, 300), under
    {0.9375, 0.75, ParticleKind::Dummy},  // (850, 300): the dummy shows
    {1.5, 0.75, ParticleKind::Wall},      // (1300, 300), under the marker's cross
    {0.0, 0.0, ParticleKind::Fluid},      // (100, 900): the lower left corner of the extent
    {1.75, 1.0, ParticleKind::Fluid},     // (1500, 100): the upper right corner
};
const PreviewMarker marker{1.5, 0.75};

//! The points this rank owns (dealt out by index), then two ghosts that must not be drawn: one
//! outside the extent (it would change the picture's size) and a wall on the background.
trimps::ParticleSet<2> particlesOf(int rank, int ranks) {
  std::vector<Point> owned;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (static_cast<int>(i) % ranks == rank) owned.push_back(points[i]);
  const std::vector<Point> ghosts = {{3.0, 3.0, ParticleKind::Fluid}, {0.5, 0.5, ParticleKind::Wall}};
  trimps::ParticleSet<2> set(static_cast<int>(owned.size() + ghosts.size()));
  set.numOwned = static_cast<int>(owned.size());
  auto position = Kokkos::create_mirror_view(set.position);
  auto kind = Kokkos::create_mirror_view(set.kind);
  for (int i = 0; i < set.size(); ++i) {
    const Point& p = i < set.numOwned ? owned[i] : ghosts[i - set.numOwned];
    position(i, 0) = p.x;
    position(i, 1) = p.y;
    kind(i) = trimps::kindCode(p.kind);
  }
  Kokkos::deep_copy(set.position, position);
  Kokkos::deep_copy(set.kind, kind);
  return set;
}

class PreviewImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    comm_ = Teuchos::DefaultComm<int>::getComm();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::path(TRIMPS_IO_TEST_OUTPUT_DIR) / ("ranks_" + std::to_string(comm_->getSize())) / info->name();
    if (comm_->getRank() == 0) {
      fs::remove_all(directory_);
      fs::create_directories(directory_);
    }
    comm_->barrier();
  }
  //! Writes this rank's share of the points to path on every rank; ranks other than 0 also pass a
  //! marker on the background, which must not be drawn.
  void writeShares(const std::string& path) const {
    std::vector<PreviewMarker> markers = {marker};
    if (comm_->getRank() != 0) markers.push_back({0.5, 0.5});
    trimps::writePreviewImage(path, particlesOf(comm_->getRank(), comm_->getSize()), spacing, markers, *comm_);
  }

  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  fs::path directory_;
};

TEST_F(PreviewImageTest, DrawsEachKindTheMarkerAndTheBackgroundWhereExpected) {
  const std::string path = (directory_ / "preview.png").string();
  writeShares(path);
  if (comm_->getRank() != 0) return;  // rank 0 wrote the file
  const PngFile png = trimps_test::readPngFile(path);
  ASSERT_EQ(png.width, 1600);
  ASSERT_EQ(png.height, 1000);
  EXPECT_TRUE(png.rgb8);
  // Each kind in its colour, at its centre.
  EXPECT_EQ(png.at(300, 700), blue);
  EXPECT_EQ(png.at(800, 700), grey);
  EXPECT_EQ(png.at(1300, 700), red);
  EXPECT_EQ(png.at(100, 900), blue);
  EXPECT_EQ(png.at(1500, 100), blue);
  // Dots of 45 pixels' radius: the pixels whose centres are within 45 (+ half a pixel squared) of
  // the point, so row 700 of the fluid dot spans columns 255..344.
  for (int x = 255; x <= 344; ++x) EXPECT_EQ(png.at(x, 700), blue) << "x " << x;
  EXPECT_EQ(png.at(254, 700), white);
  EXPECT_EQ(png.at(345, 700), white);
  EXPECT_EQ(png.at(300, 655), blue);
  EXPECT_EQ(png.at(300, 654), white);
  // Overlaps: wall over fluid, dummy over fluid, each dot whole outside the overlap.
  EXPECT_EQ(png.at(325, 300), red);
  EXPECT_EQ(png.at(270, 300), blue);
  EXPECT_EQ(png.at(825, 300), grey);
  EXPECT_EQ(png.at(770, 300), blue);
  // The marker: a black cross (diagonal arms of 67 pixels) over the wall it sits on.
  EXPECT_EQ(png.at(1300, 300), black);
  for (const int k : {-60, -30, 30, 60}) {
    EXPECT_EQ(png.at(1300 + k, 300 - k), black) << "k " << k;
    EXPECT_EQ(png.at(1300 + k, 300 + k), black) << "k " << k;
  }
  EXPECT_EQ(png.at(1300, 330), red);    // between the arms
  EXPECT_EQ(png.at(1380, 220), white);  // beyond the arm's end
  // Background, the ghosts' places and the other ranks' marker.
  EXPECT_EQ(png.at(0, 0), white);
  EXPECT_EQ(png.at(1599, 999), white);
  EXPECT_EQ(png.at(500, 500), white);
}

TEST_F(PreviewImageTest, TheRanksPictureEqualsOneRankDrawingEverything) {
  const std::string path = (directory_ / "shares.png").string();
  writeShares(path);
  if (comm_->getRank() != 0) return;
  const std::string alonePath = (directory_ / "alone.png").string();
  const Teuchos::SerialComm<int> alone;
  trimps::writePreviewImage(alonePath, particlesOf(0, 1), spacing, {marker}, alone);
  const PngFile shares = trimps_test::readPngFile(path), everything = trimps_test::readPngFile(alonePath);
  EXPECT_EQ(shares.width, everything.width);
  EXPECT_EQ(shares.height, everything.height);
  EXPECT_TRUE(shares.rgb == everything.rgb);
}

TEST_F(PreviewImageTest, ThrowsOnEveryRankWhenRankZeroCannotWrite) {
  const std::string path = (directory_ / "missing-directory" / "preview.png").string();
  try {
    writeShares(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

}  // namespace
