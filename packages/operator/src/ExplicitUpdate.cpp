//! \file ExplicitUpdate.cpp
#include "trimps/operator/ExplicitUpdate.hpp"

#include <cmath>

namespace trimps {

template <int Dim>
void predictVelocityAndPosition(double dt, const VectorView<Dim>& viscousAcceleration, const SpaceVector<Dim>& gravity,
                                const IntView& kind, const VectorView<Dim>& velocity, const VectorView<Dim>& position) {
  Kokkos::parallel_for(
      "trimps::Prediction", RangePolicy(0, kind.extent(0)), KOKKOS_LAMBDA(const int i) {
        if (!isFluid(kind(i))) return;
        for (int d = 0; d < Dim; ++d) velocity(i, d) += dt * (viscousAcceleration(i, d) + gravity[d]);
        for (int d = 0; d < Dim; ++d) position(i, d) += dt * velocity(i, d);
      });
}

template <int Dim>
void correctVelocityAndPosition(double dt, double density, const VectorView<Dim>& pressureGradient, const IntView& kind,
                                const VectorView<Dim>& velocity, const VectorView<Dim>& position) {
  const double factor = -dt / density;
  Kokkos::parallel_for(
      "trimps::Correction", RangePolicy(0, kind.extent(0)), KOKKOS_LAMBDA(const int i) {
        if (!isFluid(kind(i))) return;
        for (int d = 0; d < Dim; ++d) {
          const double change = factor * pressureGradient(i, d);
          velocity(i, d) += change;
          position(i, d) += dt * change;
        }
      });
}

template <int Dim>
double maximumFluidSpeed(const VectorView<Dim>& velocity, const IntView& kind) {
  double fastest = 0.0;
  Kokkos::parallel_reduce(
      "trimps::MaximumSpeed", RangePolicy(0, kind.extent(0)),
      KOKKOS_LAMBDA(const int i, double& m) {
        if (!isFluid(kind(i))) return;
        double speed2 = velocity(i, 0) * velocity(i, 0);
        for (int d = 1; d < Dim; ++d) speed2 += velocity(i, d) * velocity(i, d);
        const double s = std::sqrt(speed2);
        m = s > m ? s : m;
      },
      Kokkos::Max<double>(fastest));
  return fastest;
}

// Both dimensions.
template void predictVelocityAndPosition(double dt, const VectorView<2>& viscousAcceleration,
                                         const SpaceVector<2>& gravity, const IntView& kind,
                                         const VectorView<2>& velocity, const VectorView<2>& position);
template void correctVelocityAndPosition(double dt, double density, const VectorView<2>& pressureGradient,
                                         const IntView& kind, const VectorView<2>& velocity,
                                         const VectorView<2>& position);
template double maximumFluidSpeed(const VectorView<2>& velocity, const IntView& kind);
template void predictVelocityAndPosition(double dt, const VectorView<3>& viscousAcceleration,
                                         const SpaceVector<3>& gravity, const IntView& kind,
                                         const VectorView<3>& velocity, const VectorView<3>& position);
template void correctVelocityAndPosition(double dt, double density, const VectorView<3>& pressureGradient,
                                         const IntView& kind, const VectorView<3>& velocity,
                                         const VectorView<3>& position);
template double maximumFluidSpeed(const VectorView<3>& velocity, const IntView& kind);

}  // namespace trimps
