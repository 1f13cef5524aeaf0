//! \file PreviewImage.cpp
//! Each rank draws its owned particles into a picture of codes (0 background, 1 fluid, 2 dummy,
//! 3 wall, 4 marker); the pictures merge by maximum over the ranks, so the larger code wins a pixel
//! whichever rank drew it, and rank 0 colours the result and writes it.
#include "trimps/io/PreviewImage.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <stdexcept>

#include "trimps/io/PngWriter.hpp"

namespace trimps {

namespace {

constexpr int backgroundCode = 0, fluidCode = 1, dummyCode = 2, wallCode = 3, markerCode = 4;

int codeOfKind(int kind) {
  return kind == kindCode(ParticleKind::Wall)    ? wallCode
         : kind == kindCode(ParticleKind::Dummy) ? dummyCode
                                                 : fluidCode;
}

//! Rank 0's failure message (empty: none), thrown on every rank.
void raiseRootFailure(const Teuchos::Comm<int>& comm, const std::string& rootFailure) {
  int length = comm.getRank() == 0 ? static_cast<int>(rootFailure.size()) : 0;
  Teuchos::broadcast(comm, 0, Teuchos::outArg(length));
  if (length == 0) return;
  std::vector<char> text(rootFailure.begin(), rootFailure.end());
  text.resize(static_cast<size_t>(length));
  Teuchos::broadcast(comm, 0, length, text.data());
  std::string message(text.begin(), text.end());
  if (comm.getSize() > 1) message = "rank 0: " + message;
  throw std::runtime_error(message);
}

}  // namespace

template <int Dim>
void writePreviewImage(const std::string& path, const ParticleSet<Dim>& particles, double spacing,
                       const std::vector<PreviewMarker>& markers, const Teuchos::Comm<int>& comm) {
  // The picture's axes: x and the vertical axis (the last). A 3D set is cut at the middle of its
  // y extent: the particles whose y lies within half a spacing of it (one lattice layer, [yc - l0/2,
  // yc + l0/2)), seen from the side; a projection would show only the tank's front wall.
  const int axis[2] = {0, Dim - 1};
  const auto position = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.position);
  const auto kind = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.kind);
  const int owned = particles.numOwned;
  const double l0 = spacing;
  double sliceLow = -1.0e300, sliceHigh = 1.0e300;
  if (Dim == 3) {
    double yLow = 1.0e300, yHigh = -1.0e300;
    for (int i = 0; i < owned; ++i) {
      yLow = std::min(yLow, position(i, 1));
      yHigh = std::max(yHigh, position(i, 1));
    }
    double global = yLow;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, yLow, Teuchos::outArg(global));
    yLow = global;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, yHigh, Teuchos::outArg(global));
    yHigh = global;
    sliceLow = 0.5 * (yLow + yHigh) - 0.5 * l0;
    sliceHigh = sliceLow + l0;
  }
  auto inSlice = [&](int i) { return Dim == 2 || (position(i, 1) >= sliceLow && position(i, 1) < sliceHigh); };
  double lo[2] = {1.0e300, 1.0e300}, hi[2] = {-1.0e300, -1.0e300};
  for (int i = 0; i < owned; ++i) {
    for (int d = 0; d < 2; ++d) {
      lo[d] = std::min(lo[d], position(i, axis[d]));
      hi[d] = std::max(hi[d], position(i, axis[d]));
    }
  }
  for (int d = 0; d < 2; ++d) {
    double global = lo[d];
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, lo[d], Teuchos::outArg(global));
    lo[d] = global - l0;
    global = hi[d];
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, hi[d], Teuchos::outArg(global));
    hi[d] = global + l0;
  }
  const double scale = std::min(1600.0 / (hi[0] - lo[0]), 1200.0 / (hi[1] - lo[1]));  // pixels per metre
  const int width = std::max(1, static_cast<int>(std::ceil((hi[0] - lo[0]) * scale)));
  const int height = std::max(1, static_cast<int>(std::ceil((hi[1] - lo[1]) * scale)));
  std::vector<int> code(static_cast<size_t>(width) * height, backgroundCode), merged(code.size(), backgroundCode);
  // A disc of the given radius [pixels] centred on (x, y) [m]: the pixels whose centres lie within
  // it (with half a square pixel of slack, so that small dots are not lost between pixel centres).
  auto plot = [&](double x, double y, double radius, int value) {
    const double cx = (x - lo[0]) * scale, cy = (hi[1] - y) * scale;
    const int r = static_cast<int>(std::ceil(radius));
    for (int py = static_cast<int>(cy) - r; py <= static_cast<int>(cy) + r; ++py) {
      for (int px = static_cast<int>(cx) - r; px <= static_cast<int>(cx) + r; ++px) {
        if (px < 0 || py < 0 || px >= width || py >= height) continue;
        if ((px + 0.5 - cx) * (px + 0.5 - cx) + (py + 0.5 - cy) * (py + 0.5 - cy) > radius * radius + 0.5) continue;
        int& c = code[static_cast<size_t>(py) * width + px];
        c = std::max(c, value);
      }
    }
  };
  const double dot = std::max(0.8, 0.45 * l0 * scale);
  for (int i = 0; i < owned; ++i) {
    if (inSlice(i)) plot(position(i, axis[0]), position(i, axis[1]), dot, codeOfKind(kind(i)));
  }
  if (comm.getRank() == 0) {  // a cross per marker, larger than a particle
    const int arm = static_cast<int>(std::max(6.0, 1.5 * dot));
    for (const PreviewMarker& marker : markers) {
      for (int k = -arm; k <= arm; ++k) {
        plot(marker.x + k / scale, marker.y + k / scale, 1.2, markerCode);
        plot(marker.x + k / scale, marker.y - k / scale, 1.2, markerCode);
      }
    }
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, static_cast<int>(code.size()), code.data(), merged.data());

  std::string failure;
  if (comm.getRank() == 0) {
    try {
      static const std::uint8_t colours[5][3] = {
          {255, 255, 255}, {40, 110, 215}, {165, 165, 165}, {195, 55, 40}, {0, 0, 0}};
      std::vector<std::uint8_t> rgb(merged.size() * 3);
      for (size_t k = 0; k < merged.size(); ++k)
        for (int c = 0; c < 3; ++c) rgb[3 * k + c] = colours[merged[k]][c];
      writePng(path, width, height, rgb);
    } catch (const std::exception& e) {
      failure = e.what();
      if (failure.empty()) failure = "writePreviewImage: unknown error";
    }
  }
  raiseRootFailure(comm, failure);
}

template void writePreviewImage(const std::string&, const ParticleSet<2>&, double, const std::vector<PreviewMarker>&,
                                const Teuchos::Comm<int>&);
template void writePreviewImage(const std::string&, const ParticleSet<3>&, double, const std::vector<PreviewMarker>&,
                                const Teuchos::Comm<int>&);

}  // namespace trimps
