//! \file NumberDensityTest.cpp
//! Particle number density n_i = sum_{j != i} w(r_ij) (eq. 13) and free-surface detection
//! n*_i < beta n0 (step 3 of docs/methods.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "LatticeFixtures.hpp"
#include "trimps/operator/NumberDensity.hpp"
#include "trimps/particles/LatticeConstants.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

std::vector<double> numberDensityOf(const Cloud& cloud, double radius) {
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, radius);
  ScalarView n("n", cloud.size());
  computeNumberDensity(list, radius, n);
  return toHost(n);
}

//! Interior lattice particles have n = n0 (computeLatticeConstants sums the same lattice) for
//! r_e = 2.1, 3.1 and 4.0 l0. Tolerance 1e-12 relative: at most 48 positive terms summed in a
//! different order (~1e-14), plus the rounding of the positions x0 + a l0 changing each r by
//! ~eps |x| / l0 ~ 1e-14 relative.
TEST(NumberDensity, InteriorLatticeParticleHasReferenceNumberDensity) {
  const double l0 = 0.004;
  const int side = 13;
  Cloud cloud;
  cloud.addBlock(side, side, l0, 0.31, -0.07, kFluid);
  for (const double reOverL0 : {2.1, 3.1, 4.0}) {
    const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
    const int reach = static_cast<int>(std::ceil(reOverL0));
    const std::vector<double> n = numberDensityOf(cloud, k.radius);
    for (int b = reach; b < side - reach; ++b)
      for (int a = reach; a < side - reach; ++a)
        ASSERT_NEAR(n[b * side + a], k.numberDensity, 1e-12 * k.numberDensity) << reOverL0 << " " << a << " " << b;
    // the corner particle sees only a quarter of the neighbourhood (plus the two half-axes)
    EXPECT_LT(n[0], 0.5 * k.numberDensity);
  }
}

//! On a jittered cloud with every kind, n_i equals a brute-force sum over all particles (every
//! kind counts), relative 1e-13 (positive terms, different order only).
TEST(NumberDensity, MatchesBruteForceOnJitteredCloud) {
  const double l0 = 0.01, re = 3.1 * l0;
  Cloud cloud;
  cloud.addBlock(12, 9, l0, 0.0, 0.0, kFluid);
  std::mt19937 rng(5);
  cloud.jitter(0.3 * l0, rng);
  for (int i = 0; i < cloud.size(); i += 3) cloud.kind[i] = i % 2 ? kWall : kDummy;
  const std::vector<double> n = numberDensityOf(cloud, re);
  for (int i = 0; i < cloud.size(); ++i) {
    double expected = 0.0;
    forEachNeighbourBruteForce(cloud, i, re, [&](int, double, double, double r) { expected += kernel(r, re); });
    EXPECT_NEAR(n[i], expected, 1e-13 * expected) << i;
  }
}

//! A 12 x 10 fluid block, r_e = 2.1 l0, beta = 0.97: exactly the outermost ring is flagged.
//! By hand: an edge particle misses the row behind it, (0,-1), (+-1,-1), (0,-2), i.e.
//! 1.1 + 2 x 0.4849 + 0.05 = 2.12 of n0 = 6.54 (32% < 97%); a second-row particle misses only
//! (0,-2), w = 0.05 (0.8%), and the second-row corner (-2,0) and (0,-2) (1.5%): not flagged.
TEST(FreeSurface, FlagsOuterRingOfBlockOnly) {
  const double l0 = 0.004;
  const int nx = 12, ny = 10;
  Cloud cloud;
  cloud.addBlock(nx, ny, l0, 0.0, 0.0, kFluid);
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  ScalarView n = toView(numberDensityOf(cloud, k.radius));
  IntView flags("freeSurface", cloud.size());
  const int count = detectFreeSurface(n, toParticles(cloud).kind, k.numberDensity, 0.97, flags);
  const std::vector<int> f = toHost(flags);
  int expectedCount = 0;
  for (int b = 0; b < ny; ++b) {
    for (int a = 0; a < nx; ++a) {
      const bool outer = a == 0 || b == 0 || a == nx - 1 || b == ny - 1;
      expectedCount += outer;
      EXPECT_EQ(f[b * nx + a], outer ? 1 : 0) << a << " " << b;
    }
  }
  EXPECT_EQ(count, expectedCount);
  EXPECT_EQ(expectedCount, 2 * (nx + ny) - 4);
}

//! In a tank (fluid, two wall layers, two dummy layers, built by hand in LatticeFixtures.hpp)
//! only the top row of fluid and wall particles is flagged: walls and dummies complete every other
//! neighbourhood (same hand sums as above), and the outer dummy layers, whose number density is far
//! below beta n0, are never flagged because they carry no pressure unknown.
TEST(FreeSurface, NeverFlagsDummiesAndOnlyTheTopOfATank) {
  const double l0 = 0.004;
  const int width = 8, depth = 6;
  const Cloud cloud = tank(width, depth, 0, l0);
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  const std::vector<double> nHost = numberDensityOf(cloud, k.radius);
  IntView flags("freeSurface", cloud.size());
  const int count = detectFreeSurface(toView(nHost), toParticles(cloud).kind, k.numberDensity, 0.97, flags);
  const std::vector<int> f = toHost(flags);
  int expectedCount = 0, lowDummies = 0;
  for (int i = 0; i < cloud.size(); ++i) {
    const int b = static_cast<int>(std::lround(cloud.y[i] / l0));
    const bool expected = cloud.kind[i] != kDummy && b == depth - 1;
    expectedCount += expected;
    EXPECT_EQ(f[i], expected ? 1 : 0) << "particle " << i << " kind " << cloud.kind[i] << " row " << b;
    if (cloud.kind[i] == kDummy && nHost[i] < 0.97 * k.numberDensity) ++lowDummies;
  }
  EXPECT_EQ(count, expectedCount);
  EXPECT_EQ(expectedCount, width + 4);  // the fluid row and the two wall columns on each side
  EXPECT_GT(lowDummies, 0);             // the test really has dummies that would be flagged
}

}  // namespace
