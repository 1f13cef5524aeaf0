//! \file CollisionTest.cpp
//! The collision model (docs/methods.md step 2): approaching pairs closer than alpha l0 lose the
//! approaching part of their relative normal velocity with restitution e.
//!
//! Expected outcome of a two-body collision of equal masses along the unit normal n = r_ij / r,
//! with v_n = (u_j - u_i) . n < 0: u_i' = u_i + (1 + e)/2 v_n n and u_j' = u_j - (1 + e)/2 v_n n,
//! so (u_j' - u_i') . n = v_n - (1 + e) v_n = -e v_n, the tangential relative velocity is
//! unchanged, and u_i' + u_j' = u_i + u_j. Against an infinitely heavy wall the fluid particle takes
//! the whole impulse: u_i' = u_i + (1 + e) v_n n, again giving -e v_n, and the wall keeps its velocity.
#include <gtest/gtest.h>

#include <cmath>

#include "LatticeFixtures.hpp"
#include "trimps/operator/Collision.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

struct Outcome {
  int collisions;
  std::vector<Vec2> velocity, position;
};

Outcome collide(const Cloud& cloud, double collisionRadius, double e, double dt) {
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, collisionRadius);
  VectorView<2> change("velocityChange", cloud.size());
  const int n = applyCollisions(list, collisionRadius, e, dt, p.kind, p.velocity, p.position, change);
  return {n, toHost(p.velocity), toHost(p.position)};
}

double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
Vec2 minus(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }

constexpr double l0 = 0.01, alpha = 0.5, e = 0.2, dt = 1e-3;

//! Two approaching fluid particles at 0.41 l0 < alpha l0: momentum is conserved (to a few ulps of
//! the velocities: the two changes are exact negatives of each other, only the additions round),
//! the relative normal velocity becomes -e times the old one and the tangential one is unchanged
//! (1e-13 relative: a handful of roundings in quantities of size |u|), and each position moves by
//! dt times its velocity change. Both particles count the collision.
TEST(Collision, FluidPairConservesMomentumAndReversesNormalVelocityWithRestitution) {
  Cloud cloud;
  cloud.add(0.1, 0.2, kFluid, 1.0, 0.3);
  cloud.add(0.1 + 0.004, 0.2 + 0.001, kFluid, -0.5, 0.7);
  const Vec2 n0{(cloud.x[1] - cloud.x[0]) / cloud.distance(0, 1), (cloud.y[1] - cloud.y[0]) / cloud.distance(0, 1)};
  const Vec2 t0{-n0.y, n0.x};
  const Vec2 ui{cloud.u[0], cloud.v[0]}, uj{cloud.u[1], cloud.v[1]};
  const double vn = dot(minus(uj, ui), n0), vt = dot(minus(uj, ui), t0);
  ASSERT_LT(vn, 0.0);
  ASSERT_LT(cloud.distance(0, 1), alpha * l0);

  const Outcome out = collide(cloud, alpha * l0, e, dt);
  EXPECT_EQ(out.collisions, 2);
  const double scale = std::abs(ui.x) + std::abs(ui.y) + std::abs(uj.x) + std::abs(uj.y);
  EXPECT_NEAR(out.velocity[0].x + out.velocity[1].x, ui.x + uj.x, 4e-16 * scale);
  EXPECT_NEAR(out.velocity[0].y + out.velocity[1].y, ui.y + uj.y, 4e-16 * scale);
  const Vec2 relative = minus(out.velocity[1], out.velocity[0]);
  EXPECT_NEAR(dot(relative, n0), -e * vn, 1e-13 * scale);
  EXPECT_NEAR(dot(relative, t0), vt, 1e-13 * scale);
  // the hand formula for each particle
  const double share = 0.5 * (1.0 + e) * vn;
  EXPECT_NEAR(out.velocity[0].x, ui.x + share * n0.x, 1e-13 * scale);
  EXPECT_NEAR(out.velocity[0].y, ui.y + share * n0.y, 1e-13 * scale);
  for (int i = 0; i < 2; ++i) {
    const Vec2 du{out.velocity[i].x - cloud.u[i], out.velocity[i].y - cloud.v[i]};
    EXPECT_NEAR(out.position[i].x, cloud.x[i] + dt * du.x, 1e-15) << i;
    EXPECT_NEAR(out.position[i].y, cloud.y[i] + dt * du.y, 1e-15) << i;
  }
}

