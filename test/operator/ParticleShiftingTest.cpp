//! \file ParticleShiftingTest.cpp
//! Particle shifting (ParticleShifting.hpp):
//!   grad C_i = (1/n0) sum_j (r_e / r^3) r_ij over every neighbour kind,
//!   dr_i = -A l0 |u_i| dt grad C_i, tangential only (the component along F_i removed) where i or a
//!   neighbour is flagged free surface, |dr_i| capped at limit x l0,
//!   u_i += (grad u)_i dr_i, (grad u)_i = (d / sum_j w) sum_j (u_j - u_i) r_ij^T w / r^2 over the
//!   fluid neighbours.
//! On a complete lattice neighbourhood grad C vanishes by symmetry (every r_ij has its opposite), and
//! the gradient estimator is exact for a linear velocity: with u_j - u_i = G r_ij it returns
//! G (d / sum w) sum_j w e_ij e_ij^T = G, because that moment is (sum w / d) I on a full lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <utility>

#include "LatticeFixtures.hpp"
#include "trimps/operator/NumberDensity.hpp"
#include "trimps/operator/ParticleShifting.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kCoefficient = 2.0, kLimit = 0.1;  // MpsParameters' defaults

struct Shifted {
  std::vector<Vec2> position, velocity, shift, velocityChange;
  ShiftReport report;
};

Shifted shift(const Cloud& cloud, const LatticeConstants& k, double l0, double dt, const std::vector<int>& surface,
              double limit = kLimit) {
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, k.radius);
  VectorView<2> dr("shift", cloud.size()), du("velocityChange", cloud.size());
  Shifted s;
  s.report =
      shiftParticles(list, k, l0, kCoefficient, limit, dt, p.kind, toView(surface), p.velocity, p.position, dr, du);
  s.position = toHost(p.position);
  s.velocity = toHost(p.velocity);
  s.shift = toHost(dr);
  s.velocityChange = toHost(du);
  return s;
}

// The shift of particle i as the header defines it, by brute force (before the cap).
Vec2 bruteForceShift(const Cloud& cloud, const LatticeConstants& k, double l0, double dt,
                     const std::vector<int>& surface, int i, bool& nearSurface, Vec2& F) {
  double cx = 0.0, cy = 0.0;
  F = {0.0, 0.0};
  nearSurface = surface[i] != 0;
  forEachNeighbourBruteForce(cloud, i, k.radius, [&](int j, double dx, double dy, double r) {
    cx += k.radius / (r * r * r) * dx;
    cy += k.radius / (r * r * r) * dy;
    F.x += kernel(r, k.radius) * dx / r / k.numberDensity;
    F.y += kernel(r, k.radius) * dy / r / k.numberDensity;
    nearSurface = nearSurface || surface[j] != 0;
  });
  const double D = kCoefficient * l0 * std::hypot(cloud.u[i], cloud.v[i]) * dt / k.numberDensity;
  Vec2 s{-D * cx, -D * cy};
  const double f = std::hypot(F.x, F.y);
  if (nearSurface && f > 0.0) {
    const double normal = (s.x * F.x + s.y * F.y) / f;
    s.x -= normal * F.x / f;
    s.y -= normal * F.y / f;
  }
  return s;
}

// sum_j (r_e / r^2) over the neighbours of i: the size of the terms of grad C, for round-off bounds.
double termSize(const Cloud& cloud, const LatticeConstants& k, int i) {
  double size = 0.0;
  forEachNeighbourBruteForce(cloud, i, k.radius, [&](int, double, double, double r) { size += k.radius / (r * r); });
  return size;
}

