//! \file FreeSurface.cpp
#include "trimps/operator/NumberDensity.hpp"

#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

int detectFreeSurface(const ScalarView& numberDensity, const IntView& kind, double referenceNumberDensity,
                      double threshold, const IntView& freeSurface) {
  const double limit = threshold * referenceNumberDensity;
  int count = 0;
  Kokkos::parallel_reduce(
      "trimps::FreeSurface", RangePolicy(0, numberDensity.extent(0)),
      KOKKOS_LAMBDA(const int i, int& flagged) {
        const int onSurface = carriesPressure(kind(i)) && numberDensity(i) < limit ? 1 : 0;
        freeSurface(i) = onSurface;
        flagged += onSurface;
      },
      count);
  return count;
}

template <int Dim>
void auxiliaryVector(const CellList<Dim>& neighbors, const LatticeConstants& kernel, const VectorView<Dim>& asymmetry) {
  const double radius = kernel.radius;
  const double inverseN0 = 1.0 / kernel.numberDensity;
  Kokkos::parallel_for(
      "trimps::AuxiliaryVector", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        SpaceVector<Dim> f = SpaceVector<Dim>::zero();
        neighbors.forEachNeighbor(i, radius, [&](int, const SpaceVector<Dim>& rij, double r) {
          const double s = weight(r, radius) / r;
          for (int d = 0; d < Dim; ++d) f[d] += s * rij[d];
        });
        for (int d = 0; d < Dim; ++d) asymmetry(i, d) = inverseN0 * f[d];
      });
}

template <int Dim>
int detectFreeSurfaceByAsymmetry(const ScalarView& numberDensity, const VectorView<Dim>& asymmetry, const IntView& kind,
                                 const LatticeConstants& kernel, double threshold, double asymmetryThreshold,
                                 double thinFilmThreshold, const IntView& freeSurface) {
  const double limit = threshold * kernel.numberDensity;
  const double film = thinFilmThreshold * kernel.numberDensity;
  const double pull = asymmetryThreshold * kernel.flatSurfaceAsymmetry;
  const double pull2 = pull * pull;
  int count = 0;
  Kokkos::parallel_reduce(
      "trimps::FreeSurfaceByAsymmetry", RangePolicy(0, freeSurface.extent(0)),
      KOKKOS_LAMBDA(const int i, int& flagged) {
        const double n = numberDensity(i);
        const double f2 = squaredNorm(vectorAt(asymmetry, i));
        const int onSurface = carriesPressure(kind(i)) && n < limit && (f2 >= pull2 || n < film) ? 1 : 0;
        freeSurface(i) = onSurface;
        flagged += onSurface;
      },
      count);
  return count;
}

template <int Dim>
int markSpacePotential(const VectorView<Dim>& asymmetry, const LatticeConstants& kernel, double asymmetryThreshold,
                       const IntView& freeSurface) {
  const double pull = asymmetryThreshold * kernel.flatSurfaceAsymmetry;
  const double pull2 = pull * pull;
  int count = 0;
  Kokkos::parallel_reduce(
      "trimps::MarkSpacePotential", RangePolicy(0, freeSurface.extent(0)),
      KOKKOS_LAMBDA(const int i, int& marked) {
        const double f2 = squaredNorm(vectorAt(asymmetry, i));
        if (freeSurface(i) == surfaceDirichlet && f2 >= pull2) {
          freeSurface(i) = surfaceSpacePotential;
          ++marked;
        }
      },
      count);
  return count;
}

// Both dimensions.
template void auxiliaryVector(const CellList<2>& neighbors, const LatticeConstants& kernel,
                              const VectorView<2>& asymmetry);
template int detectFreeSurfaceByAsymmetry(const ScalarView& numberDensity, const VectorView<2>& asymmetry,
                                          const IntView& kind, const LatticeConstants& kernel, double threshold,
                                          double asymmetryThreshold, double thinFilmThreshold,
                                          const IntView& freeSurface);
template int markSpacePotential(const VectorView<2>& asymmetry, const LatticeConstants& kernel,
                                double asymmetryThreshold, const IntView& freeSurface);
template void auxiliaryVector(const CellList<3>& neighbors, const LatticeConstants& kernel,
                              const VectorView<3>& asymmetry);
template int detectFreeSurfaceByAsymmetry(const ScalarView& numberDensity, const VectorView<3>& asymmetry,
                                          const IntView& kind, const LatticeConstants& kernel, double threshold,
                                          double asymmetryThreshold, double thinFilmThreshold,
                                          const IntView& freeSurface);
template int markSpacePotential(const VectorView<3>& asymmetry, const LatticeConstants& kernel,
                                double asymmetryThreshold, const IntView& freeSurface);

}  // namespace trimps
