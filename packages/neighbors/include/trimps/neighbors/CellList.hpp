//! \file CellList.hpp
//! Cell-linked list of particle positions (count per cell, exclusive scan, fill) and the one
//! pair-iteration helper that every pair kernel uses, so the neighbour loop is written once.
#pragma once

#include <cmath>

#include "trimps/particles/Types.hpp"

namespace trimps {

//! Square cells of side cellSize over the bounding box of the positions. A query radius must not
//! exceed cellSize, so that the 3x3 block of cells around a particle holds all its neighbours.
//!
//! The build also keeps, per query particle, its candidates: the particles of that 3x3 block closer
//! than cellSize at build time, in block order. Pair kernels walk these (about 30 at a radius of
//! 3.1 l0) instead of the whole block (about 86), with the same neighbours in the same order, so
//! the results are bit for bit those of the block walk. Particles that have moved since the build
//! are seen at their current positions among the candidates: a pair is found when it is within
//! the radius now and was within cellSize at the build (the collision step's small radius after
//! the prediction's displacement is such a query).
class CellList {
 public:
  CellList() = default;

  //! Bins the positions; every particle is a query particle. Keeps a shallow copy of the view:
  //! kernels see the positions as they are when they run, so rebuild after particles move. Throws
  //! std::runtime_error on a non-finite position (a blown-up run) and std::invalid_argument on a
  //! non-positive cell size.
  void build(const VectorView& position, double cellSize);

  //! Bins all positions (owned particles, then ghosts) but makes only the first numQueries
  //! (the owned ones) query particles: pair kernels run over i < size() and see every binned
  //! particle as a neighbour. Within a cell, particles are ordered by sortKey (the global id), and
  //! the grid is aligned to multiples of cellSize: so the neighbours of a particle come in the same
  //! order whatever the rank count or the local numbering, and so does every sum over them.
  //! withCandidates = false skips the candidate lists (their construction costs about two pair
  //! kernels): worth it for a list that serves one or two kernels only.
  void build(const VectorView& position, double cellSize, int numQueries, const GlobalIdView& sortKey,
             bool withCandidates = true);

  double cellSize() const { return cellSize_; }
  int numCells() const { return numCellsX_ * numCellsY_; }
  //! Number of query particles (the range of a pair kernel).
  int size() const { return numQueries_; }
  //! Number of binned particles (queries and ghosts).
  int numBinned() const { return static_cast<int>(position_.extent(0)); }
  const VectorView& position() const { return position_; }

  //! Calls f(j, dx, dy, r) for every candidate j != i of i with 0 < r < radius, where
  //! (dx, dy) = r_j - r_i (j relative to i, as docs/methods.md writes r_ij) and r = |r_ij|.
  //! Neighbours come in a fixed order (cells row by row, particles by index within a cell), so
  //! every sum over them is deterministic. Exactly coincident pairs (r = 0) are skipped: the MPS
  //! kernel is singular there and the collision model is what keeps particles apart.
  template <class Function>
  KOKKOS_INLINE_FUNCTION void forEachNeighbor(const int i, const double radius, Function&& f) const {
    const double xi = position_(i, 0);
    const double yi = position_(i, 1);
    const double radius2 = radius * radius;
    if (hasCandidates_ && i < numQueries_) {
      for (int k = candidateOffset_(i); k < candidateOffset_(i + 1); ++k) {
        const int j = candidate_(k);
        const double dx = position_(j, 0) - xi;
        const double dy = position_(j, 1) - yi;
        const double r2 = dx * dx + dy * dy;
        if (r2 < radius2 && r2 > 0.0) f(j, dx, dy, std::sqrt(r2));
      }
      return;
    }
    forEachInBlock(i, xi, yi, radius2, [&](int j, double dx, double dy, double r2) {
      if (r2 > 0.0) f(j, dx, dy, std::sqrt(r2));
    });
  }

 private:
  //! The walk over the 3x3 block of cells around (xi, yi): calls f(j, dx, dy, r^2) for every
  //! j != i with r^2 < radius2, coincident ones included (they may part before a later query). For
  //! particles that are not queries, and for building the candidates.
  template <class Function>
  KOKKOS_INLINE_FUNCTION void forEachInBlock(const int i, const double xi, const double yi, const double radius2,
                                             Function&& f) const {
    const int cx = cellCoordinate(xi, originCellX_, numCellsX_);
    const int cy = cellCoordinate(yi, originCellY_, numCellsY_);
    for (int by = (cy > 0 ? cy - 1 : 0); by <= (cy + 1 < numCellsY_ ? cy + 1 : cy); ++by) {
      for (int bx = (cx > 0 ? cx - 1 : 0); bx <= (cx + 1 < numCellsX_ ? cx + 1 : cx); ++bx) {
        const int cell = by * numCellsX_ + bx;
        for (int k = cellOffset_(cell); k < cellOffset_(cell + 1); ++k) {
          const int j = particleInCell_(k);
          if (j == i) continue;
          const double dx = position_(j, 0) - xi;
          const double dy = position_(j, 1) - yi;
          const double r2 = dx * dx + dy * dy;
          if (r2 < radius2) f(j, dx, dy, r2);
        }
      }
    }
  }

  void buildCandidates();

  //! Cell column (or row) of coordinate x: floor(x / cellSize) on the global grid, minus the
  //! first cell of this list, clamped to the list.
  KOKKOS_INLINE_FUNCTION int cellCoordinate(double x, long long originCell, int numCells) const {
    const long long c = static_cast<long long>(std::floor(x * inverseCellSize_)) - originCell;
    return c < 0 ? 0 : (c >= numCells ? numCells - 1 : static_cast<int>(c));
  }

  VectorView position_;
  IntView cellOffset_;       // size numCells + 1: start of each cell's particles in particleInCell_
  IntView particleInCell_;   // particle indices grouped by cell, by ascending sort key within a cell
  IntView candidateOffset_;  // size numQueries + 1: start of each query particle's candidates
  IntView candidate_;        // per query particle, the particles within cellSize at the build, in block order
  long long originCellX_ = 0, originCellY_ = 0;
  int numQueries_ = 0;
  bool hasCandidates_ = false;
  double cellSize_ = 0.0, inverseCellSize_ = 0.0;
  int numCellsX_ = 0, numCellsY_ = 0;
};

}  // namespace trimps
