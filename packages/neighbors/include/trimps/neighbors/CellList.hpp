//! \file CellList.hpp
//! Cell-linked list of particle positions (count per cell, exclusive scan, fill) and the one
//! pair-iteration helper that every pair kernel uses, so the neighbour loop is written once (for
//! both dimensions).
#pragma once

#include <cmath>

#include "trimps/particles/Types.hpp"

namespace trimps {

//! Square (2D) or cubic (3D) cells of side cellSize over the bounding box of the positions. A
//! query radius must not exceed cellSize, so that the block of 3^Dim cells around a particle holds
//! all its neighbours.
//!
//! The build also keeps, per query particle, its candidates: the particles of that block closer
//! than cellSize at build time, in block order. Pair kernels walk these (about 30 at a radius of
//! 3.1 l0 in 2D) instead of the whole block (about 86), with the same neighbours in the same order,
//! so the results are bit for bit those of the block walk. Particles that have moved since the
//! build are seen at their current positions among the candidates: a pair is found when it is
//! within the radius now and was within cellSize at the build (the collision step's small radius
//! after the prediction's displacement is such a query).
template <int Dim>
class CellList {
 public:
  static constexpr int dimension = Dim;
  using Displacement = SpaceVector<Dim>;

  CellList() = default;

  //! Bins the positions; every particle is a query particle. Keeps a shallow copy of the view:
  //! kernels see the positions as they are when they run, so rebuild after particles move. Throws
  //! std::runtime_error on a non-finite position (a blown-up run) and std::invalid_argument on a
  //! non-positive cell size.
  void build(const VectorView<Dim>& position, double cellSize);

  //! Bins all positions (owned particles, then ghosts) but makes only the first numQueries
  //! (the owned ones) query particles: pair kernels run over i < size() and see every binned
  //! particle as a neighbour. Within a cell, particles are ordered by sortKey (the global id), and
  //! the grid is aligned to multiples of cellSize: so the neighbours of a particle come in the same
  //! order whatever the rank count or the local numbering, and so does every sum over them.
  //! withCandidates = false skips the candidate lists (their construction costs about two pair
  //! kernels): worth it for a list that serves one or two kernels only.
  void build(const VectorView<Dim>& position, double cellSize, int numQueries, const GlobalIdView& sortKey,
             bool withCandidates = true);

  double cellSize() const { return cellSize_; }
  int numCells() const {
    int cells = 1;
    for (int d = 0; d < Dim; ++d) cells *= numCells_[d];
    return cells;
  }
  //! Number of query particles (the range of a pair kernel).
  int size() const { return numQueries_; }
  //! Number of binned particles (queries and ghosts).
  int numBinned() const { return static_cast<int>(position_.extent(0)); }
  const VectorView<Dim>& position() const { return position_; }

  //! Calls f(j, rij, r) for every candidate j != i of i with 0 < r < radius, where the
  //! SpaceVector rij = r_j - r_i (j relative to i, as docs/methods.md writes r_ij) and r = |r_ij|.
  //! Neighbours come in a fixed order (cells by rows, x fastest, then by index within a cell), so
  //! every sum over them is deterministic. Exactly coincident pairs (r = 0) are skipped: the MPS
  //! kernel is singular there and the collision model is what keeps particles apart.
  template <class Function>
  KOKKOS_INLINE_FUNCTION void forEachNeighbor(const int i, const double radius, Function&& f) const {
    const Displacement ri = positionOf(i);
    const double radius2 = radius * radius;
    if (hasCandidates_ && i < numQueries_) {
      for (int k = candidateOffset_(i); k < candidateOffset_(i + 1); ++k) {
        const int j = candidate_(k);
        const Displacement rij = displacement(ri, j);
        const double r2 = squaredNorm(rij);
        if (r2 < radius2 && r2 > 0.0) f(j, rij, std::sqrt(r2));
      }
      return;
    }
    forEachInBlock(i, ri, radius2, [&](int j, const Displacement& rij, double r2) {
      if (r2 > 0.0) f(j, rij, std::sqrt(r2));
    });
  }

 private:
  KOKKOS_INLINE_FUNCTION Displacement positionOf(const int i) const {
    Displacement r;
    for (int d = 0; d < Dim; ++d) r[d] = position_(i, d);
    return r;
  }
  KOKKOS_INLINE_FUNCTION Displacement displacement(const Displacement& ri, const int j) const {
    Displacement rij;
    for (int d = 0; d < Dim; ++d) rij[d] = position_(j, d) - ri[d];
    return rij;
  }

  //! The walk over the block of 3^Dim cells around ri: calls f(j, rij, r^2) for every j != i with
  //! r^2 < radius2, coincident ones included (they may part before a later query). For particles
  //! that are not queries, and for building the candidates. Cells come z slowest, x fastest.
  template <class Function>
  KOKKOS_INLINE_FUNCTION void forEachInBlock(const int i, const Displacement& ri, const double radius2,
                                             Function&& f) const {
    int first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
    for (int d = 0; d < Dim; ++d) {
      const int c = cellCoordinate(ri[d], originCell_[d], numCells_[d]);
      first[d] = c > 0 ? c - 1 : 0;
      last[d] = c + 1 < numCells_[d] ? c + 1 : c;
    }
    for (int bz = first[2]; bz <= last[2]; ++bz) {
      for (int by = first[1]; by <= last[1]; ++by) {
        for (int bx = first[0]; bx <= last[0]; ++bx) {
          const int cell = (bz * numCells_[1] + by) * numCells_[0] + bx;
          for (int k = cellOffset_(cell); k < cellOffset_(cell + 1); ++k) {
            const int j = particleInCell_(k);
            if (j == i) continue;
            const Displacement rij = displacement(ri, j);
            const double r2 = squaredNorm(rij);
            if (r2 < radius2) f(j, rij, r2);
          }
        }
      }
    }
  }

  void buildCandidates();

  //! Cell index along one axis of coordinate x: floor(x / cellSize) on the global grid, minus the
  //! first cell of this list, clamped to the list.
  KOKKOS_INLINE_FUNCTION int cellCoordinate(double x, long long originCell, int numCells) const {
    const long long c = static_cast<long long>(std::floor(x * inverseCellSize_)) - originCell;
    return c < 0 ? 0 : (c >= numCells ? numCells - 1 : static_cast<int>(c));
  }
  //! The cell of particle i (its index in cellOffset_).
  KOKKOS_INLINE_FUNCTION int cellOf(const int i) const {
    int cell = 0;
    for (int d = Dim - 1; d >= 0; --d)
      cell = cell * numCells_[d] + cellCoordinate(position_(i, d), originCell_[d], numCells_[d]);
    return cell;
  }

  VectorView<Dim> position_;
  IntView cellOffset_;       // size numCells + 1: start of each cell's particles in particleInCell_
  IntView particleInCell_;   // particle indices grouped by cell, by ascending sort key within a cell
  IntView candidateOffset_;  // size numQueries + 1: start of each query particle's candidates
  IntView candidate_;        // per query particle, the particles within cellSize at the build, in block order
  long long originCell_[Dim] = {};
  int numQueries_ = 0;
  bool hasCandidates_ = false;
  double cellSize_ = 0.0, inverseCellSize_ = 0.0;
  int numCells_[Dim] = {};
};

}  // namespace trimps
