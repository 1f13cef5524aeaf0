//! \file GradientCorrectionTest.cpp
//! The gradient correction GC (GradientCorrection.hpp) and the Difference gradient
//! (PressureGradient.hpp): C_i = M_i^{-1}, M_i = (1/n0) sum_j w r_ij r_ij^T / r^2 over the
//! pressure-carrying neighbours, and the corrected gradient (1/n0) C_i sum_j (...) r_ij w / r^2.
//!
//! Why the Difference form with GC is exact for a linear field p = p0 + g . r on ANY arrangement:
//! p_j - p_i = g . r_ij, so sum_j (p_j - p_i) r_ij w / r^2 = (sum_j w r_ij r_ij^T / r^2) g = n0 M_i g,
//! and (1/n0) C_i n0 M_i g = g. On a full square lattice M = I / d (x <-> y symmetry and the odd
//! moments vanish), so C = d I and GC is the identity there. On a line of particles M has rank one,
//! det M = 0, and the kernel must fall back to d I.
//!
//! Why GC breaks momentum conservation: the CMPS pair term F_ij = (pair bracket) r_ij w / r^2 is
//! antisymmetric, F_ji = -F_ij, so sum_i sum_j F_ij = 0. With GC the pair contributes C_i F_ij to i
//! and C_j F_ji = -C_j F_ij to j: the sum is (C_i - C_j) F_ij, zero only where C_i = C_j.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include "LatticeFixtures.hpp"
#include "trimps/operator/GradientCorrection.hpp"
#include "trimps/operator/PressureGradient.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kFloor = 0.1;  // MpsParameters::correctionDeterminantFloor's default

using Tensor = std::array<double, 3>;  // xx, xy, yy

struct Corrected {
  std::vector<Tensor> correction;
  int fallbacks = 0;
};

Corrected correctionOf(const Cloud& cloud, const LatticeConstants& k, double floor = kFloor) {
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, k.radius);
  SymmetricTensorView<2> c("correction", cloud.size());
  Corrected out;
  out.fallbacks = correctiveMatrix(list, k, floor, p.kind, c);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c);
  for (int i = 0; i < cloud.size(); ++i) out.correction.push_back({h(i, 0), h(i, 1), h(i, 2)});
  return out;
}

//! The gradient of the model through pressureGradient (the driver's entry point), with GC when
//! withCorrection is set (correctiveMatrix of the same neighbour list, default floor).
std::vector<Vec2> gradientOf(const Cloud& cloud, const LatticeConstants& k, GradientModel model,
                             const std::vector<double>& pressure, bool withCorrection) {
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, k.radius);
  ScalarView work("work", cloud.size()), minimum("minimum", cloud.size());
  VectorView<2> gradient("gradient", cloud.size());
  SymmetricTensorView<2> correction;
  if (withCorrection) {
    correction = SymmetricTensorView<2>("correction", cloud.size());
    correctiveMatrix(list, k, kFloor, p.kind, correction);
  }
  pressureGradient(model, CmpsMinimum::Global, list, k, false, toView(pressure), p.kind, work, minimum, gradient,
                   nullptr, correction);
  return toHost(gradient);
}

// ||C||_inf and the condition number of the symmetric 2x2 matrix C (that of M is the same).
double infinityNorm(const Tensor& c) {
  return std::max(std::abs(c[0]) + std::abs(c[1]), std::abs(c[1]) + std::abs(c[2]));
}
double conditionNumber(const Tensor& c) {
  const double mean = 0.5 * (c[0] + c[2]), half = std::hypot(0.5 * (c[0] - c[2]), c[1]);
  return (mean + half) / (mean - half);
}

