//! \file CellList.cpp
//! Count, scan, fill: the same construction as Cabana's linked-cell list, plus a sort within each
//! cell so that neighbour order, and every floating-point sum over neighbours, is deterministic
//! whatever order the atomics fill the cells in.
#include "trimps/neighbors/CellList.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

namespace trimps {

namespace {

struct BoundingBox {
  double minX, minY, maxX, maxY;
  int nonFinite;
};

BoundingBox boundingBox(const VectorView& position) {
  using Min = Kokkos::Min<double>;
  using Max = Kokkos::Max<double>;
  BoundingBox box{};
  Kokkos::parallel_reduce(
      "trimps::CellList::BoundingBox", RangePolicy(0, position.extent(0)),
      KOKKOS_LAMBDA(const int i, double& minX, double& minY, double& maxX, double& maxY, int& bad) {
        const double x = position(i, 0), y = position(i, 1);
        if (!std::isfinite(x) || !std::isfinite(y)) {
          ++bad;
          return;
        }
        minX = x < minX ? x : minX;
        minY = y < minY ? y : minY;
        maxX = x > maxX ? x : maxX;
        maxY = y > maxY ? y : maxY;
      },
      Min(box.minX), Min(box.minY), Max(box.maxX), Max(box.maxY), box.nonFinite);
  return box;
}

}  // namespace

void CellList::build(const VectorView& position, double cellSize) {
  build(position, cellSize, static_cast<int>(position.extent(0)), GlobalIdView());
}

void CellList::build(const VectorView& position, double cellSize, int numQueries, const GlobalIdView& sortKey,
                     bool withCandidates) {
  if (!(cellSize > 0.0)) throw std::invalid_argument("CellList::build: cell size must be positive");
  const int n = static_cast<int>(position.extent(0));
  if (numQueries < 0 || numQueries > n) throw std::invalid_argument("CellList::build: numQueries out of range");
  if (sortKey.data() != nullptr && static_cast<int>(sortKey.extent(0)) != n)
    throw std::invalid_argument("CellList::build: sort key and positions differ in length");
  position_ = position;
  numQueries_ = numQueries;
  hasCandidates_ = false;
  cellSize_ = cellSize;
  inverseCellSize_ = 1.0 / cellSize;
  if (n == 0) {
    numCellsX_ = numCellsY_ = 1;
    cellOffset_ = IntView("trimps::CellList::cellOffset", 2);
    particleInCell_ = IntView("trimps::CellList::particleInCell", 0);
    if (withCandidates) buildCandidates();
    return;
  }
  const BoundingBox box = boundingBox(position);
  if (box.nonFinite > 0) {
    std::ostringstream msg;
    msg << "CellList::build: " << box.nonFinite << " particle(s) have a non-finite position (the run has blown up)";
    throw std::runtime_error(msg.str());
  }
  originCellX_ = static_cast<long long>(std::floor(box.minX * inverseCellSize_));
  originCellY_ = static_cast<long long>(std::floor(box.minY * inverseCellSize_));
  const double cellsX = std::floor(box.maxX * inverseCellSize_) - static_cast<double>(originCellX_) + 1.0;
  const double cellsY = std::floor(box.maxY * inverseCellSize_) - static_cast<double>(originCellY_) + 1.0;
  // A particle thrown far away would make a huge, mostly empty grid: refuse rather than exhaust
  // memory (the distribution layer's rank boxes bound the domain properly).
  if (cellsX * cellsY > 64.0 * n + 1.0e7) {
    std::ostringstream msg;
    msg << "CellList::build: particles span " << box.maxX - box.minX << " x " << box.maxY - box.minY
        << " m, which needs " << cellsX * cellsY << " cells of " << cellSize << " m";
    throw std::runtime_error(msg.str());
  }
  numCellsX_ = static_cast<int>(cellsX);
  numCellsY_ = static_cast<int>(cellsY);
  const int numCells = numCellsX_ * numCellsY_;

  IntView cellOfParticle(Kokkos::view_alloc(Kokkos::WithoutInitializing, "trimps::CellList::cellOfParticle"), n);
  IntView cellCount("trimps::CellList::cellCount", numCells);
  const CellList self = *this;
  Kokkos::parallel_for(
      "trimps::CellList::Count", RangePolicy(0, n), KOKKOS_LAMBDA(const int i) {
        const int cx = self.cellCoordinate(position(i, 0), self.originCellX_, self.numCellsX_);
        const int cy = self.cellCoordinate(position(i, 1), self.originCellY_, self.numCellsY_);
        const int cell = cy * self.numCellsX_ + cx;
        cellOfParticle(i) = cell;
        Kokkos::atomic_increment(&cellCount(cell));
      });

  cellOffset_ = IntView("trimps::CellList::cellOffset", numCells + 1);
  const IntView offset = cellOffset_;
  Kokkos::parallel_scan(
      "trimps::CellList::Scan", RangePolicy(0, numCells), KOKKOS_LAMBDA(const int c, int& running, const bool final) {
        running += cellCount(c);
        if (final) offset(c + 1) = running;
      });

  particleInCell_ = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "trimps::CellList::particleInCell"), n);
  const IntView slots = particleInCell_;
  Kokkos::deep_copy(cellCount, 0);
  Kokkos::parallel_for(
      "trimps::CellList::Fill", RangePolicy(0, n), KOKKOS_LAMBDA(const int i) {
        const int cell = cellOfParticle(i);
        slots(offset(cell) + Kokkos::atomic_fetch_add(&cellCount(cell), 1)) = i;
      });

  const bool byKey = sortKey.data() != nullptr;
  Kokkos::parallel_for(
      "trimps::CellList::SortWithinCells", RangePolicy(0, numCells), KOKKOS_LAMBDA(const int c) {
        auto key = [&](int i) { return byKey ? sortKey(i) : static_cast<long long>(i); };
        for (int a = offset(c) + 1; a < offset(c + 1); ++a) {
          const int value = slots(a);
          const long long valueKey = key(value);
          int b = a - 1;
          while (b >= offset(c) && key(slots(b)) > valueKey) {
            slots(b + 1) = slots(b);
            --b;
          }
          slots(b + 1) = value;
        }
      });
  if (withCandidates) buildCandidates();
}

