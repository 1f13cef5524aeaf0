//! \file ParticleShifting.cpp
#include "trimps/operator/ParticleShifting.hpp"

#include <cmath>

#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

ShiftReport shiftParticles(const CellList& neighbors, const LatticeConstants& kernel, double spacing,
                           double coefficient, double limit, double dt, const IntView& kind, const IntView& freeSurface,
                           const VectorView& velocity, const VectorView& position, const VectorView& shift,
                           const VectorView& velocityChange) {
  const double radius = kernel.radius;
  const double inverseN0 = 1.0 / kernel.numberDensity;
  const double largest = limit * spacing;
  const double diffusion = coefficient * spacing * dt;  // times |u_i|
  ShiftReport report;
  Kokkos::parallel_reduce(
      "trimps::ShiftVector", RangePolicy(0, neighbors.size()),
      KOKKOS_LAMBDA(const int i, int& count, double& longest) {
        shift(i, 0) = 0.0;
        shift(i, 1) = 0.0;
        if (!isFluid(kind(i))) return;
        double cx = 0.0, cy = 0.0, fx = 0.0, fy = 0.0;
        bool nearSurface = freeSurface(i) != 0;
        neighbors.forEachNeighbor(i, radius, [&](int j, double dx, double dy, double r) {
          const double c = radius / (r * r * r);
          cx += c * dx;
          cy += c * dy;
          const double w = weight(r, radius);
          fx += w * dx / r;
          fy += w * dy / r;
          nearSurface = nearSurface || freeSurface(j) != 0;
        });
        const double speed = std::sqrt(velocity(i, 0) * velocity(i, 0) + velocity(i, 1) * velocity(i, 1));
        double sx = -diffusion * speed * inverseN0 * cx;
        double sy = -diffusion * speed * inverseN0 * cy;
        const double f = std::sqrt(fx * fx + fy * fy);
        if (nearSurface && f > 0.0) {  // keep only the tangential part: e = -F / |F| is the normal
          const double ex = fx / f, ey = fy / f;
          const double normal = sx * ex + sy * ey;
          sx -= normal * ex;
          sy -= normal * ey;
        }
        const double length = std::sqrt(sx * sx + sy * sy);
        if (length > largest) {
          sx *= largest / length;
          sy *= largest / length;
        }
        shift(i, 0) = sx;
        shift(i, 1) = sy;
        if (length > 0.0) ++count;
        const double moved = length < largest ? length : largest;
        longest = moved > longest ? moved : longest;
      },
      report.shifted, Kokkos::Max<double>(report.largestShift));
  // The velocity at the new position, from the velocities before any particle moved.
  Kokkos::parallel_for(
      "trimps::ShiftVelocityCorrection", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        velocityChange(i, 0) = 0.0;
        velocityChange(i, 1) = 0.0;
        if (!isFluid(kind(i)) || (shift(i, 0) == 0.0 && shift(i, 1) == 0.0)) return;
        // grad u = B M^{-1}: B_ab = sum s du_a dx_b, M_bc = sum s dx_b dx_c (s = w / r^2) over the fluid
        // neighbours, exact for a linear velocity on any arrangement that spans the plane (the
        // corrective matrix of GC, with the fluid's own neighbours: wall velocities are not the flow's).
        double bxx = 0.0, bxy = 0.0, byx = 0.0, byy = 0.0, mxx = 0.0, mxy = 0.0, myy = 0.0;
        neighbors.forEachNeighbor(i, radius, [&](int j, double dx, double dy, double r) {
          if (!isFluid(kind(j))) return;
          const double s = weight(r, radius) / (r * r);
          const double du = velocity(j, 0) - velocity(i, 0), dv = velocity(j, 1) - velocity(i, 1);
          bxx += s * du * dx;
          bxy += s * du * dy;
          byx += s * dv * dx;
          byy += s * dv * dy;
          mxx += s * dx * dx;
          mxy += s * dx * dy;
          myy += s * dy * dy;
        });
        const double det = mxx * myy - mxy * mxy;
        const double trace = mxx + myy;
        if (!(det > 0.01 * 0.25 * trace * trace)) return;  // neighbours along one line only: no correction
        const double ixx = myy / det, ixy = -mxy / det, iyy = mxx / det;
        const double gxx = bxx * ixx + bxy * ixy, gxy = bxx * ixy + bxy * iyy;  // g_ab = d u_a / d x_b
        const double gyx = byx * ixx + byy * ixy, gyy = byx * ixy + byy * iyy;
        velocityChange(i, 0) = gxx * shift(i, 0) + gxy * shift(i, 1);
        velocityChange(i, 1) = gyx * shift(i, 0) + gyy * shift(i, 1);
      });
  Kokkos::parallel_for(
      "trimps::ShiftUpdate", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        position(i, 0) += shift(i, 0);
        position(i, 1) += shift(i, 1);
        velocity(i, 0) += velocityChange(i, 0);
        velocity(i, 1) += velocityChange(i, 1);
      });
  return report;
}

}  // namespace trimps
