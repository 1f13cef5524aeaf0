//! \file ParticleShifting.cpp
#include "trimps/operator/ParticleShifting.hpp"

#include <cmath>

#include "SymmetricMatrix.hpp"
#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

template <int Dim>
ShiftReport shiftParticles(const CellList<Dim>& neighbors, const LatticeConstants& kernel, double spacing,
                           double coefficient, double limit, double dt, const IntView& kind, const IntView& freeSurface,
                           const VectorView<Dim>& velocity, const VectorView<Dim>& position,
                           const VectorView<Dim>& shift, const VectorView<Dim>& velocityChange) {
  const double radius = kernel.radius;
  const double inverseN0 = 1.0 / kernel.numberDensity;
  const double largest = limit * spacing;
  const double diffusion = coefficient * spacing * dt;  // times |u_i|
  ShiftReport report;
  Kokkos::parallel_reduce(
      "trimps::ShiftVector", RangePolicy(0, neighbors.size()),
      KOKKOS_LAMBDA(const int i, int& count, double& longest) {
        for (int d = 0; d < Dim; ++d) shift(i, d) = 0.0;
        if (!isFluid(kind(i))) return;
        SpaceVector<Dim> concentration = SpaceVector<Dim>::zero(), f = SpaceVector<Dim>::zero();
        bool nearSurface = freeSurface(i) != 0;
        neighbors.forEachNeighbor(i, radius, [&](int j, const SpaceVector<Dim>& rij, double r) {
          const double c = radius / (r * r * r);
          for (int d = 0; d < Dim; ++d) concentration[d] += c * rij[d];
          const double w = weight(r, radius);
          for (int d = 0; d < Dim; ++d) f[d] += w * rij[d] / r;
          nearSurface = nearSurface || freeSurface(j) != 0;
        });
        const double speed = std::sqrt(squaredNorm(vectorAt(velocity, i)));
        SpaceVector<Dim> s;
        for (int d = 0; d < Dim; ++d) s[d] = -diffusion * speed * inverseN0 * concentration[d];
        const double fLength = std::sqrt(squaredNorm(f));
        if (nearSurface && fLength > 0.0) {  // keep only the tangential part: e = -F / |F| is the normal
          SpaceVector<Dim> e;
          for (int d = 0; d < Dim; ++d) e[d] = f[d] / fLength;
          double normal = s[0] * e[0];
          for (int d = 1; d < Dim; ++d) normal += s[d] * e[d];
          for (int d = 0; d < Dim; ++d) s[d] -= normal * e[d];
        }
        const double length = std::sqrt(squaredNorm(s));
        if (length > largest) {
          for (int d = 0; d < Dim; ++d) s[d] *= largest / length;
        }
        for (int d = 0; d < Dim; ++d) shift(i, d) = s[d];
        if (length > 0.0) ++count;
        const double moved = length < largest ? length : largest;
        longest = moved > longest ? moved : longest;
      },
      report.shifted, Kokkos::Max<double>(report.largestShift));
  // The velocity at the new position, from the velocities before any particle moved.
  Kokkos::parallel_for(
      "trimps::ShiftVelocityCorrection", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d) velocityChange(i, d) = 0.0;
        bool shifted = false;
        for (int d = 0; d < Dim; ++d) shifted = shifted || shift(i, d) != 0.0;
        if (!isFluid(kind(i)) || !shifted) return;
        // grad u = B M^{-1}: B_ab = sum s du_a dx_b, M_bc = sum s dx_b dx_c (s = w / r^2) over the fluid
        // neighbours, exact for a linear velocity on any arrangement that spans the space (the
        // corrective matrix of GC, with the fluid's own neighbours: wall velocities are not the flow's).
        double b[Dim][Dim] = {};
        SymmetricMatrix<Dim> m = SymmetricMatrix<Dim>::zero();
        neighbors.forEachNeighbor(i, radius, [&](int j, const SpaceVector<Dim>& rij, double r) {
          if (!isFluid(kind(j))) return;
          const double s = weight(r, radius) / (r * r);
          for (int a = 0; a < Dim; ++a) {
            const double du = velocity(j, a) - velocity(i, a);
            for (int c = 0; c < Dim; ++c) b[a][c] += s * du * rij[c];
          }
          for (int a = 0; a < Dim; ++a) {
            for (int c = a; c < Dim; ++c) m(a, c) += s * rij[a] * rij[c];
          }
        });
        // Neighbours along one line (or plane, in 3D) only: no correction. The determinant is
        // judged against the isotropic matrix of the same trace; in 2D, (trace / 2)^2 as written.
        const double det = determinant(m);
        double trace = m(0, 0);
        for (int d = 1; d < Dim; ++d) trace += m(d, d);
        const double threshold = Dim == 2 ? 0.01 * 0.25 * trace * trace : 0.01 * isotropicDeterminant(m);
        if (!(det > threshold)) return;
        const SymmetricMatrix<Dim> inverseM = inverse(m, det);
        for (int a = 0; a < Dim; ++a) {  // du_a = sum_c g_ac shift_c, g_ac = d u_a / d x_c = sum_e B_ae M^-1_ec
          double change = 0.0;
          for (int c = 0; c < Dim; ++c) {
            double g = b[a][0] * inverseM(0, c);
            for (int e = 1; e < Dim; ++e) g += b[a][e] * inverseM(e, c);
            change = c == 0 ? g * shift(i, 0) : change + g * shift(i, c);
          }
          velocityChange(i, a) = change;
        }
      });
  Kokkos::parallel_for(
      "trimps::ShiftUpdate", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d) position(i, d) += shift(i, d);
        for (int d = 0; d < Dim; ++d) velocity(i, d) += velocityChange(i, d);
      });
  return report;
}

// Both dimensions.
template ShiftReport shiftParticles(const CellList<2>& neighbors, const LatticeConstants& kernel, double spacing,
                                    double coefficient, double limit, double dt, const IntView& kind,
                                    const IntView& freeSurface, const VectorView<2>& velocity,
                                    const VectorView<2>& position, const VectorView<2>& shift,
                                    const VectorView<2>& velocityChange);
template ShiftReport shiftParticles(const CellList<3>& neighbors, const LatticeConstants& kernel, double spacing,
                                    double coefficient, double limit, double dt, const IntView& kind,
                                    const IntView& freeSurface, const VectorView<3>& velocity,
                                    const VectorView<3>& position, const VectorView<3>& shift,
                                    const VectorView<3>& velocityChange);

}  // namespace trimps