//! On a perfect lattice the interior shift vanishes (grad C = 0 by symmetry), for r_e = 2.1 and
//! 3.1 l0, with a uniform velocity of 1 m/s; the velocity is unchanged there (uniform field). The
//! edge particles (no surface flagged here) do shift, outwards, by up to the limit: the zero is not
//! the kernel doing nothing. Tolerance: the forward-error bound of the sum, 4 (N + 4) eps
//! sum r_e / r^2, times 1 + |x| / l0 for the rounding of the lattice positions, times A l0 |u| dt / n0
//! (measured largest interior shift: 5e-16 l0, printed; the edge shifts reach the limit 0.1 l0).
TEST(ParticleShifting, ZeroOnAPerfectLatticeInterior) {
  const double l0 = 0.01, dt = 1e-3;
  const int side = 15;
  for (const double reOverL0 : {2.1, 3.1}) {
    const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
    Cloud cloud;
    cloud.addBlock(side, side, l0, 0.02, 0.03, kFluid);
    for (int i = 0; i < cloud.size(); ++i) {
      cloud.u[i] = 0.6;
      cloud.v[i] = -0.8;
    }
    const Shifted s = shift(cloud, k, l0, dt, std::vector<int>(cloud.size(), 0));
    const int reach = static_cast<int>(std::ceil(reOverL0));
    const double D = kCoefficient * l0 * 1.0 * dt / k.numberDensity;
    double worst = 0.0, edge = 0.0;
    for (int i = 0; i < cloud.size(); ++i) {
      const int a = i % side, b = i / side;
      if (a < reach || b < reach || a >= side - reach || b >= side - reach) {
        edge = std::max(edge, std::hypot(s.shift[i].x, s.shift[i].y));
        continue;
      }
      const double bound = D * 4.0 * (48 + 4) * kEps * termSize(cloud, k, i) * (1.0 + 0.2 / l0);
      EXPECT_LT(std::hypot(s.shift[i].x, s.shift[i].y), bound)
          << "r_e = " << reOverL0 << ", (" << a << ", " << b << ")";
      EXPECT_EQ(s.velocity[i].x, cloud.u[i]);
      EXPECT_EQ(s.velocity[i].y, cloud.v[i]);
      worst = std::max(worst, std::hypot(s.shift[i].x, s.shift[i].y));
    }
    std::cout << "r_e = " << reOverL0 << " l0: largest interior shift " << worst / l0 << " l0, largest edge shift "
              << edge / l0 << " l0\n";
    EXPECT_GT(edge, 0.5 * kLimit * l0);
  }
}

//! A particle displaced from its lattice site by (0.2, 0.1) l0 in an otherwise perfect lattice
//! (uniform velocity 0.5 m/s, dt = 1e-3 s, r_e = 2.1 l0) is shifted back towards its site: the
//! shift is opposite to the displacement (cosine < -0.9: the lattice is not isotropic, so not
//! exactly antiparallel; measured -0.992, printed), shorter than the displacement and below the
//! limit 0.1 l0 (measured 0.045 l0). With ten times the speed the same shift is capped: its length
//! is the limit (to round-off, 1e-14 relative) and the report's largest shift equals it.
TEST(ParticleShifting, MovesADisplacedParticleBackTowardsItsSite) {
  const double l0 = 0.01, dt = 1e-3;
  const int side = 11;
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  Cloud cloud;
  cloud.addBlock(side, side, l0, 0.0, 0.0, kFluid);
  const int centre = (side / 2) * side + side / 2;
  const Vec2 displacement{0.2 * l0, 0.1 * l0};
  cloud.x[centre] += displacement.x;
  cloud.y[centre] += displacement.y;
  for (const double speed : {0.5, 5.0}) {
    for (int i = 0; i < cloud.size(); ++i) cloud.u[i] = speed;
    const Shifted s = shift(cloud, k, l0, dt, std::vector<int>(cloud.size(), 0));
    const Vec2 dr = s.shift[centre];
    const double length = std::hypot(dr.x, dr.y);
    const double cosine =
        (dr.x * displacement.x + dr.y * displacement.y) / (length * std::hypot(displacement.x, displacement.y));
    std::cout << "speed " << speed << " m/s: shift " << length / l0 << " l0, cosine with the displacement " << cosine
              << "\n";
    EXPECT_LT(cosine, -0.9);
    EXPECT_LT(length, std::hypot(displacement.x, displacement.y));
    if (speed < 1.0) {
      EXPECT_LT(length, 0.9 * kLimit * l0);
      EXPECT_GT(length, 0.01 * l0);
    } else {
      EXPECT_NEAR(length, kLimit * l0, 1e-14 * l0);
      EXPECT_NEAR(s.report.largestShift, kLimit * l0, 1e-14 * l0);
    }
    EXPECT_EQ(s.position[centre].x, cloud.x[centre] + dr.x);
    EXPECT_EQ(s.position[centre].y, cloud.y[centre] + dr.y);
  }
}

