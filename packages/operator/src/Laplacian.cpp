//! \file Laplacian.cpp
#include "trimps/operator/Laplacian.hpp"

#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

template <int Dim>
void laplacianOfScalar(const CellList<Dim>& neighbors, const LatticeConstants& kernel, const ScalarView& field,
                       const ScalarView& laplacian) {
  const double radius = kernel.radius;
  const double coefficient = 2.0 * Dim / (kernel.lambda * kernel.numberDensity);
  Kokkos::parallel_for(
      "trimps::Laplacian", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        double sum = 0.0;
        neighbors.forEachNeighbor(
            i, radius, [&](int j, const auto&, double r) { sum += (field(j) - field(i)) * weight(r, radius); });
        laplacian(i) = coefficient * sum;
      });
}

template <int Dim>
void viscousAcceleration(const CellList<Dim>& neighbors, const LatticeConstants& kernel, double kinematicViscosity,
                         const VectorView<Dim>& velocity, const IntView& kind, const VectorView<Dim>& acceleration) {
  const double radius = kernel.radius;
  const double coefficient = kinematicViscosity * 2.0 * Dim / (kernel.lambda * kernel.numberDensity);
  Kokkos::parallel_for(
      "trimps::Viscosity", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        SpaceVector<Dim> a = SpaceVector<Dim>::zero();
        if (isFluid(kind(i))) {
          neighbors.forEachNeighbor(i, radius, [&](int j, const auto&, double r) {
            const double w = weight(r, radius);
            for (int d = 0; d < Dim; ++d) a[d] += (velocity(j, d) - velocity(i, d)) * w;
          });
        }
        for (int d = 0; d < Dim; ++d) acceleration(i, d) = coefficient * a[d];
      });
}

// Both dimensions.
template void laplacianOfScalar(const CellList<2>& neighbors, const LatticeConstants& kernel, const ScalarView& field,
                                const ScalarView& laplacian);
template void viscousAcceleration(const CellList<2>& neighbors, const LatticeConstants& kernel,
                                  double kinematicViscosity, const VectorView<2>& velocity, const IntView& kind,
                                  const VectorView<2>& acceleration);
template void laplacianOfScalar(const CellList<3>& neighbors, const LatticeConstants& kernel, const ScalarView& field,
                                const ScalarView& laplacian);
template void viscousAcceleration(const CellList<3>& neighbors, const LatticeConstants& kernel,
                                  double kinematicViscosity, const VectorView<3>& velocity, const IntView& kind,
                                  const VectorView<3>& acceleration);

}  // namespace trimps
