//! \file DynamicStabilizationTest.cpp
//! Dynamic stabilization DS (DynamicStabilization.hpp): every fluid particle i with a neighbour j
//! closer than the distance d moves by -(d - r_ij) e_ij / 2 when j is fluid (j moves the other half)
//! and by the whole -(d - r_ij) e_ij when j is a wall or dummy particle, all moves summed from the
//! same positions (Jacobi), and u_i += move / dt.
//! Consequences pinned here: an isolated fluid pair ends exactly d apart and keeps its momentum
//! (the two moves are exact negatives); a wall never moves; pairs at or beyond d are untouched; and
//! the result does not depend on the particle order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "LatticeFixtures.hpp"
#include "trimps/operator/DynamicStabilization.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct Stabilized {
  std::vector<Vec2> position, velocity, displacement;
  int pairs = 0;
};

Stabilized stabilize(const Cloud& cloud, double distance, double dt, double cellSize) {
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, cellSize);
  VectorView<2> displacement("displacement", cloud.size());
  Stabilized s;
  s.pairs = applyDynamicStabilization(list, distance, dt, p.kind, p.velocity, p.position, displacement);
  s.position = toHost(p.position);
  s.velocity = toHost(p.velocity);
  s.displacement = toHost(displacement);
  return s;
}

//! An isolated fluid pair 0.5 l0 apart on a tilted line, d = 0.8 l0, non-zero velocities: afterwards
//! the pair is 0.8 l0 apart, each particle moved 0.15 l0 (half the overlap) along the line of
//! centres, away from the other; the velocities changed by move / dt; the total momentum (equal
//! masses: u_1 + u_2) is unchanged. Tolerances: a few eps of the positions' size (|x| ~ 0.1 m) for
//! the distances (the moves are computed from differences of the positions and added back), a few
//! eps of |u| + |move| / dt for the velocities. Both pairs (i, j) and (j, i) are counted.
TEST(DynamicStabilization, SeparatesAnIsolatedFluidPairToTheDistanceConservingMomentum) {
  const double l0 = 0.01, dt = 1e-3, d = 0.8 * l0;
  const double angle = 0.6;
  const double ex = std::cos(angle), ey = std::sin(angle);
  Cloud cloud;
  cloud.add(0.1, 0.07, kFluid, 0.3, -0.2);
  cloud.add(0.1 + 0.5 * l0 * ex, 0.07 + 0.5 * l0 * ey, kFluid, -0.1, 0.25);
  const double r0 = cloud.distance(0, 1);
  const Stabilized s = stabilize(cloud, d, dt, 3.1 * l0);
  EXPECT_EQ(s.pairs, 2);
  const double scale = 8 * kEps * 0.2;  // positions ~0.1 m
  EXPECT_NEAR(std::hypot(s.position[1].x - s.position[0].x, s.position[1].y - s.position[0].y), d, scale);
  const double half = 0.5 * (d - r0);
  EXPECT_NEAR(half, 0.15 * l0, scale);
  // particle 0 moves against e_01, particle 1 along it
  EXPECT_NEAR(s.displacement[0].x, -half * ex, scale);
  EXPECT_NEAR(s.displacement[0].y, -half * ey, scale);
  EXPECT_NEAR(s.displacement[1].x, half * ex, scale);
  EXPECT_NEAR(s.displacement[1].y, half * ey, scale);
  EXPECT_EQ(s.displacement[0].x, -s.displacement[1].x);  // exact negatives: dx_10 = -dx_01 bit for bit
  EXPECT_EQ(s.displacement[0].y, -s.displacement[1].y);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(s.position[i].x, cloud.x[i] + s.displacement[i].x);
    EXPECT_EQ(s.position[i].y, cloud.y[i] + s.displacement[i].y);
    const double vScale = 8 * kEps * (1.0 + half / dt);
    EXPECT_NEAR(s.velocity[i].x, cloud.u[i] + s.displacement[i].x / dt, vScale);
    EXPECT_NEAR(s.velocity[i].y, cloud.v[i] + s.displacement[i].y / dt, vScale);
  }
  const double vScale = 8 * kEps * (1.0 + half / dt);
  EXPECT_NEAR(s.velocity[0].x + s.velocity[1].x, cloud.u[0] + cloud.u[1], vScale);
  EXPECT_NEAR(s.velocity[0].y + s.velocity[1].y, cloud.v[0] + cloud.v[1], vScale);
}

