//! \file Collision.cpp
#include "trimps/operator/Collision.hpp"

namespace trimps {

template <int Dim>
int applyCollisions(const CellList<Dim>& neighbors, double collisionRadius, double restitution, double dt,
                    const IntView& kind, const VectorView<Dim>& velocity, const VectorView<Dim>& position,
                    const VectorView<Dim>& velocityChange) {
  int collisions = 0;
  Kokkos::parallel_reduce(
      "trimps::Collision", RangePolicy(0, neighbors.size()),
      KOKKOS_LAMBDA(const int i, int& count) {
        SpaceVector<Dim> du = SpaceVector<Dim>::zero();
        if (isFluid(kind(i))) {
          neighbors.forEachNeighbor(i, collisionRadius, [&](int j, const SpaceVector<Dim>& rij, double r) {
            SpaceVector<Dim> e;
            for (int d = 0; d < Dim; ++d) e[d] = rij[d] / r;
            double approach = (velocity(j, 0) - velocity(i, 0)) * e[0];
            for (int d = 1; d < Dim; ++d) approach += (velocity(j, d) - velocity(i, d)) * e[d];
            if (approach >= 0.0) return;
            const double share = isFluid(kind(j)) ? 0.5 * (1.0 + restitution) : (1.0 + restitution);
            for (int d = 0; d < Dim; ++d) du[d] += share * approach * e[d];
            ++count;
          });
        }
        for (int d = 0; d < Dim; ++d) velocityChange(i, d) = du[d];
      },
      collisions);
  if (collisions == 0) return 0;
  Kokkos::parallel_for(
      "trimps::CollisionUpdate", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d) velocity(i, d) += velocityChange(i, d);
        for (int d = 0; d < Dim; ++d) position(i, d) += dt * velocityChange(i, d);
      });
  return collisions;
}

// Both dimensions.
template int applyCollisions(const CellList<2>& neighbors, double collisionRadius, double restitution, double dt,
                             const IntView& kind, const VectorView<2>& velocity, const VectorView<2>& position,
                             const VectorView<2>& velocityChange);
template int applyCollisions(const CellList<3>& neighbors, double collisionRadius, double restitution, double dt,
                             const IntView& kind, const VectorView<3>& velocity, const VectorView<3>& position,
                             const VectorView<3>& velocityChange);

}  // namespace trimps