//! (a) On every interior particle of a full lattice (complete neighbourhood) the corrective matrix
//! is d I = 2 I, for r_e = 2.1 and 3.1 l0, so GC leaves any gradient unchanged there: the corrected
//! CMPS gradient of an arbitrary (random) pressure equals the uncorrected one. No particle of the
//! whole block falls back (even the corner, with a quarter neighbourhood, has det M = 0.18 x the
//! lattice's at r_e = 2.1 l0: the floor 0.1 is not hit by a straight boundary).
//! Tolerance 1e-12 (of d, and of |grad p| for the gradients): M sums at most 28 positive terms
//! (~28 eps), the positions x0 + a l0 are rounded by eps |x| ~ 25 eps l0 here, which perturbs every
//! r_ij by ~1e-14 relative, and inverting a matrix of condition number 1 adds a few eps: 1e-12
//! leaves a margin of 100 over the measured largest deviation (1.0e-14, printed). A wrong 1/n0, a
//! neighbour kind left out or M returned instead of its inverse (I / 2) is O(1).
TEST(GradientCorrection, IsDTimesIdentityOnFullLatticeInterior) {
  const double l0 = 0.004;
  const int side = 21;
  Cloud cloud;
  cloud.addBlock(side, side, l0, 0.1, 0.05, kFluid);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> random(500.0, 5000.0);
  std::vector<double> pressure(cloud.size());
  for (double& p : pressure) p = random(rng);
  double worst = 0.0;
  for (const double reOverL0 : {2.1, 3.1}) {
    const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
    const int reach = static_cast<int>(std::ceil(reOverL0));
    const Corrected c = correctionOf(cloud, k);
    EXPECT_EQ(c.fallbacks, 0) << "r_e = " << reOverL0;
    const std::vector<Vec2> plain = gradientOf(cloud, k, GradientModel::CMPS, pressure, false);
    const std::vector<Vec2> corrected = gradientOf(cloud, k, GradientModel::CMPS, pressure, true);
    int checked = 0;
    for (int b = reach; b < side - reach; ++b) {
      for (int a = reach; a < side - reach; ++a) {
        const int i = b * side + a;
        const Tensor& m = c.correction[i];
        worst = std::max({worst, std::abs(m[0] - spaceDim), std::abs(m[1]), std::abs(m[2] - spaceDim)});
        ASSERT_NEAR(m[0], spaceDim, 1e-12 * spaceDim) << "r_e = " << reOverL0 << ", (" << a << ", " << b << ")";
        ASSERT_NEAR(m[1], 0.0, 1e-12 * spaceDim) << "r_e = " << reOverL0 << ", (" << a << ", " << b << ")";
        ASSERT_NEAR(m[2], spaceDim, 1e-12 * spaceDim) << "r_e = " << reOverL0 << ", (" << a << ", " << b << ")";
        const double size = std::hypot(plain[i].x, plain[i].y);
        ASSERT_GT(size, 0.0);
        ASSERT_NEAR(corrected[i].x, plain[i].x, 1e-12 * size) << i;
        ASSERT_NEAR(corrected[i].y, plain[i].y, 1e-12 * size) << i;
        ++checked;
      }
    }
    EXPECT_EQ(checked, (side - 2 * reach) * (side - 2 * reach));
  }
  std::cout << "lattice interior: max |C - d I| = " << worst << "\n";
}

//! (b) Jittered particles (independent offsets up to 0.2 l0 per component), linear pressure
//! p = p0 + g . r: the Difference form with GC reproduces g on every interior particle, and in fact
//! on every particle that did not fall back (the exactness argument of the file comment needs no
//! symmetry; a jittered corner may fall back (measured: one at r_e = 2.1 l0, none at 3.1 l0), none
//! of the interior ones may), for
//! r_e = 2.1 and 3.1 l0. Tolerance: a forward-error bound, 4 (N + 4) eps x
//! [(d / n0) sum_j (|p_j| + |p_i|) w / r] x ||C||_inf / d for the sum (the p0 parts cancel, so its
//! round-off scales with |p|, not with the result), plus 4 (N + 4) eps cond(M) |g| for the
//! round-off of C itself (measured largest error with GC: 1e-14 relative, printed). Without GC the
//! same particles have errors of O(jitter): the mean relative error over the interior must exceed 1%
//! (measured 15.5% at r_e = 2.1 l0, 8.6% at 3.1 l0, printed) and stay below 100% (a consistent
//! first-order error, not garbage): twelve orders of magnitude above the corrected case.
TEST(GradientCorrection, DifferenceFormWithCorrectionIsExactForLinearFieldsOnJitteredParticles) {
  const double l0 = 0.004, jitter = 0.2;
  const int side = 17;
  const double p0 = 2000.0, gx = 30.0, gy = -9810.0;
  const double gSize = std::hypot(gx, gy);
  for (const double reOverL0 : {2.1, 3.1}) {
    Cloud cloud;
    cloud.addBlock(side, side, l0, 0.1, 0.05, kFluid);
    std::mt19937 rng(reOverL0 < 3.0 ? 21 : 22);
    cloud.jitter(jitter * l0, rng);
    std::vector<double> pressure(cloud.size());
    for (int i = 0; i < cloud.size(); ++i) pressure[i] = p0 + gx * cloud.x[i] + gy * cloud.y[i];
    const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
    const Corrected c = correctionOf(cloud, k);
    const std::vector<Vec2> corrected = gradientOf(cloud, k, GradientModel::Difference, pressure, true);
    const std::vector<Vec2> plain = gradientOf(cloud, k, GradientModel::Difference, pressure, false);
    double worstCorrected = 0.0, meanPlain = 0.0;
    int interior = 0, fellBack = 0;
    const int reach = static_cast<int>(std::ceil(reOverL0)) + 1;  // + 1: the jitter may pull a site out
    for (int i = 0; i < cloud.size(); ++i) {
      const int a = i % side, b = i / side;
      const bool isInterior = a >= reach && a < side - reach && b >= reach && b < side - reach;
      const Tensor& m = c.correction[i];
      if (m[0] == spaceDim && m[1] == 0.0 && m[2] == spaceDim) {  // fell back (assigned, so exact)
        ++fellBack;
        ASSERT_FALSE(isInterior) << "interior particle " << i << " fell back";
        continue;
      }
      double scale = 0.0;
      int terms = 0;
      forEachNeighbourBruteForce(cloud, i, k.radius, [&](int j, double, double, double r) {
        scale += (std::abs(pressure[j]) + std::abs(pressure[i])) * kernel(r, k.radius) / r;
        ++terms;
      });
      const double bound =
          4.0 * (terms + 4) * kEps *
          (spaceDim / k.numberDensity * scale * infinityNorm(m) / spaceDim + conditionNumber(m) * gSize);
      ASSERT_NEAR(corrected[i].x, gx, bound) << "r_e = " << reOverL0 << ", i = " << i;
      ASSERT_NEAR(corrected[i].y, gy, bound) << "r_e = " << reOverL0 << ", i = " << i;
      worstCorrected = std::max(worstCorrected, std::hypot(corrected[i].x - gx, corrected[i].y - gy) / gSize);
      if (isInterior) {
        meanPlain += std::hypot(plain[i].x - gx, plain[i].y - gy) / gSize;
        ++interior;
      }
    }
    EXPECT_EQ(fellBack, c.fallbacks);
    EXPECT_LE(fellBack, 4);
    meanPlain /= interior;
    std::cout << "r_e = " << reOverL0 << " l0, jitter " << jitter << " l0: relative error of the difference gradient "
              << "with GC at most " << worstCorrected << " (" << fellBack << " fallback(s)), without GC mean "
              << meanPlain << " (interior)\n";
    EXPECT_GT(meanPlain, 0.01);
    EXPECT_LT(meanPlain, 1.0);
  }
}

