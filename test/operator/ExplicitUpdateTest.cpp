//! \file ExplicitUpdateTest.cpp
//! The explicit parts of the fractional step: prediction u* = u + dt (a_visc + g), r* = r + dt u*
//! and correction u' = -(dt/rho) grad p, u += u', r += dt u'. Only fluid particles move.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "LatticeFixtures.hpp"
#include "trimps/operator/ExplicitUpdate.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

Cloud mixedCloud(unsigned seed) {
  Cloud c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 0.1), vel(-1.0, 1.0);
  const int kinds[3] = {kFluid, kWall, kDummy};
  for (int i = 0; i < 30; ++i) c.add(pos(rng), pos(rng), kinds[i % 3], vel(rng), vel(rng));
  return c;
}

std::vector<Vec2> randomVectors(int n, unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-scale, scale);
  std::vector<Vec2> v(n);
  for (auto& x : v) x = {d(rng), d(rng)};
  return v;
}

//! Prediction: fluid particles follow the formula (1e-15 relative to the sizes involved: two or
//! three roundings), wall and dummy particles keep velocity and position bit for bit (a moving
//! wall gets its motion from the driver, not from gravity).
TEST(ExplicitUpdate, PredictionMovesFluidOnly) {
  const Cloud c = mixedCloud(1);
  const double dt = 1e-3, gx = 0.5, gy = -9.81;
  const std::vector<Vec2> acc = randomVectors(c.size(), 2, 3.0);
  ParticleSet<2> p = toParticles(c);
  predictVelocityAndPosition(dt, toView(acc), trimps::SpaceVector<2>{{gx, gy}}, p.kind, p.velocity, p.position);
  const std::vector<Vec2> u = toHost(p.velocity), r = toHost(p.position);
  for (int i = 0; i < c.size(); ++i) {
    if (c.kind[i] == kFluid) {
      const double ux = c.u[i] + dt * (acc[i].x + gx), uy = c.v[i] + dt * (acc[i].y + gy);
      EXPECT_NEAR(u[i].x, ux, 1e-15 * (1 + std::abs(ux)));
      EXPECT_NEAR(u[i].y, uy, 1e-15 * (1 + std::abs(uy)));
      EXPECT_NEAR(r[i].x, c.x[i] + dt * ux, 1e-16 + 1e-15 * std::abs(c.x[i]));
      EXPECT_NEAR(r[i].y, c.y[i] + dt * uy, 1e-16 + 1e-15 * std::abs(c.y[i]));
      EXPECT_NE(r[i].y, c.y[i]);
    } else {
      EXPECT_EQ(u[i].x, c.u[i]);
      EXPECT_EQ(u[i].y, c.v[i]);
      EXPECT_EQ(r[i].x, c.x[i]);
      EXPECT_EQ(r[i].y, c.y[i]);
    }
  }
}

//! Correction: u' = -(dt/rho) grad p added to the velocity and dt u' to the position of fluid
//! particles (same tolerance argument); a pressure gradient pointing up pushes fluid down; wall
//! and dummy particles untouched even though their gradient entries are non-zero.
TEST(ExplicitUpdate, CorrectionMovesFluidOnly) {
  const Cloud c = mixedCloud(3);
  const double dt = 2e-3, rho = 1000.0;
  const std::vector<Vec2> grad = randomVectors(c.size(), 4, 1e4);
  ParticleSet<2> p = toParticles(c);
  correctVelocityAndPosition(dt, rho, toView(grad), p.kind, p.velocity, p.position);
  const std::vector<Vec2> u = toHost(p.velocity), r = toHost(p.position);
  for (int i = 0; i < c.size(); ++i) {
    if (c.kind[i] == kFluid) {
      const Vec2 du{-dt / rho * grad[i].x, -dt / rho * grad[i].y};
      EXPECT_NEAR(u[i].x, c.u[i] + du.x, 1e-15 * (1 + std::abs(du.x)));
      EXPECT_NEAR(u[i].y, c.v[i] + du.y, 1e-15 * (1 + std::abs(du.y)));
      EXPECT_NEAR(r[i].x, c.x[i] + dt * du.x, 1e-16 + 1e-15 * std::abs(c.x[i]));
      EXPECT_NEAR(r[i].y, c.y[i] + dt * du.y, 1e-16 + 1e-15 * std::abs(c.y[i]));
      EXPECT_LT((u[i].y - c.v[i]) * grad[i].y, 0.0);  // accelerates down the gradient
    } else {
      EXPECT_EQ(u[i].x, c.u[i]);
      EXPECT_EQ(u[i].y, c.v[i]);
      EXPECT_EQ(r[i].x, c.x[i]);
      EXPECT_EQ(r[i].y, c.y[i]);
    }
  }
}

//! maximumFluidSpeed is the largest |u| over fluid particles only: a faster wall is ignored.
TEST(ExplicitUpdate, MaximumFluidSpeedIgnoresWalls) {
  Cloud c;
  c.add(0, 0, kFluid, 3.0, 4.0);
  c.add(1, 0, kFluid, -1.0, 0.5);
  c.add(2, 0, kWall, 100.0, 0.0);
  c.add(3, 0, kDummy, 0.0, -50.0);
  ParticleSet<2> p = toParticles(c);
  EXPECT_NEAR(maximumFluidSpeed(p.velocity, p.kind), 5.0, 1e-15);
}

}  // namespace