void CellList::buildCandidates() {
  // Count, scan, fill, as for the cells; the walks go over the 3x3 blocks (forEachInBlock), and
  // forEachNeighbor uses the lists once hasCandidates_ is set at the end.
  const int numQueries = numQueries_;
  candidateOffset_ = IntView("trimps::CellList::candidateOffset", numQueries + 1);
  const IntView offset = candidateOffset_;
  const double cellSize2 = cellSize_ * cellSize_;
  const CellList self = *this;
  const VectorView position = position_;
  Kokkos::parallel_for(
      "trimps::CellList::CountCandidates", RangePolicy(0, numQueries), KOKKOS_LAMBDA(const int i) {
        int count = 0;
        self.forEachInBlock(i, position(i, 0), position(i, 1), cellSize2,
                            [&](int, double, double, double) { ++count; });
        offset(i + 1) = count;
      });
  int total = 0;
  Kokkos::parallel_scan(
      "trimps::CellList::ScanCandidates", RangePolicy(0, numQueries),
      KOKKOS_LAMBDA(const int i, int& running, const bool final) {
        running += offset(i + 1);
        if (final) offset(i + 1) = running;
      },
      total);
  candidate_ = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "trimps::CellList::candidate"), total);
  const IntView candidate = candidate_;
  Kokkos::parallel_for(
      "trimps::CellList::FillCandidates", RangePolicy(0, numQueries), KOKKOS_LAMBDA(const int i) {
        int next = offset(i);
        self.forEachInBlock(i, position(i, 0), position(i, 1), cellSize2,
                            [&](int j, double, double, double) { candidate(next++) = j; });
      });
  hasCandidates_ = true;
}

}  // namespace trimps
