//! \file PoissonSource.cpp
#include "trimps/operator/PoissonSource.hpp"

#include <cmath>

#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

namespace {

//! r_ij . (u_j - u_i), x first: -r Dr/Dt of the pair.
template <int Dim>
KOKKOS_INLINE_FUNCTION double approachRate(const SpaceVector<Dim>& rij, const VectorView<Dim>& velocity, int i, int j) {
  double rate = rij[0] * (velocity(j, 0) - velocity(i, 0));
  for (int d = 1; d < Dim; ++d) rate += rij[d] * (velocity(j, d) - velocity(i, d));
  return rate;
}

}  // namespace

void sourceMPS(const ScalarView& numberDensity, const LatticeConstants& kernel, double density, double dt,
               const IntView& kind, const ScalarView& source) {
  const double n0 = kernel.numberDensity;
  const double factor = density / (dt * dt);
  Kokkos::parallel_for(
      "trimps::SourceMPS", RangePolicy(0, numberDensity.extent(0)), KOKKOS_LAMBDA(const int i) {
        source(i) = carriesPressure(kind(i)) ? factor * (n0 - numberDensity(i)) / n0 : 0.0;  // eq. (4)
      });
}

template <int Dim>
void sourceHigherOrder(const CellList<Dim>& neighbors, const LatticeConstants& kernel, double density, double dt,
                       const VectorView<Dim>& velocity, const IntView& kind, const ScalarView& source) {
  const double radius = kernel.radius;
  const double factor = density / (kernel.numberDensity * dt);
  Kokkos::parallel_for(
      "trimps::SourceHigherOrder", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        double sum = 0.0;
        if (carriesPressure(kind(i))) {
          neighbors.forEachNeighbor(i, radius, [&](int j, const SpaceVector<Dim>& rij, double r) {
            const double approach = approachRate(rij, velocity, i, j);
            sum += radius / (r * r * r) * approach;  // -Dw_ij/Dt, eq. (16)
          });
        }
        source(i) = factor * sum;  // eq. (17), sign derived in the header
      });
}

template <int Dim>
void numberDensityRate(const CellList<Dim>& neighbors, const LatticeConstants& kernel, const VectorView<Dim>& velocity,
                       const IntView& kind, const ScalarView& rate) {
  const double radius = kernel.radius;
  Kokkos::parallel_for(
      "trimps::NumberDensityRate", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        double sum = 0.0;
        if (carriesPressure(kind(i))) {
          neighbors.forEachNeighbor(i, radius, [&](int j, const SpaceVector<Dim>& rij, double r) {
            const double approach = approachRate(rij, velocity, i, j);
            sum -= radius / (r * r * r) * approach;  // Dw_ij/Dt, eq. (16)
          });
        }
        rate(i) = sum;
      });
}

void addErrorCompensation(const LatticeConstants& kernel, double density, double dt,
                          const ScalarView& startNumberDensity, const ScalarView& startRate, const IntView& kind,
                          const ScalarView& source, const IntView& freeSurface, bool skipWalls) {
  const double n0 = kernel.numberDensity;
  const double factor = density / (n0 * dt);
  const bool skipSurface = freeSurface.extent(0) > 0;
  Kokkos::parallel_for(
      "trimps::SourceErrorCompensation", RangePolicy(0, source.extent(0)), KOKKOS_LAMBDA(const int i) {
        if (!carriesPressure(kind(i)) || (skipSurface && freeSurface(i) != 0)) return;
        if (skipWalls && !isFluid(kind(i))) return;
        const double error = (startNumberDensity(i) - n0) / n0;
        const double rate = startRate(i);
        source(i) -= factor * (std::fabs(error) * rate + std::fabs(rate) * error);
      });
}

template <int Dim>
void poissonSource(SourceModel model, const MpsParameters& parameters, double dt, const CellList<Dim>& neighbors,
                   const ScalarView& numberDensity, const VectorView<Dim>& velocity, const IntView& kind,
                   const ScalarView& work, const ScalarView& source, const IntView& freeSurface,
                   bool wallDivergenceOnly) {
  const auto& kernel = parameters.numberDensityKernel;
  if (model == SourceModel::MPS) {
    sourceMPS(numberDensity, kernel, parameters.density, dt, kind, source);
    if (wallDivergenceOnly) {
      sourceHigherOrder(neighbors, kernel, parameters.density, dt, velocity, kind, work);
      Kokkos::parallel_for(
          "trimps::SourceWallDivergence", RangePolicy(0, source.extent(0)),
          KOKKOS_LAMBDA(const int i) { source(i) = isFluid(kind(i)) ? source(i) : work(i); });
    }
  } else {
    sourceHigherOrder(neighbors, kernel, parameters.density, dt, velocity, kind, source);
    const double gamma = parameters.mixedSourceCoefficient;
    if (gamma != 0.0) {
      sourceMPS(numberDensity, kernel, parameters.density, dt, kind, work);
      Kokkos::parallel_for(
          "trimps::SourceMixed", RangePolicy(0, source.extent(0)), KOKKOS_LAMBDA(const int i) {
            if (!wallDivergenceOnly || isFluid(kind(i))) source(i) += gamma * work(i);
          });
    }
  }
  if (freeSurface.extent(0) == 0) return;
  Kokkos::parallel_for(
      "trimps::SourceOffSurface", RangePolicy(0, source.extent(0)),
      KOKKOS_LAMBDA(const int i) { source(i) = freeSurface(i) != 0 ? 0.0 : source(i); });
}

// Both dimensions.
template void sourceHigherOrder(const CellList<2>& neighbors, const LatticeConstants& kernel, double density, double dt,
                                const VectorView<2>& velocity, const IntView& kind, const ScalarView& source);
template void numberDensityRate(const CellList<2>& neighbors, const LatticeConstants& kernel,
                                const VectorView<2>& velocity, const IntView& kind, const ScalarView& rate);
template void poissonSource(SourceModel model, const MpsParameters& parameters, double dt, const CellList<2>& neighbors,
                            const ScalarView& numberDensity, const VectorView<2>& velocity, const IntView& kind,
                            const ScalarView& work, const ScalarView& source, const IntView& freeSurface,
                            bool wallDivergenceOnly);
template void sourceHigherOrder(const CellList<3>& neighbors, const LatticeConstants& kernel, double density, double dt,
                                const VectorView<3>& velocity, const IntView& kind, const ScalarView& source);
template void numberDensityRate(const CellList<3>& neighbors, const LatticeConstants& kernel,
                                const VectorView<3>& velocity, const IntView& kind, const ScalarView& rate);
template void poissonSource(SourceModel model, const MpsParameters& parameters, double dt, const CellList<3>& neighbors,
                            const ScalarView& numberDensity, const VectorView<3>& velocity, const IntView& kind,
                            const ScalarView& work, const ScalarView& source, const IntView& freeSurface,
                            bool wallDivergenceOnly);

}  // namespace trimps
