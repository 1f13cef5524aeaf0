//! \file DynamicStabilization.cpp
#include "trimps/operator/DynamicStabilization.hpp"

namespace trimps {

template <int Dim>
int applyDynamicStabilization(const CellList<Dim>& neighbors, double distance, double dt, const IntView& kind,
                              const VectorView<Dim>& velocity, const VectorView<Dim>& position,
                              const VectorView<Dim>& displacement) {
  int pairs = 0;
  Kokkos::parallel_reduce(
      "trimps::DynamicStabilization", RangePolicy(0, neighbors.size()),
      KOKKOS_LAMBDA(const int i, int& count) {
        SpaceVector<Dim> move = SpaceVector<Dim>::zero();
        if (isFluid(kind(i))) {
          neighbors.forEachNeighbor(i, distance, [&](int j, const SpaceVector<Dim>& rij, double r) {
            const double share = isFluid(kind(j)) ? 0.5 : 1.0;
            const double push = share * (distance - r) / r;  // of r_ij, so the move is (distance - r) e_ij
            for (int d = 0; d < Dim; ++d) move[d] -= push * rij[d];
            ++count;
          });
        }
        for (int d = 0; d < Dim; ++d) displacement(i, d) = move[d];
      },
      pairs);
  if (pairs == 0) return 0;
  const double inverseDt = 1.0 / dt;
  Kokkos::parallel_for(
      "trimps::DynamicStabilizationUpdate", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d) position(i, d) += displacement(i, d);
        for (int d = 0; d < Dim; ++d) velocity(i, d) += inverseDt * displacement(i, d);
      });
  return pairs;
}

// Both dimensions.
template int applyDynamicStabilization(const CellList<2>& neighbors, double distance, double dt, const IntView& kind,
                                       const VectorView<2>& velocity, const VectorView<2>& position,
                                       const VectorView<2>& displacement);
template int applyDynamicStabilization(const CellList<3>& neighbors, double distance, double dt, const IntView& kind,
                                       const VectorView<3>& velocity, const VectorView<3>& position,
                                       const VectorView<3>& displacement);

}  // namespace trimps
