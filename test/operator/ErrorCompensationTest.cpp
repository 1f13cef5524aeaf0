//! \file ErrorCompensationTest.cpp
//! The error-compensating source ECS (PoissonSource.hpp): the number-density rate
//! (Dn/Dt)_i = -sum_{j != i} (r_e / r^3) r_ij . u_ij (eq. 16 summed) and
//!   s_i -= (rho / (n0 dt)) [ |eps_i| (Dn/Dt)_i + |(Dn/Dt)_i| eps_i ],  eps_i = (n_i - n0) / n0.
//! The PPE is <lap p> = s, and a pressure maximum has <lap p> < 0: a correction that must push
//! particles apart must make s more negative. The bracket is eps |rate| + rate |eps|: positive when
//! eps and rate are both positive (compressed and still compressing), negative when both are
//! negative, and exactly zero when they have opposite signs (the error is already being undone) or
//! either vanishes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "LatticeFixtures.hpp"
#include "trimps/operator/PoissonSource.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::vector<double> rateOf(const Cloud& cloud, const LatticeConstants& k) {
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, k.radius);
  ScalarView rate("rate", cloud.size());
  numberDensityRate(list, k, p.velocity, p.kind, rate);
  return toHost(rate);
}

//! A uniformly compressing field u = -e (r - r_c) on a lattice: u_ij = -e r_ij, so every pair
//! term is -(r_e / r^3)(-e r^2) = e r_e / r > 0 and the rate is positive on every particle with a
//! neighbour; on the interior it is e r_e S with S = sum_j 1 / r over the lattice shells (r_e = 2.1
//! l0: 4 / 1 + 4 / sqrt2 + 4 / 2, in units of 1 / l0). Tolerance 1e-12 relative: one-signed terms
//! (no cancellation), and forming u_j - u_i loses ~eps |r - r_c| / l0 ~ 1e-14 relative.
TEST(NumberDensityRate, IsPositiveForUniformCompression) {
  const double l0 = 0.004, e = 2.5;
  const int side = 13;
  Cloud cloud;
  cloud.addBlock(side, side, l0, 0.2, 0.1, kFluid);
  const double xc = 0.2 + 6.3 * l0, yc = 0.1 + 5.8 * l0;
  for (int i = 0; i < cloud.size(); ++i) {
    cloud.u[i] = -e * (cloud.x[i] - xc);
    cloud.v[i] = -e * (cloud.y[i] - yc);
  }
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  const std::vector<double> rate = rateOf(cloud, k);
  const double S = (4.0 + 4.0 / std::sqrt(2.0) + 4.0 / 2.0) / l0;
  const double expected = e * k.radius * S;
  for (int i = 0; i < cloud.size(); ++i) {
    EXPECT_GT(rate[i], 0.0) << i;
    const int a = i % side, b = i / side;
    if (a >= 3 && a < side - 3 && b >= 3 && b < side - 3) {
      EXPECT_NEAR(rate[i], expected, 1e-12 * expected) << i;
    }
  }
  // and an expanding field (e < 0) gives the opposite sign everywhere
  for (int i = 0; i < cloud.size(); ++i) {
    cloud.u[i] = -cloud.u[i];
    cloud.v[i] = -cloud.v[i];
  }
  for (const double r : rateOf(cloud, k)) EXPECT_LT(r, 0.0);
}

//! On a jittered cloud (0.2 l0) with fluid, wall and dummy particles and a random velocity, the rate
//! equals the brute-force -sum_j (r_e / r^3) r_ij . u_ij over EVERY neighbour kind within r_e (n
//! counts all kinds), and is 0 on dummy particles; for r_e = 2.1 and 3.1 l0. Tolerance: forward-error
//! bound 4 (N + 4) eps sum |terms| (the terms have both signs).
TEST(NumberDensityRate, MatchesBruteForceOnJitteredParticles) {
  const double l0 = 0.004;
  Cloud cloud;
  cloud.addBlock(14, 12, l0, 0.0, 0.0, kFluid);
  std::mt19937 rng(17);
  cloud.jitter(0.2 * l0, rng);
  std::uniform_real_distribution<double> velocity(-0.5, 0.5);
  std::uniform_int_distribution<int> kindOf(0, 9);
  int dummies = 0;
  for (int i = 0; i < cloud.size(); ++i) {
    cloud.u[i] = velocity(rng);
    cloud.v[i] = velocity(rng);
    const int r = kindOf(rng);
    cloud.kind[i] = r < 6 ? kFluid : (r < 8 ? kWall : kDummy);
    dummies += cloud.kind[i] == kDummy;
  }
  ASSERT_GT(dummies, 0);
  for (const double reOverL0 : {2.1, 3.1}) {
    const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
    const std::vector<double> rate = rateOf(cloud, k);
    for (int i = 0; i < cloud.size(); ++i) {
      if (!carriesPressure(cloud.kind[i])) {
        EXPECT_EQ(rate[i], 0.0) << i;
        continue;
      }
      double sum = 0.0, size = 0.0;
      int terms = 0;
      forEachNeighbourBruteForce(cloud, i, k.radius, [&](int j, double dx, double dy, double r) {
        const double term = -k.radius / (r * r * r) * (dx * (cloud.u[j] - cloud.u[i]) + dy * (cloud.v[j] - cloud.v[i]));
        sum += term;
        size += std::abs(term);
        ++terms;
      });
      EXPECT_NEAR(rate[i], sum, 4.0 * (terms + 4) * kEps * size) << "r_e = " << reOverL0 << ", i = " << i;
    }
  }
}

struct EcsCase {
  double numberDensity, rate;
};