//! The diffusion coefficient is A l0 |u| dt: on a jittered cloud (0.2 l0) with zero velocity nothing
//! moves (shifts, positions and velocities bit for bit, report: 0 shifted, largest 0); with a
//! uniform velocity of speed 0.3 m/s particles do shift, and with speed 0.6 m/s (a different
//! direction: only |u| counts) every shift is exactly twice as long (1e-14 relative: the
//! coefficient is one product; dt is small enough that nothing reaches the cap, checked).
TEST(ParticleShifting, ScalesWithTheSpeedAndIsZeroAtRest) {
  const double l0 = 0.01, dt = 2e-4;
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  Cloud cloud;
  cloud.addBlock(12, 12, l0, 0.0, 0.0, kFluid);
  std::mt19937 rng(41);
  cloud.jitter(0.2 * l0, rng);
  for (int i = 0; i < cloud.size(); i += 5) cloud.kind[i] = kWall;
  const std::vector<int> noSurface(cloud.size(), 0);
  const Shifted rest = shift(cloud, k, l0, dt, noSurface);
  EXPECT_EQ(rest.report.shifted, 0);
  EXPECT_EQ(rest.report.largestShift, 0.0);
  for (int i = 0; i < cloud.size(); ++i) {
    EXPECT_EQ(rest.shift[i].x, 0.0);
    EXPECT_EQ(rest.shift[i].y, 0.0);
    EXPECT_EQ(rest.position[i].x, cloud.x[i]);
    EXPECT_EQ(rest.position[i].y, cloud.y[i]);
    EXPECT_EQ(rest.velocity[i].x, 0.0);
    EXPECT_EQ(rest.velocity[i].y, 0.0);
  }
  Cloud slow = cloud, fast = cloud;
  for (int i = 0; i < cloud.size(); ++i) {
    slow.u[i] = 0.3;
    fast.u[i] = 0.6 * std::cos(1.0);
    fast.v[i] = 0.6 * std::sin(1.0);
  }
  const Shifted a = shift(slow, k, l0, dt, noSurface), b = shift(fast, k, l0, dt, noSurface);
  int fluid = 0;
  for (int i = 0; i < cloud.size(); ++i) fluid += cloud.kind[i] == kFluid;
  EXPECT_EQ(a.report.shifted, fluid);
  EXPECT_LT(b.report.largestShift, kLimit * l0);
  for (int i = 0; i < cloud.size(); ++i) {
    const double la = std::hypot(a.shift[i].x, a.shift[i].y);
    EXPECT_NEAR(b.shift[i].x, 2.0 * a.shift[i].x, 1e-14 * la) << i;
    EXPECT_NEAR(b.shift[i].y, 2.0 * a.shift[i].y, 1e-14 * la) << i;
    if (cloud.kind[i] != kFluid) {
      EXPECT_EQ(a.shift[i].x, 0.0);  // only fluid particles move
      EXPECT_EQ(a.position[i].x, cloud.x[i]);
    }
  }
}

