//! \file ExplicitUpdate.cpp
#include "trimps/operator/ExplicitUpdate.hpp"

#include <cmath>

namespace trimps {

void predictVelocityAndPosition(double dt, const VectorView& viscousAcceleration, double gravityX, double gravityY,
                                const IntView& kind, const VectorView& velocity, const VectorView& position) {
  Kokkos::parallel_for(
      "trimps::Prediction", RangePolicy(0, kind.extent(0)), KOKKOS_LAMBDA(const int i) {
        if (!isFluid(kind(i))) return;
        velocity(i, 0) += dt * (viscousAcceleration(i, 0) + gravityX);
        velocity(i, 1) += dt * (viscousAcceleration(i, 1) + gravityY);
        position(i, 0) += dt * velocity(i, 0);
        position(i, 1) += dt * velocity(i, 1);
      });
}

void correctVelocityAndPosition(double dt, double density, const VectorView& pressureGradient, const IntView& kind,
                                const VectorView& velocity, const VectorView& position) {
  const double factor = -dt / density;
  Kokkos::parallel_for(
      "trimps::Correction", RangePolicy(0, kind.extent(0)), KOKKOS_LAMBDA(const int i) {
        if (!isFluid(kind(i))) return;
        const double ux = factor * pressureGradient(i, 0);
        const double uy = factor * pressureGradient(i, 1);
        velocity(i, 0) += ux;
        velocity(i, 1) += uy;
        position(i, 0) += dt * ux;
        position(i, 1) += dt * uy;
      });
}

double maximumFluidSpeed(const VectorView& velocity, const IntView& kind) {
  double fastest = 0.0;
  Kokkos::parallel_reduce(
      "trimps::MaximumSpeed", RangePolicy(0, kind.extent(0)),
      KOKKOS_LAMBDA(const int i, double& m) {
        if (!isFluid(kind(i))) return;
        const double s = std::sqrt(velocity(i, 0) * velocity(i, 0) + velocity(i, 1) * velocity(i, 1));
        m = s > m ? s : m;
      },
      Kokkos::Max<double>(fastest));
  return fastest;
}

}  // namespace trimps
