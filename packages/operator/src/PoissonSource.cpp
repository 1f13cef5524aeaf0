//! \file PoissonSource.cpp
#include "trimps/operator/PoissonSource.hpp"

#include <cmath>

#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

void sourceMPS(const ScalarView& numberDensity, const LatticeConstants& kernel, double density, double dt,
               const IntView& kind, const ScalarView& source) {
  const double n0 = kernel.numberDensity;
  const double factor = density / (dt * dt);
  Kokkos::parallel_for(
      "trimps::SourceMPS", RangePolicy(0, numberDensity.extent(0)), KOKKOS_LAMBDA(const int i) {
        source(i) = carriesPressure(kind(i)) ? factor * (n0 - numberDensity(i)) / n0 : 0.0;  // eq. (4)
      });
}

void sourceHigherOrder(const CellList& neighbors, const LatticeConstants& kernel, double density, double dt,
                       const VectorView& velocity, const IntView& kind, const ScalarView& source) {
  const double radius = kernel.radius;
  const double factor = density / (kernel.numberDensity * dt);
  Kokkos::parallel_for(
      "trimps::SourceHigherOrder", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        double sum = 0.0;
        if (carriesPressure(kind(i))) {
          neighbors.forEachNeighbor(i, radius, [&](int j, double dx, double dy, double r) {
            const double approach = dx * (velocity(j, 0) - velocity(i, 0)) + dy * (velocity(j, 1) - velocity(i, 1));
            sum += radius / (r * r * r) * approach;  // -Dw_ij/Dt, eq. (16)
          });
        }
        source(i) = factor * sum;  // eq. (17), sign derived in the header
      });
}

void numberDensityRate(const CellList& neighbors, const LatticeConstants& kernel, const VectorView& velocity,
                       const IntView& kind, const ScalarView& rate) {
  const double radius = kernel.radius;
  Kokkos::parallel_for(
      "trimps::NumberDensityRate", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        double sum = 0.0;
        if (carriesPressure(kind(i))) {
          neighbors.forEachNeighbor(i, radius, [&](int j, double dx, double dy, double r) {
            const double approach = dx * (velocity(j, 0) - velocity(i, 0)) + dy * (velocity(j, 1) - velocity(i, 1));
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

void poissonSource(SourceModel model, const MpsParameters& parameters, double dt, const CellList& neighbors,
                   const ScalarView& numberDensity, const VectorView& velocity, const IntView& kind,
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

}  // namespace trimps
