//! \file LatticeConstants.cpp
#include "trimps/particles/LatticeConstants.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "trimps/particles/Types.hpp"
#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

LatticeConstants computeLatticeConstants(double spacing, double radius) {
  if (!(spacing > 0.0) || !(radius > spacing)) {
    std::ostringstream msg;
    msg << "computeLatticeConstants: need spacing > 0 and radius > spacing (got spacing " << spacing << ", radius "
        << radius << ")";
    throw std::invalid_argument(msg.str());
  }
  // Lattice offsets (a, b) with |a|, |b| <= reach cover every neighbour inside the radius.
  const int reach = static_cast<int>(std::ceil(radius / spacing));
  const int side = 2 * reach + 1;
  double weightSum = 0.0;
  double secondMoment = 0.0;
  double higherOrderSum = 0.0;
  double lowerHalfPull = 0.0;  // sum of w e_y over the neighbours below (b < 0): the flat surface's
  Kokkos::parallel_reduce(
      "trimps::LatticeConstants", RangePolicy(0, side * side),
      KOKKOS_LAMBDA(const int k, double& w, double& r2w, double& hl, double& pull) {
        const int a = k / side - reach;
        const int b = k % side - reach;
        if (a == 0 && b == 0) return;
        const double r2 = spacing * spacing * (a * a + b * b);
        const double r = std::sqrt(r2);
        const double wij = weight(r, radius);
        w += wij;
        r2w += r2 * wij;
        if (r < radius) hl += radius / (r2 * r);
        if (b < 0) pull += wij * (-b * spacing) / r;
      },
      weightSum, secondMoment, higherOrderSum, lowerHalfPull);
  LatticeConstants c;
  c.radius = radius;
  c.numberDensity = weightSum;
  c.lambda = secondMoment / weightSum;
  c.higherOrderSum = higherOrderSum;
  c.flatSurfaceAsymmetry = lowerHalfPull / weightSum;
  return c;
}

}  // namespace trimps
