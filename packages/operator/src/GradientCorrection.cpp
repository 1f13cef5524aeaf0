//! \file GradientCorrection.cpp
#include "trimps/operator/GradientCorrection.hpp"

#include "SymmetricMatrix.hpp"
#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

template <int Dim>
int correctiveMatrix(const CellList<Dim>& neighbors, const LatticeConstants& kernel, double determinantFloor,
                     const IntView& kind, const SymmetricTensorView<Dim>& correction) {
  const double radius = kernel.radius;
  const double inverseN0 = 1.0 / kernel.numberDensity;
  // On a full lattice M = I / Dim: its determinant Dim^-Dim, its inverse Dim I (the fallback).
  double latticeDeterminant = 1.0;
  for (int d = 0; d < Dim; ++d) latticeDeterminant /= Dim;
  const double diagonal = Dim;
  int fallbacks = 0;
  Kokkos::parallel_reduce(
      "trimps::CorrectiveMatrix", RangePolicy(0, neighbors.size()),
      KOKKOS_LAMBDA(const int i, int& count) {
        for (int a = 0; a < Dim; ++a) {
          for (int b = a; b < Dim; ++b) correction(i, symmetricIndex<Dim>(a, b)) = a == b ? diagonal : 0.0;
        }
        if (!carriesPressure(kind(i))) return;
        SymmetricMatrix<Dim> m = SymmetricMatrix<Dim>::zero();
        neighbors.forEachNeighbor(i, radius, [&](int j, const SpaceVector<Dim>& rij, double r) {
          if (!carriesPressure(kind(j))) return;
          const double s = weight(r, radius) / (r * r);
          for (int a = 0; a < Dim; ++a) {
            for (int b = a; b < Dim; ++b) m(a, b) += s * rij[a] * rij[b];
          }
        });
        for (int k = 0; k < symmetricComponents<Dim>; ++k) m.entry[k] *= inverseN0;
        const double det = determinant(m);
        if (!(det >= determinantFloor * latticeDeterminant)) {
          ++count;
          return;
        }
        const SymmetricMatrix<Dim> c = inverse(m, det);
        for (int k = 0; k < symmetricComponents<Dim>; ++k) correction(i, k) = c.entry[k];
      },
      fallbacks);
  return fallbacks;
}

template <int Dim>
void applyCorrectiveMatrix(const SymmetricTensorView<Dim>& correction, const VectorView<Dim>& gradient) {
  const double inverseD = 1.0 / Dim;
  Kokkos::parallel_for(
      "trimps::ApplyCorrectiveMatrix", RangePolicy(0, correction.extent(0)), KOKKOS_LAMBDA(const int i) {
        SpaceVector<Dim> g;
        for (int d = 0; d < Dim; ++d) g[d] = gradient(i, d);
        for (int a = 0; a < Dim; ++a) {
          double sum = correction(i, symmetricIndex<Dim>(a, 0)) * g[0];
          for (int b = 1; b < Dim; ++b) sum += correction(i, symmetricIndex<Dim>(a, b)) * g[b];
          gradient(i, a) = inverseD * sum;
        }
      });
}

// Both dimensions.
template int correctiveMatrix(const CellList<2>& neighbors, const LatticeConstants& kernel, double determinantFloor,
                              const IntView& kind, const SymmetricTensorView<2>& correction);
template void applyCorrectiveMatrix(const SymmetricTensorView<2>& correction, const VectorView<2>& gradient);
template int correctiveMatrix(const CellList<3>& neighbors, const LatticeConstants& kernel, double determinantFloor,
                              const IntView& kind, const SymmetricTensorView<3>& correction);
template void applyCorrectiveMatrix(const SymmetricTensorView<3>& correction, const VectorView<3>& gradient);

}  // namespace trimps
