//! \file NumberDensity.cpp
#include "trimps/operator/NumberDensity.hpp"

#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

template <int Dim>
void computeNumberDensity(const CellList<Dim>& neighbors, double radius, const ScalarView& numberDensity) {
  Kokkos::parallel_for(
      "trimps::NumberDensity", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        double n = 0.0;  // eq. (13)
        neighbors.forEachNeighbor(i, radius, [&](int, const auto&, double r) { n += weight(r, radius); });
        numberDensity(i) = n;
      });
}

// Both dimensions.
template void computeNumberDensity(const CellList<2>& neighbors, double radius, const ScalarView& numberDensity);
template void computeNumberDensity(const CellList<3>& neighbors, double radius, const ScalarView& numberDensity);

}  // namespace trimps