//! A fluid particle 0.5 l0 from a wall particle (and another 0.6 l0 from a dummy): the fluid
//! particle moves the whole overlap, ending exactly 0.8 l0 from it, and gets the velocity change
//! move / dt; the wall and dummy particles do not move and keep their velocity, bit for bit. Each
//! such pair is counted once (only fluid particles look for partners). Same tolerances as above.
TEST(DynamicStabilization, WallAndDummyParticlesAreImmovable) {
  const double l0 = 0.01, dt = 1e-3, d = 0.8 * l0;
  Cloud cloud;
  const int wall = cloud.add(0.2, 0.1, kWall, 0.0, 0.0);
  const int f1 = cloud.add(0.2 + 0.3 * l0, 0.1 + 0.4 * l0, kFluid, 0.1, 0.0);
  const int dummy = cloud.add(0.5, 0.1, kDummy, 0.05, -0.02);  // a dummy with a (prescribed) velocity
  const int f2 = cloud.add(0.5 - 0.6 * l0, 0.1, kFluid, 0.0, 0.0);
  const Stabilized s = stabilize(cloud, d, dt, 3.1 * l0);
  EXPECT_EQ(s.pairs, 2);
  for (const int i : {wall, dummy}) {
    EXPECT_EQ(s.position[i].x, cloud.x[i]);
    EXPECT_EQ(s.position[i].y, cloud.y[i]);
    EXPECT_EQ(s.velocity[i].x, cloud.u[i]);
    EXPECT_EQ(s.velocity[i].y, cloud.v[i]);
    EXPECT_EQ(s.displacement[i].x, 0.0);
    EXPECT_EQ(s.displacement[i].y, 0.0);
  }
  const double scale = 8 * kEps * 0.6;
  EXPECT_NEAR(std::hypot(s.position[f1].x - s.position[wall].x, s.position[f1].y - s.position[wall].y), d, scale);
  EXPECT_NEAR(std::hypot(s.position[f2].x - s.position[dummy].x, s.position[f2].y - s.position[dummy].y), d, scale);
  EXPECT_NEAR(s.displacement[f1].x, 0.3 * 0.3 * l0 / 0.5, scale);  // the overlap 0.3 l0 along e = (0.6, 0.8)
  EXPECT_NEAR(s.displacement[f1].y, 0.3 * 0.4 * l0 / 0.5, scale);
  EXPECT_NEAR(s.displacement[f2].x, -0.2 * l0, scale);
  EXPECT_NEAR(s.displacement[f2].y, 0.0, scale);
  const double vScale = 8 * kEps * (1.0 + 0.3 * l0 / dt);
  EXPECT_NEAR(s.velocity[f1].x, cloud.u[f1] + s.displacement[f1].x / dt, vScale);
  EXPECT_NEAR(s.velocity[f1].y, cloud.v[f1] + s.displacement[f1].y / dt, vScale);
}

//! Pairs at or beyond the distance are untouched: a full lattice (l0 apart, d = 0.8 l0) and an
//! isolated pair at 0.81 l0 keep their positions and velocities bit for bit, every displacement is
//! exactly zero and no pair is counted.
TEST(DynamicStabilization, LeavesPairsBeyondTheDistanceAlone) {
  const double l0 = 0.01, dt = 1e-3, d = 0.8 * l0;
  Cloud cloud;
  cloud.addBlock(8, 8, l0, 0.0, 0.0, kFluid);
  cloud.kind[10] = kWall;
  for (int i = 0; i < cloud.size(); ++i) cloud.u[i] = 0.01 * i;
  cloud.add(0.5, 0.5, kFluid, 1.0, 0.0);
  cloud.add(0.5 + 0.81 * l0, 0.5, kFluid, -1.0, 0.0);
  const Stabilized s = stabilize(cloud, d, dt, 2.1 * l0);
  EXPECT_EQ(s.pairs, 0);
  for (int i = 0; i < cloud.size(); ++i) {
    EXPECT_EQ(s.position[i].x, cloud.x[i]);
    EXPECT_EQ(s.position[i].y, cloud.y[i]);
    EXPECT_EQ(s.velocity[i].x, cloud.u[i]);
    EXPECT_EQ(s.velocity[i].y, cloud.v[i]);
    EXPECT_EQ(s.displacement[i].x, 0.0);
    EXPECT_EQ(s.displacement[i].y, 0.0);
  }
}