//! addErrorCompensation on a handful of particles with prescribed n and Dn/Dt, from a non-zero
//! source (so "adds nothing" means "leaves it bit for bit"):
//!  * n = n0 and rate = 0: nothing; also n = n0 alone and rate = 0 alone (each term is a product of
//!    the two), and opposite signs (eps |rate| + rate |eps| = 0 exactly: e r - r e rounds to 0);
//!  * compressed (n > n0) and compressing (rate > 0): the source decreases (pressure maximum);
//!    expanded and expanding: it increases;
//!  * a dummy particle is left alone whatever its n and rate;
//!  * the exact formula for one particle by hand: rho = 1000, dt = 2e-4, n0 from r_e = 2.1 l0,
//!    n = 1.02 n0, rate = 3.7 /s: s -= (rho / (n0 dt)) (0.02 x 3.7 + 3.7 x 0.02) = (rho / (n0 dt)) 0.148,
//!    to 1e-13 relative (a handful of roundings; eps itself is formed from n - n0 ~ 0.02 n0, which
//!    costs a factor 50 of relative accuracy).
TEST(ErrorCompensation, VanishesWithoutErrorAndPushesTowardsPressureMaximum) {
  const double l0 = 0.004, rho = 1000.0, dt = 2e-4;
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  const double n0 = k.numberDensity;
  const std::vector<EcsCase> cases = {
      {n0, 0.0},          // 0: exact state
      {n0, 5.0},          // 1: no density error
      {1.03 * n0, 0.0},   // 2: no rate
      {1.03 * n0, -4.0},  // 3: compressed, expanding: already corrected
      {0.97 * n0, 4.0},   // 4: expanded, compressing
      {1.02 * n0, 3.7},   // 5: compressed and compressing (the hand case)
      {0.98 * n0, -2.0},  // 6: expanded and expanding (a wall particle)
      {1.05 * n0, 9.0},   // 7: a dummy
  };
  std::vector<double> n, rate, before;
  std::vector<int> kind;
  for (size_t c = 0; c < cases.size(); ++c) {
    n.push_back(cases[c].numberDensity);
    rate.push_back(cases[c].rate);
    before.push_back(-1234.5 + 100.0 * c);
    kind.push_back(c == 7 ? kDummy : (c == 6 ? kWall : kFluid));  // walls carry pressure: ECS too
  }
  ScalarView source = toView(before);
  addErrorCompensation(k, rho, dt, toView(n), toView(rate), toView(kind), source);
  const std::vector<double> after = toHost(source);
  for (const int c : {0, 1, 2, 3, 4, 7}) EXPECT_EQ(after[c], before[c]) << "case " << c;
  EXPECT_LT(after[5], before[5]);
  EXPECT_GT(after[6], before[6]);
  const double expected = before[5] - rho / (n0 * dt) * (0.02 * 3.7 + 3.7 * 0.02);
  EXPECT_NEAR(after[5], expected, 1e-13 * rho / (n0 * dt) * 0.148);
  const double expanded = before[6] - rho / (n0 * dt) * (0.02 * -2.0 + 2.0 * -0.02);
  EXPECT_NEAR(after[6], expanded, 1e-13 * rho / (n0 * dt) * 0.08);
}

//! ECS is the same kind of correction as the HS source it extends: a compressing velocity field
//! gives an HS source s < 0 (PoissonSourceTest), and where the density is also already too high
//! ECS makes that source more negative, never flipping it. On a lattice compressed to 0.97 l0
//! (n > n0 in the interior) with u = -e (r - r_c): the interior source after ECS is below the HS
//! source by (rho / (n0 dt)) 2 eps rate, computed from the particles' own n and rate.
TEST(ErrorCompensation, ReinforcesTheHigherOrderSourceOfACompressedCompressingBlock) {
  const double l0 = 0.004, rho = 1000.0, dt = 1e-3, e = 1.5;
  const int side = 11;
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  Cloud cloud;
  cloud.addBlock(side, side, 0.97 * l0, 0.0, 0.0, kFluid);
  for (int i = 0; i < cloud.size(); ++i) {
    cloud.u[i] = -e * (cloud.x[i] - 5 * l0);
    cloud.v[i] = -e * (cloud.y[i] - 5 * l0);
  }
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, k.radius);
  ScalarView n("n", cloud.size()), rate("rate", cloud.size()), source("source", cloud.size());
  // n by brute force (the kernel is tested in NumberDensityTest)
  std::vector<double> nHost(cloud.size(), 0.0);
  for (int i = 0; i < cloud.size(); ++i)
    forEachNeighbourBruteForce(cloud, i, k.radius,
                               [&](int, double, double, double r) { nHost[i] += kernel(r, k.radius); });
  Kokkos::deep_copy(n, toView(nHost));
  numberDensityRate(list, k, p.velocity, p.kind, rate);
  sourceHigherOrder(list, k, rho, dt, p.velocity, p.kind, source);
  const std::vector<double> hs = toHost(source), r = toHost(rate);
  addErrorCompensation(k, rho, dt, n, rate, p.kind, source);
  const std::vector<double> ecs = toHost(source);
  const int centre = 5 * side + 5;
  ASSERT_GT(nHost[centre], k.numberDensity);
  ASSERT_GT(r[centre], 0.0);
  ASSERT_LT(hs[centre], 0.0);
  const double epsilon = (nHost[centre] - k.numberDensity) / k.numberDensity;
  const double shift = rho / (k.numberDensity * dt) * 2.0 * epsilon * r[centre];
  EXPECT_LT(ecs[centre], hs[centre]);
  EXPECT_NEAR(ecs[centre], hs[centre] - shift, 1e-12 * std::abs(hs[centre] - shift));
}

}  // namespace