//! (c) Fallback: where the pressure-carrying neighbours lie on one line, M has rank one (det = 0 in
//! exact arithmetic, round-off ~eps x det(I/d) for a tilted line, far below the floor 0.1 x det(I/d)),
//! and the kernel must return the lattice's C = d I exactly (it assigns it) and count the particle:
//! a horizontal line of 8 fluid particles, a line of 6 at 30 degrees, a lone pair and a single
//! particle with no neighbour all fall back (8 + 6 + 2 + 1 = 17). A layer of DUMMY particles l0
//! below the horizontal line must not rescue it: dummies carry no pressure and are left out of M
//! (they are also never counted, and get d I). The corrected gradient there is the uncorrected one
//! bit for bit (C / d = I exactly). Exact comparisons: the values are assigned, not computed.
TEST(GradientCorrection, CollinearNeighboursFallBackToTheLatticeMatrix) {
  const double l0 = 0.01;
  Cloud cloud;
  std::vector<int> expectedFallback;
  for (int a = 0; a < 8; ++a) expectedFallback.push_back(cloud.add(a * l0, 0.0, kFluid));
  for (int a = -1; a < 9; ++a) cloud.add(a * l0, -l0, kDummy);
  const double angle = M_PI / 6.0;
  for (int a = 0; a < 6; ++a)
    expectedFallback.push_back(cloud.add(0.3 + a * l0 * std::cos(angle), 0.1 + a * l0 * std::sin(angle), kFluid));
  expectedFallback.push_back(cloud.add(0.0, 0.3, kFluid));
  expectedFallback.push_back(cloud.add(0.7 * l0, 0.3 + 0.7 * l0, kWall));  // a fluid-wall pair
  expectedFallback.push_back(cloud.add(0.5, 0.5, kFluid));                 // alone
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  const Corrected c = correctionOf(cloud, k);
  EXPECT_EQ(c.fallbacks, static_cast<int>(expectedFallback.size()));
  EXPECT_EQ(c.fallbacks, 17);
  for (int i = 0; i < cloud.size(); ++i) {
    EXPECT_EQ(c.correction[i][0], spaceDim) << i;
    EXPECT_EQ(c.correction[i][1], 0.0) << i;
    EXPECT_EQ(c.correction[i][2], spaceDim) << i;
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> random(0.0, 1000.0);
  std::vector<double> pressure(cloud.size());
  for (double& p : pressure) p = random(rng);
  const std::vector<Vec2> plain = gradientOf(cloud, k, GradientModel::Difference, pressure, false);
  const std::vector<Vec2> corrected = gradientOf(cloud, k, GradientModel::Difference, pressure, true);
  for (int i : expectedFallback) {
    EXPECT_EQ(corrected[i].x, plain[i].x) << i;
    EXPECT_EQ(corrected[i].y, plain[i].y) << i;
  }
  EXPECT_NE(plain[expectedFallback[0]].x, 0.0);  // the comparison is not between zeros

  // The same horizontal line with the layer below made of WALL particles is a two-row strip with a
  // regular M: its 8 fluid particles must not fall back (so the count above really comes from the
  // dummies' exclusion). The strip's two end wall particles do fall back, correctly: each sees only
  // (1, 0), (2, 0) and (1, 1): det M = 0.0065, 0.026 of the lattice's 1/4 at r_e = 2.1 l0, below
  // the floor 0.1; hence 17 - 8 + 2.
  Cloud strip = cloud;
  for (int i = 0; i < strip.size(); ++i)
    if (strip.kind[i] == kDummy) strip.kind[i] = kWall;
  const Corrected s = correctionOf(strip, k);
  for (int n = 0; n < 8; ++n) EXPECT_NE(s.correction[expectedFallback[n]][0], spaceDim) << n;
  EXPECT_EQ(s.fallbacks, 17 - 8 + 2);
}

struct Imbalance {
  double worst = 0.0, least = INFINITY;
  void add(double r) {
    worst = std::max(worst, r);
    least = std::min(least, r);
  }
};

//! (d) Momentum: on a jittered block (offsets up to 0.2 l0) with a random positive pressure
//! (1000 to 5000 Pa), the imbalance |sum_i grad p_i| / sum_i |grad p_i| (all particles fluid, equal
//! masses: the net pressure force over the total) is
//!   CMPS without GC: round-off, < 1e-12 (the antisymmetry argument of PressureGradientTest; the
//!     pair terms are exact negatives, only the summation of ~4000 terms rounds; measured 8e-17);
//!   CMPS with GC: clearly not zero, > 1e-4 (measured 6.0e-3 to 1.1e-2, printed; the file comment
//!     gives the residue (C_i - C_j) F_ij, which is O(jitter) per pair and random in sign, hence
//!     ~1/sqrt(#pairs) of the total after summation). This pins the documentation's statement that
//!     GC breaks exact momentum conservation: the threshold is eight orders of magnitude above the
//!     CMPS bound 1e-12 (twelve above its measured round-off) and a factor 60 below the smallest
//!     value measured;
//!   Difference with GC: printed for reference (measured 0.07 to 0.15; the difference pair term
//!     (p_j - p_i) r_ij is symmetric in (i, j), not antisymmetric, so it does not conserve momentum
//!     with or without GC).
//! 3 seeds x r_e = 2.1, 3.1 l0 (fixed seeds: deterministic).
TEST(GradientCorrection, BreaksMomentumConservationOfCmps) {
  const double l0 = 0.004;
  Imbalance cmps, cmpsCorrected, differenceCorrected;
  for (const unsigned seed : {1u, 2u, 3u}) {
    Cloud cloud;
    cloud.addBlock(16, 16, l0, -0.02, 0.3, kFluid);
    std::mt19937 rng(seed);
    cloud.jitter(0.2 * l0, rng);
    std::uniform_real_distribution<double> random(1000.0, 5000.0);
    std::vector<double> pressure(cloud.size());
    for (double& p : pressure) p = random(rng);
    for (const double reOverL0 : {2.1, 3.1}) {
      const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
      auto ratio = [&](GradientModel model, bool gc) {
        const std::vector<Vec2> g = gradientOf(cloud, k, model, pressure, gc);
        double sx = 0.0, sy = 0.0, total = 0.0;
        for (const Vec2& v : g) {
          sx += v.x;
          sy += v.y;
          total += std::hypot(v.x, v.y);
        }
        EXPECT_GT(total, 0.0);
        return std::hypot(sx, sy) / total;
      };
      SCOPED_TRACE("seed " + std::to_string(seed) + ", r_e = " + std::to_string(reOverL0));
      const double plain = ratio(GradientModel::CMPS, false);
      const double corrected = ratio(GradientModel::CMPS, true);
      EXPECT_LT(plain, 1e-12);
      EXPECT_GT(corrected, 1e-4);
      cmps.add(plain);
      cmpsCorrected.add(corrected);
      differenceCorrected.add(ratio(GradientModel::Difference, true));
    }
  }
  std::cout << "|sum grad p| / sum |grad p| on jittered blocks (0.2 l0): CMPS at most " << cmps.worst << "; CMPS + GC "
            << cmpsCorrected.least << " to " << cmpsCorrected.worst << "; Difference + GC " << differenceCorrected.least
            << " to " << differenceCorrected.worst << "\n";
}

}  // namespace