//! The shift against the brute-force definition (grad C over all kinds, the tangential projection
//! where i or a neighbour is flagged, the cap) on a jittered mixed cloud with a random velocity and
//! the top rows flagged as surface: 1e-12 of the size of the unprojected shift's terms. Where the
//! projection applies the shift is orthogonal to F (to the same bound): no normal move at the
//! surface; and the report counts the moved fluid particles and their largest move.
TEST(ParticleShifting, MatchesTheDefinitionAndIsTangentialNearTheSurface) {
  const double l0 = 0.01, dt = 1e-3;
  const int nx = 14, ny = 10;
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  Cloud cloud;
  cloud.addBlock(nx, ny, l0, 0.0, 0.0, kFluid);
  std::mt19937 rng(43);
  cloud.jitter(0.2 * l0, rng);
  std::uniform_real_distribution<double> velocity(-0.5, 0.5);
  for (int i = 0; i < cloud.size(); ++i) {
    cloud.u[i] = velocity(rng);
    cloud.v[i] = velocity(rng);
    if (i % 9 == 0) cloud.kind[i] = i % 2 ? kWall : kDummy;
  }
  std::vector<int> surface(cloud.size(), 0);
  for (int a = 0; a < nx; ++a) surface[(ny - 1) * nx + a] = cloud.kind[(ny - 1) * nx + a] != kDummy;
  const Shifted s = shift(cloud, k, l0, dt, surface);
  int moved = 0, projected = 0;
  double largest = 0.0;
  for (int i = 0; i < cloud.size(); ++i) {
    if (cloud.kind[i] != kFluid) {
      EXPECT_EQ(s.shift[i].x, 0.0);
      EXPECT_EQ(s.shift[i].y, 0.0);
      continue;
    }
    bool nearSurface = false;
    Vec2 F{};
    Vec2 e = bruteForceShift(cloud, k, l0, dt, surface, i, nearSurface, F);
    const double length = std::hypot(e.x, e.y);
    if (length > kLimit * l0) {
      e.x *= kLimit * l0 / length;
      e.y *= kLimit * l0 / length;
    }
    const double bound =
        1e-12 * kCoefficient * l0 * std::hypot(cloud.u[i], cloud.v[i]) * dt / k.numberDensity * termSize(cloud, k, i);
    EXPECT_NEAR(s.shift[i].x, e.x, bound) << i;
    EXPECT_NEAR(s.shift[i].y, e.y, bound) << i;
    if (nearSurface) {
      ++projected;
      EXPECT_NEAR((s.shift[i].x * F.x + s.shift[i].y * F.y) / std::hypot(F.x, F.y), 0.0, bound) << i;
    }
    const double m = std::hypot(s.shift[i].x, s.shift[i].y);
    moved += m > 0.0;
    largest = std::max(largest, m);
  }
  EXPECT_GT(projected, 2 * nx);  // the flagged row and the two rows within r_e below it
  EXPECT_EQ(s.report.shifted, moved);
  EXPECT_EQ(s.report.largestShift, largest);
}

//! The top row of a flat free surface (r_e = 2.1 l0, top row flagged, uniform velocity 1 m/s): the
//! shift of every particle whose neighbourhood is one-sided (the flagged row and the row below it,
//! which misses (0, +2); both near the surface) has no vertical component, to round-off: bound 1e-12 of the
//! unprojected shift A l0 |u| dt |grad C|, which is itself capped at the limit there (measured,
//! printed). Without the surface flags the same particles are shifted vertically (upwards, out of
//! the fluid) by the full limit: the projection is what removes it. Columns r_e away from the
//! block's sides (the side edges are a second, vertical surface).
TEST(ParticleShifting, HasNoNormalComponentAtAFlatFreeSurface) {
  const double l0 = 0.01, dt = 1e-3;
  const int nx = 21, ny = 10;
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  Cloud cloud;
  cloud.addBlock(nx, ny, l0, 0.05, 0.0, kFluid);
  for (int i = 0; i < cloud.size(); ++i) cloud.u[i] = 1.0;
  std::vector<int> surface(cloud.size(), 0);
  for (int a = 0; a < nx; ++a) surface[(ny - 1) * nx + a] = 1;
  const Shifted s = shift(cloud, k, l0, dt, surface);
  const Shifted unflagged = shift(cloud, k, l0, dt, std::vector<int>(cloud.size(), 0));
  const int reach = 3;
  for (int b = ny - 2; b < ny; ++b) {
    for (int a = reach; a < nx - reach; ++a) {
      const int i = b * nx + a;
      bool nearSurface = false;
      Vec2 F{};
      const Vec2 raw = bruteForceShift(cloud, k, l0, dt, std::vector<int>(cloud.size(), 0), i, nearSurface, F);
      const double rawLength = std::hypot(raw.x, raw.y);
      EXPECT_NEAR(s.shift[i].y, 0.0, 1e-12 * rawLength) << "(" << a << ", " << b << ")";
      EXPECT_NEAR(s.position[i].y, cloud.y[i], 1e-12 * rawLength + 2 * kEps * cloud.y[i]);
      EXPECT_GT(unflagged.shift[i].y, 0.0) << "(" << a << ", " << b << ")";
      if (a == nx / 2)
        std::cout << "row " << ny - 1 - b << " below the surface: unprojected shift " << rawLength / l0
                  << " l0 (vertical), capped " << unflagged.shift[i].y / l0 << " l0; tangential shift "
                  << std::hypot(s.shift[i].x, s.shift[i].y) / l0 << " l0\n";
    }
  }
  EXPECT_NEAR(unflagged.shift[(ny - 1) * nx + nx / 2].y, kLimit * l0, 1e-14 * l0);
}