//! Order independence (Jacobi) and the formula on a crowded cloud: a lattice compressed to 0.75 l0
//! and jittered by 0.15 l0 (so most particles have two or more partners closer than d = 0.8 l0,
//! where a sequential update would make the result depend on who goes first), with some wall
//! particles. The moves equal the brute-force Jacobi sum -sum_j share (d - r) / r r_ij from the
//! initial positions, and the same cloud in a random permutation gives the same per-particle
//! positions and velocities. Tolerance: a move is a sum of <= 8 terms of size <= 0.5 d, so its
//! rounding is ~16 eps l0; adding it to a position of size ~0.1 m rounds by eps |x|: 64 eps (l0 + |x|)
//! is generous, while a Gauss-Seidel update would differ by O(overlap) ~ 0.05 l0. The sum of the moves
//! of the fluid-fluid pairs cancels (momentum); checked on an all-fluid copy to 1e-13 of the sum of
//! |moves|.
TEST(DynamicStabilization, IsIndependentOfParticleOrderAndMatchesTheJacobiSum) {
  const double l0 = 0.01, dt = 1e-3, d = 0.8 * l0;
  Cloud cloud;
  cloud.addBlock(10, 10, 0.75 * l0, 0.05, 0.02, kFluid);
  std::mt19937 rng(31);
  cloud.jitter(0.15 * l0, rng);
  for (int i = 0; i < cloud.size(); i += 7) cloud.kind[i] = kWall;
  std::uniform_real_distribution<double> velocity(-0.3, 0.3);
  for (int i = 0; i < cloud.size(); ++i) {
    cloud.u[i] = velocity(rng);
    cloud.v[i] = velocity(rng);
  }
  const double cellSize = 2.1 * l0;
  const Stabilized s = stabilize(cloud, d, dt, cellSize);

  int expectedPairs = 0, crowded = 0;
  const double tolerance = 64 * kEps * (l0 + 0.2);
  for (int i = 0; i < cloud.size(); ++i) {
    double mx = 0.0, my = 0.0;
    int partners = 0;
    if (cloud.kind[i] == kFluid) {
      forEachNeighbourBruteForce(cloud, i, d, [&](int j, double dx, double dy, double r) {
        const double share = cloud.kind[j] == kFluid ? 0.5 : 1.0;
        mx -= share * (d - r) / r * dx;
        my -= share * (d - r) / r * dy;
        ++partners;
      });
    }
    expectedPairs += partners;
    crowded += partners >= 2;
    EXPECT_NEAR(s.displacement[i].x, mx, tolerance) << i;
    EXPECT_NEAR(s.displacement[i].y, my, tolerance) << i;
    EXPECT_NEAR(s.velocity[i].x, cloud.u[i] + mx / dt, tolerance / dt) << i;
    EXPECT_NEAR(s.velocity[i].y, cloud.v[i] + my / dt, tolerance / dt) << i;
  }
  EXPECT_EQ(s.pairs, expectedPairs);
  EXPECT_GT(crowded, cloud.size() / 4);  // the order would matter for a sequential update

  std::vector<int> order(cloud.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  Cloud permuted;
  for (const int i : order) permuted.add(cloud.x[i], cloud.y[i], cloud.kind[i], cloud.u[i], cloud.v[i]);
  const Stabilized t = stabilize(permuted, d, dt, cellSize);
  EXPECT_EQ(t.pairs, s.pairs);
  for (int k = 0; k < cloud.size(); ++k) {
    const int i = order[k];
    EXPECT_NEAR(t.position[k].x, s.position[i].x, tolerance) << i;
    EXPECT_NEAR(t.position[k].y, s.position[i].y, tolerance) << i;
    EXPECT_NEAR(t.velocity[k].x, s.velocity[i].x, tolerance / dt) << i;
    EXPECT_NEAR(t.velocity[k].y, s.velocity[i].y, tolerance / dt) << i;
  }

  Cloud fluid = cloud;
  std::fill(fluid.kind.begin(), fluid.kind.end(), kFluid);
  const Stabilized f = stabilize(fluid, d, dt, cellSize);
  double sx = 0.0, sy = 0.0, total = 0.0;
  for (const Vec2& m : f.displacement) {
    sx += m.x;
    sy += m.y;
    total += std::hypot(m.x, m.y);
  }
  ASSERT_GT(total, 0.0);
  EXPECT_LT(std::hypot(sx, sy), 1e-13 * total);
}

}  // namespace