//! Receding pairs (v_n > 0) and approaching pairs beyond alpha l0 are left bit for bit as they
//! were, and the model reports no collision.
TEST(Collision, LeavesRecedingAndDistantPairsUntouched) {
  Cloud receding;
  receding.add(0.0, 0.0, kFluid, -1.0, 0.2);
  receding.add(0.003, 0.0, kFluid, 1.0, -0.4);
  Cloud distant;
  distant.add(0.0, 0.0, kFluid, 1.0, 0.0);
  distant.add(0.0051, 0.0, kFluid, -1.0, 0.0);
  Cloud sliding;  // purely tangential relative motion: v_n = 0 exactly is not approaching
  sliding.add(0.0, 0.0, kFluid, 0.0, 1.0);
  sliding.add(0.003, 0.0, kFluid, 0.0, -1.0);
  for (const Cloud* c : {&receding, &distant, &sliding}) {
    const Outcome out = collide(*c, alpha * l0, e, dt);
    EXPECT_EQ(out.collisions, 0);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(out.velocity[i].x, c->u[i]);
      EXPECT_EQ(out.velocity[i].y, c->v[i]);
      EXPECT_EQ(out.position[i].x, c->x[i]);
      EXPECT_EQ(out.position[i].y, c->y[i]);
    }
  }
}

//! A fluid particle hitting a (moving) wall particle, and one hitting a dummy particle: the wall and
//! dummy keep velocity and position exactly; the fluid particle's normal velocity relative to the
//! wall becomes -e times the old one (the wall is infinitely heavy), its tangential part unchanged.
TEST(Collision, WallAndDummyParticlesKeepTheirVelocity) {
  for (const int obstacle : {kWall, kDummy}) {
    Cloud cloud;
    cloud.add(0.05, 0.05, kFluid, 0.2, -1.5);
    cloud.add(0.05 + 0.001, 0.05 - 0.003, obstacle, 0.3, 0.1);  // a piston-like wall moving
    const Vec2 n{(cloud.x[1] - cloud.x[0]) / cloud.distance(0, 1), (cloud.y[1] - cloud.y[0]) / cloud.distance(0, 1)};
    const Vec2 t{-n.y, n.x};
    const Vec2 rel{cloud.u[1] - cloud.u[0], cloud.v[1] - cloud.v[0]};
    ASSERT_LT(dot(rel, n), 0.0);
    const Outcome out = collide(cloud, alpha * l0, e, dt);
    EXPECT_EQ(out.collisions, 1);  // seen from the fluid particle only
    EXPECT_EQ(out.velocity[1].x, cloud.u[1]);
    EXPECT_EQ(out.velocity[1].y, cloud.v[1]);
    EXPECT_EQ(out.position[1].x, cloud.x[1]);
    EXPECT_EQ(out.position[1].y, cloud.y[1]);
    const Vec2 after = minus(out.velocity[1], out.velocity[0]);
    EXPECT_NEAR(dot(after, n), -e * dot(rel, n), 1e-13);
    EXPECT_NEAR(dot(after, t), dot(rel, t), 1e-13);
  }
}

//! Jacobi-style update: the result does not depend on particle order. Three fluid particles in a
//! row, the middle one approached from both sides, give the same velocities (to 1e-15 absolute:
//! the same terms summed in another order) whichever index each particle has; and the middle
//! particle, hit symmetrically, ends at rest while the outer ones bounce with -e of their speed
//! relative to it.
TEST(Collision, ResultIsIndependentOfParticleOrder) {
  const double v = 1.0;
  Cloud forward;
  forward.add(0.000, 0.0, kFluid, v, 0.0);
  forward.add(0.004, 0.0, kFluid, 0.0, 0.0);
  forward.add(0.008, 0.0, kFluid, -v, 0.0);
  Cloud backward;
  for (int i = 2; i >= 0; --i) backward.add(forward.x[i], forward.y[i], kFluid, forward.u[i], forward.v[i]);
  const Outcome a = collide(forward, alpha * l0, e, dt);
  const Outcome b = collide(backward, alpha * l0, e, dt);
  EXPECT_EQ(a.collisions, 4);
  EXPECT_EQ(b.collisions, 4);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.velocity[i].x, b.velocity[2 - i].x, 1e-15) << i;
    EXPECT_NEAR(a.velocity[i].y, b.velocity[2 - i].y, 1e-15) << i;
  }
  // by hand: each outer pair has v_n = -v; the middle gets +(1+e)/2 v from the left neighbour's
  // pair and -(1+e)/2 v from the right one: 0. The outer ones get -(1+e)/2 v each: u = v (1 - e)/2.
  EXPECT_NEAR(a.velocity[1].x, 0.0, 1e-15);
  EXPECT_NEAR(a.velocity[0].x, v * (1.0 - e) / 2.0, 1e-15);
  EXPECT_NEAR(a.velocity[2].x, -v * (1.0 - e) / 2.0, 1e-15);
}

}  // namespace