// A lattice block of fluid with wall particles at interstitial points (between lattice sites, away
// from every fluid particle by >= 0.5 l0): they enter grad C (all kinds), so the fluid particles
// around them are shifted, but not the velocity gradient (fluid neighbours only), so every fluid
// particle's fluid neighbourhood is still a perfect lattice one.
Cloud latticeWithInterstitialWalls(int nx, int ny, double l0, double x0, double y0,
                                   const std::vector<std::pair<double, double>>& offsets) {
  Cloud cloud;
  cloud.addBlock(nx, ny, l0, x0, y0, kFluid);
  for (const auto& [ox, oy] : offsets) cloud.add(x0 + ox * l0, y0 + oy * l0, kWall);
  return cloud;
}

//! The velocity correction u_i += (grad u)_i dr_i is exact for a linear velocity u = G r (G with
//! shear, rotation and unequal diagonal) on particles whose fluid neighbourhood is a complete
//! lattice one: u_new = G (r + dr). The shifts come from wall particles at interstitial points
//! (latticeWithInterstitialWalls), up to 0.07 l0 (checked: at least 20 interior particles move by
//! more than 0.01 l0; measured 57 at r_e = 2.1 l0, 28 at 3.1 l0), for r_e = 2.1 and 3.1 l0.
//! Tolerance: the estimator sums N terms of size |G| l0 (u_j - u_i, rounded by eps |u|) times s |r|,
//! so its relative error is ~4 (N + 4) eps (1 + |u| / (|G| l0)); times |G| |dr|, plus the rounding
//! of u + du (4 eps |u|).
//! The bound is ~2e-15 m/s here, while du itself is ~1e-3 m/s: a wrong normalisation (n0 instead of
//! the weight sum, no factor d) or a transposed gradient is an O(1) error of du, twelve orders above.
TEST(ParticleShifting, VelocityCorrectionIsExactForALinearFieldOnALattice) {
  const double l0 = 0.01, dt = 1e-3;
  const int side = 17;
  const double gxx = 3.0, gxy = -1.2, gyx = 2.1, gyy = 1.0;
  const std::vector<std::pair<double, double>> walls = {{5.5, 5.5},  {8.5, 7.5}, {10.5, 10.5}, {6.5, 11.5},
                                                        {11.5, 5.5}, {4.5, 8.5}, {12.5, 9.5},  {8.5, 12.5}};
  for (const double reOverL0 : {2.1, 3.1}) {
    const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
    Cloud cloud = latticeWithInterstitialWalls(side, side, l0, 0.03, 0.02, walls);
    for (int i = 0; i < cloud.size(); ++i) {
      cloud.u[i] = gxx * cloud.x[i] + gxy * cloud.y[i];
      cloud.v[i] = gyx * cloud.x[i] + gyy * cloud.y[i];
    }
    const Shifted s = shift(cloud, k, l0, dt, std::vector<int>(cloud.size(), 0));
    const int reach = static_cast<int>(std::ceil(reOverL0));
    const double gNorm = std::abs(gxx) + std::abs(gxy) + std::abs(gyx) + std::abs(gyy);
    int significant = 0;
    double largest = 0.0;
    for (int b = reach; b < side - reach; ++b) {
      for (int a = reach; a < side - reach; ++a) {
        const int i = b * side + a;
        const Vec2 dr = s.shift[i];
        const double x = cloud.x[i] + dr.x, y = cloud.y[i] + dr.y;
        const double speed = std::hypot(cloud.u[i], cloud.v[i]);
        const double bound =
            4.0 * (48 + 4) * kEps * (1.0 + speed / (gNorm * l0)) * gNorm * std::hypot(dr.x, dr.y) + 4.0 * kEps * speed;
        EXPECT_NEAR(s.velocity[i].x, gxx * x + gxy * y, bound)
            << "r_e = " << reOverL0 << ", (" << a << ", " << b << ")";
        EXPECT_NEAR(s.velocity[i].y, gyx * x + gyy * y, bound)
            << "r_e = " << reOverL0 << ", (" << a << ", " << b << ")";
        significant += std::hypot(dr.x, dr.y) > 0.01 * l0;
        largest = std::max(largest, std::hypot(dr.x, dr.y));
      }
    }
    std::cout << "r_e = " << reOverL0 << " l0: " << significant << " interior particles shifted by more than 0.01 l0"
              << ", largest " << largest / l0 << " l0\n";
    EXPECT_GE(significant, 20);
  }
}

