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

template <int Dim>
struct BoundingBox {
  double lower[Dim], upper[Dim];
  int nonFinite;
};

//! The box around the positions and the count of non-finite ones, one reduction per axis pair.
template <int Dim>
BoundingBox<Dim> boundingBox(const VectorView<Dim>& position) {
  using Min = Kokkos::Min<double>;
  using Max = Kokkos::Max<double>;
  BoundingBox<Dim> box{};
  Kokkos::parallel_reduce(
      "trimps::CellList::NonFinite", RangePolicy(0, position.extent(0)),
      KOKKOS_LAMBDA(const int i, int& bad) {
        for (int d = 0; d < Dim; ++d) {
          if (!std::isfinite(position(i, d))) {
            ++bad;
            return;
          }
        }
      },
      box.nonFinite);
  if (box.nonFinite > 0) return box;
  for (int d = 0; d < Dim; ++d) {
    Kokkos::parallel_reduce(
        "trimps::CellList::BoundingBox", RangePolicy(0, position.extent(0)),
        KOKKOS_LAMBDA(const int i, double& lowest, double& highest) {
          const double x = position(i, d);
          lowest = x < lowest ? x : lowest;
          highest = x > highest ? x : highest;
        },
        Min(box.lower[d]), Max(box.upper[d]));
  }
  return box;
}

}  // namespace

template <int Dim>
void CellList<Dim>::build(const VectorView<Dim>& position, double cellSize) {
  build(position, cellSize, static_cast<int>(position.extent(0)), GlobalIdView());
}

template <int Dim>
void CellList<Dim>::build(const VectorView<Dim>& position, double cellSize, int numQueries, const GlobalIdView& sortKey,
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
    for (int d = 0; d < Dim; ++d) numCells_[d] = 1;
    cellOffset_ = IntView("trimps::CellList::cellOffset", 2);
    particleInCell_ = IntView("trimps::CellList::particleInCell", 0);
    if (withCandidates) buildCandidates();
    return;
  }
  const BoundingBox<Dim> box = boundingBox(position);
  if (box.nonFinite > 0) {
    std::ostringstream msg;
    msg << "CellList::build: " << box.nonFinite << " particle(s) have a non-finite position (the run has blown up)";
    throw std::runtime_error(msg.str());
  }
  double cellCount[Dim];
  double totalCells = 1.0;
  for (int d = 0; d < Dim; ++d) {
    originCell_[d] = static_cast<long long>(std::floor(box.lower[d] * inverseCellSize_));
    cellCount[d] = std::floor(box.upper[d] * inverseCellSize_) - static_cast<double>(originCell_[d]) + 1.0;
    totalCells *= cellCount[d];
  }
  // A particle thrown far away would make a huge, mostly empty grid: refuse rather than exhaust
  // memory (the distribution layer's rank boxes bound the domain properly).
  if (totalCells > 64.0 * n + 1.0e7) {
    std::ostringstream msg;
    msg << "CellList::build: particles span ";
    for (int d = 0; d < Dim; ++d) msg << (d > 0 ? " x " : "") << box.upper[d] - box.lower[d];
    msg << " m, which needs " << totalCells << " cells of " << cellSize << " m";
    throw std::runtime_error(msg.str());
  }
  for (int d = 0; d < Dim; ++d) numCells_[d] = static_cast<int>(cellCount[d]);
  const int numCells = this->numCells();

  IntView cellOfParticle(Kokkos::view_alloc(Kokkos::WithoutInitializing, "trimps::CellList::cellOfParticle"), n);
  IntView cellCounts("trimps::CellList::cellCount", numCells);
  const CellList self = *this;
  Kokkos::parallel_for(
      "trimps::CellList::Count", RangePolicy(0, n), KOKKOS_LAMBDA(const int i) {
        const int cell = self.cellOf(i);
        cellOfParticle(i) = cell;
        Kokkos::atomic_increment(&cellCounts(cell));
      });

  cellOffset_ = IntView("trimps::CellList::cellOffset", numCells + 1);
  const IntView offset = cellOffset_;
  Kokkos::parallel_scan(
      "trimps::CellList::Scan", RangePolicy(0, numCells), KOKKOS_LAMBDA(const int c, int& running, const bool final) {
        running += cellCounts(c);
        if (final) offset(c + 1) = running;
      });

  particleInCell_ = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "trimps::CellList::particleInCell"), n);
  const IntView slots = particleInCell_;
  Kokkos::deep_copy(cellCounts, 0);
  Kokkos::parallel_for(
      "trimps::CellList::Fill", RangePolicy(0, n), KOKKOS_LAMBDA(const int i) {
        const int cell = cellOfParticle(i);
        slots(offset(cell) + Kokkos::atomic_fetch_add(&cellCounts(cell), 1)) = i;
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

template <int Dim>
void CellList<Dim>::buildCandidates() {
  // Count, scan, fill, as for the cells; the walks go over the blocks of 3^Dim cells (forEachInBlock), and
  // forEachNeighbor uses the lists once hasCandidates_ is set at the end.
  const int numQueries = numQueries_;
  candidateOffset_ = IntView("trimps::CellList::candidateOffset", numQueries + 1);
  const IntView offset = candidateOffset_;
  const double cellSize2 = cellSize_ * cellSize_;
  const CellList self = *this;
  Kokkos::parallel_for(
      "trimps::CellList::CountCandidates", RangePolicy(0, numQueries), KOKKOS_LAMBDA(const int i) {
        int count = 0;
        self.forEachInBlock(i, self.positionOf(i), cellSize2, [&](int, const Displacement&, double) { ++count; });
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
        self.forEachInBlock(i, self.positionOf(i), cellSize2,
                            [&](int j, const Displacement&, double) { candidate(next++) = j; });
      });
  hasCandidates_ = true;
}

template class CellList<2>;
template class CellList<3>;

}  // namespace trimps
