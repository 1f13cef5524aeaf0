//! \file LatticeConstants.cpp
#include "trimps/particles/LatticeConstants.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "trimps/particles/Types.hpp"
#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

LatticeConstants computeLatticeConstants(int dimension, double spacing, double radius) {
  if (dimension != 2 && dimension != 3) {
    throw std::invalid_argument("computeLatticeConstants: the dimension must be 2 or 3, got " +
                                std::to_string(dimension));
  }
  if (!(spacing > 0.0) || !(radius > spacing)) {
    std::ostringstream msg;
    msg << "computeLatticeConstants: need spacing > 0 and radius > spacing (got spacing " << spacing << ", radius "
        << radius << ")";
    throw std::invalid_argument(msg.str());
  }
  // Lattice offsets with every component in [-reach, reach] cover every neighbour inside the
  // radius; offset k of side^dimension has its last (vertical) component fastest.
  const int reach = static_cast<int>(std::ceil(radius / spacing));
  const int side = 2 * reach + 1;
  const int count = dimension == 2 ? side * side : side * side * side;
  double weightSum = 0.0;
  double secondMoment = 0.0;
  double higherOrderSum = 0.0;
  double lowerHalfPull = 0.0;  // sum of w e_vertical over the neighbours below: the flat surface's
  Kokkos::parallel_reduce(
      "trimps::LatticeConstants", RangePolicy(0, count),
      KOKKOS_LAMBDA(const int k, double& w, double& r2w, double& hl, double& pull) {
        int offset[3] = {0, 0, 0};
        int rest = k;
        for (int d = dimension - 1; d >= 0; --d) {
          offset[d] = rest % side - reach;
          rest /= side;
        }
        int squares = 0;
        for (int d = 0; d < dimension; ++d) squares += offset[d] * offset[d];
        if (squares == 0) return;
        const int below = offset[dimension - 1];
        const double r2 = spacing * spacing * squares;
        const double r = std::sqrt(r2);
        const double wij = weight(r, radius);
        w += wij;
        r2w += r2 * wij;
        if (r < radius) hl += radius / (r2 * r);
        if (below < 0) pull += wij * (-below * spacing) / r;
      },
      weightSum, secondMoment, higherOrderSum, lowerHalfPull);
  LatticeConstants c;
  c.dimension = dimension;
  c.radius = radius;
  c.numberDensity = weightSum;
  c.lambda = secondMoment / weightSum;
  c.higherOrderSum = higherOrderSum;
  c.flatSurfaceAsymmetry = lowerHalfPull / weightSum;
  return c;
}

}  // namespace trimps