//! The velocity correction is exact for a linear velocity on a one-sided neighbourhood too: on the
//! top row of a flat lattice (fluid neighbours at b <= 0 only) the weight-normalised estimate
//! (d / sum w) sum w du e^T is off by diag(2 xx' / W', 2 yy' / W') = diag(1.26, 0.74) at r_e = 2.1 l0
//! (26 % for a tangential shift, the only kind the surface rows get; measured 28.6 % and 23.7 % with
//! that estimate), so the kernel inverts the fluid neighbours' moment matrix instead. Here a top-row
//! particle is shifted by an interstitial wall particle below it; its fluid neighbourhood is the
//! exact one-sided lattice. Tolerance: round-off of the 2x2 inverse, far below the 0.26 a
//! normalisation error gives.
TEST(ParticleShifting, VelocityCorrectionIsExactOnAOneSidedLattice) {
  const double l0 = 0.01, dt = 1e-3;
  const int nx = 15, ny = 8;
  const double gxx = 3.0, gxy = -1.2, gyx = 2.1, gyy = 1.0;
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  Cloud cloud = latticeWithInterstitialWalls(nx, ny, l0, 0.03, 0.02, {{7.5, 6.5}});
  for (int i = 0; i < cloud.size(); ++i) {
    cloud.u[i] = gxx * cloud.x[i] + gxy * cloud.y[i];
    cloud.v[i] = gyx * cloud.x[i] + gyy * cloud.y[i];
  }
  std::vector<int> surface(cloud.size(), 0);
  for (int a = 0; a < nx; ++a) surface[(ny - 1) * nx + a] = 1;
  const Shifted s = shift(cloud, k, l0, dt, surface);
  for (const int a : {7, 8}) {
    const int i = (ny - 1) * nx + a;
    const Vec2 dr = s.shift[i];
    ASSERT_GT(std::hypot(dr.x, dr.y), 1e-4 * l0);
    const Vec2 exact{gxx * dr.x + gxy * dr.y, gyx * dr.x + gyy * dr.y};
    const double error = std::hypot(s.velocityChange[i].x - exact.x, s.velocityChange[i].y - exact.y);
    std::cout << "top row, column " << a << ": shift (" << dr.x / l0 << ", " << dr.y / l0
              << ") l0, relative error of du " << error / std::hypot(exact.x, exact.y) << "\n";
    EXPECT_LT(error, 1e-10 * std::hypot(exact.x, exact.y));
  }
}

}  // namespace
