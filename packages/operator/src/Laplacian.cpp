//! \file Laplacian.cpp
#include "trimps/operator/Laplacian.hpp"

#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

void laplacianOfScalar(const CellList& neighbors, const LatticeConstants& kernel, const ScalarView& field,
                       const ScalarView& laplacian) {
  const double radius = kernel.radius;
  const double coefficient = 2.0 * spaceDim / (kernel.lambda * kernel.numberDensity);
  Kokkos::parallel_for(
      "trimps::Laplacian", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        double sum = 0.0;
        neighbors.forEachNeighbor(
            i, radius, [&](int j, double, double, double r) { sum += (field(j) - field(i)) * weight(r, radius); });
        laplacian(i) = coefficient * sum;
      });
}

void viscousAcceleration(const CellList& neighbors, const LatticeConstants& kernel, double kinematicViscosity,
                         const VectorView& velocity, const IntView& kind, const VectorView& acceleration) {
  const double radius = kernel.radius;
  const double coefficient = kinematicViscosity * 2.0 * spaceDim / (kernel.lambda * kernel.numberDensity);
  Kokkos::parallel_for(
      "trimps::Viscosity", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        double ax = 0.0, ay = 0.0;
        if (isFluid(kind(i))) {
          neighbors.forEachNeighbor(i, radius, [&](int j, double, double, double r) {
            const double w = weight(r, radius);
            ax += (velocity(j, 0) - velocity(i, 0)) * w;
            ay += (velocity(j, 1) - velocity(i, 1)) * w;
          });
        }
        acceleration(i, 0) = coefficient * ax;
        acceleration(i, 1) = coefficient * ay;
      });
}

}  // namespace trimps
