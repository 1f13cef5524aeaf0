//! \file SurfaceAsymmetryTest.cpp
//! Free-surface detection by asymmetry (NumberDensity.hpp): the auxiliary vector
//! F_i = (1/n0) sum_j w(r_ij) r_ij / r_ij over every neighbour, its flat-surface value
//! LatticeConstants::flatSurfaceAsymmetry, and detectFreeSurfaceByAsymmetry: a fluid or wall
//! particle is on the surface when n* < beta n0 and (|F| >= threshold x F_flat or n* < film x n0).
//!
//! Why the number density alone is not enough at r_e = 3.1 l0: a second-row particle misses the
//! rows 2 and 3 above it, w(0,2) + 2 w(1,2) + 2 w(2,2) + w(0,3) = 0.55 + 0.773 + 0.192 + 0.033 =
//! 1.548 of n0 = 18.98, so n = 0.918 n0 < 0.97 n0: flagged; but it also misses only those, so F is
//! (1/n0) (0.55 x 1 + 2 x 0.386 x 2/sqrt5 + 2 x 0.096 x 2/sqrt8 + 0.033) = 0.0743, while on the top
//! row F_flat = 0.292: 0.25 of F_flat, below the threshold 0.5.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "LatticeFixtures.hpp"
#include "trimps/operator/NumberDensity.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

constexpr double kBeta = 0.97, kAsymmetry = 0.5, kFilm = 0.85;  // MpsParameters' defaults

struct Detection {
  std::vector<double> n;
  std::vector<Vec2> F;
  std::vector<int> byNumberDensity, byAsymmetry;
  int countNumberDensity = 0, countAsymmetry = 0;
};

Detection detect(const Cloud& cloud, const LatticeConstants& k, double film = kFilm) {
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, k.radius);
  ScalarView n("n", cloud.size());
  VectorView<2> F("F", cloud.size());
  IntView flags("flags", cloud.size());
  computeNumberDensity(list, k.radius, n);
  auxiliaryVector(list, k, F);
  Detection d;
  d.countNumberDensity = detectFreeSurface(n, p.kind, k.numberDensity, kBeta, flags);
  d.byNumberDensity = toHost(flags);
  d.countAsymmetry = detectFreeSurfaceByAsymmetry(n, F, p.kind, k, kBeta, kAsymmetry, film, flags);
  d.byAsymmetry = toHost(flags);
  d.n = toHost(n);
  d.F = toHost(F);
  return d;
}

//! F against a brute-force sum over all neighbour kinds on a jittered mixed cloud (1e-13 of the
//! sum of |terms|: different summation order only), and flatSurfaceAsymmetry = |F| of the top-row
//! particles of a flat block away from its sides (F points straight down, into the fluid: F_x = 0
//! to 1e-13 of |F|, the two sides cancel), for r_e = 2.1 and 3.1 l0. Relative 1e-12: ~25 positive
//! terms summed in another order, positions rounded by eps |x| / l0 ~ 1e-14 relative. Also the hand
//! value at 3.1 l0: the rows below hold sum w e_y = 4.1314 + 1.3769 + 0.0333 = 5.5416 and
//! n0 = 18.9764, so F_flat = 0.2920 (to the 1e-4 of the hand sums).
TEST(SurfaceAsymmetry, AuxiliaryVectorMatchesBruteForceAndItsFlatSurfaceValue) {
  const double l0 = 0.004;
  {
    Cloud cloud;
    cloud.addBlock(12, 10, l0, 0.0, 0.0, kFluid);
    std::mt19937 rng(23);
    cloud.jitter(0.25 * l0, rng);
    for (int i = 0; i < cloud.size(); i += 4) cloud.kind[i] = i % 8 ? kWall : kDummy;
    const LatticeConstants k = computeLatticeConstants(2, l0, 3.1 * l0);
    const Detection d = detect(cloud, k);
    for (int i = 0; i < cloud.size(); ++i) {
      double fx = 0.0, fy = 0.0, size = 0.0;
      forEachNeighbourBruteForce(cloud, i, k.radius, [&](int, double dx, double dy, double r) {
        const double s = kernel(r, k.radius) / r / k.numberDensity;
        fx += s * dx;
        fy += s * dy;
        size += s * r;
      });
      EXPECT_NEAR(d.F[i].x, fx, 1e-13 * size) << i;
      EXPECT_NEAR(d.F[i].y, fy, 1e-13 * size) << i;
    }
  }
  const int nx = 15, ny = 8;
  for (const double reOverL0 : {2.1, 3.1}) {
    const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
    Cloud block;
    block.addBlock(nx, ny, l0, 0.3, 0.1, kFluid);
    const Detection d = detect(block, k);
    const int reach = static_cast<int>(std::ceil(reOverL0));
    for (int a = reach; a < nx - reach; ++a) {
      const Vec2 f = d.F[(ny - 1) * nx + a];
      EXPECT_NEAR(std::hypot(f.x, f.y), k.flatSurfaceAsymmetry, 1e-12 * k.flatSurfaceAsymmetry) << a;
      EXPECT_LT(f.y, 0.0);
      EXPECT_NEAR(f.x, 0.0, 1e-13 * k.flatSurfaceAsymmetry) << a;
    }
    if (reOverL0 > 3.0) {
      EXPECT_NEAR(k.flatSurfaceAsymmetry, 5.5416 / 18.9764, 1e-4);
    }
  }
}

//! Still water in a hand-built tank (LatticeFixtures tank: 16 x 10 fluid), r_e = 3.1 l0,
//! beta = 0.97, with the side walls ending at the water line (wallAbove = 0) and 3 rows above it:
//!  * number-density detection flags exactly the top two fluid rows (n = 0.64 and 0.92 n0, file
//!    comment); the third row misses only w(0,3) = 0.033 (0.2%) and is not flagged;
//!  * asymmetry detection (threshold 0.5, film 0.85) flags exactly the top fluid row (|F| = 1.00 and
//!    0.25 F_flat on the two rows).
//! Both hold on every fluid column, the ones next to the walls included (there, the second row reads
//! n = 0.94 n0, |F| = 0.19 F_flat: still flagged by n, still not by |F|), though the brief asked only
//! for the columns r_e away from the walls, which are also checked against the lattice values.
//! The wall particles at and above the water line (two columns each side) are pinned as measured
//! (printed with their n and |F|); see WallVerdict below. Integer comparisons, and the fluid's
//! numbers are far from the thresholds (0.64, 0.92 vs 0.97; 1.00, 0.25 vs 0.5).
struct WallVerdict {
  int row;          // above the top fluid row (0: the water line)
  int column;       // 0: the inner wall column (next to the fluid), 1: the outer one
  int byAsymmetry;  // expected flag
};

TEST(SurfaceAsymmetry, FlagsOnlyTheTopRowOfStillWater) {
  const double l0 = 0.004;
  const int width = 16, depth = 10;
  const LatticeConstants k = computeLatticeConstants(2, l0, 3.1 * l0);
  const double latticeRows[3][2] = {{0.641404, 1.0}, {0.91842, 0.254486}, {0.998243, 0.00601508}};  // n/n0, |F|/F_flat
  for (const int wallAbove : {0, 3}) {
    const Cloud cloud = tank(width, depth, wallAbove, l0);
    const Detection d = detect(cloud, k);
    std::ostringstream report;
    std::vector<WallVerdict> walls;
    for (int i = 0; i < cloud.size(); ++i) {
      const int a = static_cast<int>(std::lround(cloud.x[i] / l0)), b = static_cast<int>(std::lround(cloud.y[i] / l0));
      const double nRatio = d.n[i] / k.numberDensity;
      const double asymmetry = std::hypot(d.F[i].x, d.F[i].y) / k.flatSurfaceAsymmetry;
      SCOPED_TRACE("wallAbove " + std::to_string(wallAbove) + ", kind " + std::to_string(cloud.kind[i]) + " (" +
                   std::to_string(a) + ", " + std::to_string(b) + "), n / n0 = " + std::to_string(nRatio) +
                   ", |F| / F_flat = " + std::to_string(asymmetry));
      if (cloud.kind[i] == kFluid) {
        EXPECT_EQ(d.byNumberDensity[i], b >= depth - 2 ? 1 : 0);
        EXPECT_EQ(d.byAsymmetry[i], b == depth - 1 ? 1 : 0);
        const int below = depth - 1 - b;
        if (a >= 3 && a < width - 3 && below < 3) {  // r_e away from the walls: the lattice's values
          EXPECT_NEAR(nRatio, latticeRows[below][0], 1e-5);
          EXPECT_NEAR(asymmetry, latticeRows[below][1], 1e-5);
        }
      } else if (cloud.kind[i] == kDummy) {
        EXPECT_EQ(d.byNumberDensity[i], 0);
        EXPECT_EQ(d.byAsymmetry[i], 0);
      } else if (b >= depth - 1) {  // a wall particle at or above the water line
        const int column = a < 0 ? -1 - a : a - width;
        walls.push_back({b - (depth - 1), column, d.byAsymmetry[i]});
        if (a < 0)
          report << "  wall row +" << b - (depth - 1) << (column == 0 ? " inner" : " outer") << ": n / n0 = " << nRatio
                 << ", |F| / F_flat = " << asymmetry << ", number density: " << (d.byNumberDensity[i] ? "surface" : "-")
                 << ", asymmetry: " << (d.byAsymmetry[i] ? "surface" : "-") << "\n";
      } else {
        EXPECT_EQ(d.byAsymmetry[i], 0);  // walls below the water line: never
      }
    }
    // Measured (the same on both sides, by symmetry): with the walls ending at the water line both wall
    // columns' top particles are surface; with walls above the water, the inner column is surface from
    // one row above the water line up (it faces the empty part of the tank), the outer from two rows up
    // (at +2 only through the thin-film rule: n = 0.845 n0, just under 0.85), and the wall particles
    // AT the water line are not (inner: n = 0.89 n0, |F| = 0.36 F_flat), though number density flags
    // the inner one.
    const std::vector<WallVerdict> expected =
        wallAbove == 0 ? std::vector<WallVerdict>{{0, 0, 1}, {0, 1, 1}}
                       : std::vector<WallVerdict>{{0, 0, 0}, {0, 1, 0}, {1, 0, 1}, {1, 1, 0},
                                                  {2, 0, 1}, {2, 1, 1}, {3, 0, 1}, {3, 1, 1}};
    int matched = 0;
    for (const WallVerdict& w : walls)
      for (const WallVerdict& e : expected)
        if (w.row == e.row && w.column == e.column) {
          EXPECT_EQ(w.byAsymmetry, e.byAsymmetry)
              << "wallAbove " << wallAbove << ", row +" << w.row << ", column " << w.column;
          ++matched;
        }
    EXPECT_EQ(matched, static_cast<int>(walls.size()));
    EXPECT_EQ(matched, 2 * static_cast<int>(expected.size()));
    std::cout << "tank with walls " << wallAbove << " row(s) above the water (left side; the right mirrors it):\n"
              << report.str() << "  counts: number density " << d.countNumberDensity << ", asymmetry "
              << d.countAsymmetry << "\n";
  }
}

//! Thin films. A 2-row film in free space (no walls: a splash sheet) is flagged entirely: each row
//! has n = 0.56 n0 and |F| = 0.75 F_flat. A 1-row jet has F = 0 exactly by symmetry (every
//! neighbour is matched by its mirror image), so ONLY the thin-film rule (n = 0.28 n0 < 0.85 n0)
//! flags it: with the film threshold set to 0 nothing of the jet is flagged. Integer comparisons.
TEST(SurfaceAsymmetry, FlagsThinFilmsEntirely) {
  const double l0 = 0.004;
  const int length = 20;
  const LatticeConstants k = computeLatticeConstants(2, l0, 3.1 * l0);
  Cloud film;
  film.addBlock(length, 2, l0, 0.0, 0.0, kFluid);
  const Detection f = detect(film, k);
  EXPECT_EQ(f.countAsymmetry, film.size());
  for (int i = 0; i < film.size(); ++i) EXPECT_EQ(f.byAsymmetry[i], 1) << i;
  const int middle = length / 2;
  std::cout << "2-row film: n / n0 = " << f.n[middle] / k.numberDensity
            << ", |F| / F_flat = " << std::hypot(f.F[middle].x, f.F[middle].y) / k.flatSurfaceAsymmetry << "\n";

  Cloud jet;
  jet.addBlock(length, 1, l0, 0.0, 0.0, kFluid);
  const Detection j = detect(jet, k);
  EXPECT_EQ(j.countAsymmetry, jet.size());
  EXPECT_EQ(j.F[middle].y, 0.0);
  EXPECT_LT(std::abs(j.F[middle].x), 1e-14);
  EXPECT_LT(j.n[middle], kFilm * k.numberDensity);
  const Detection withoutFilmRule = detect(jet, k, 0.0);
  const int reach = 3;
  for (int i = reach; i < jet.size() - reach; ++i) EXPECT_EQ(withoutFilmRule.byAsymmetry[i], 0) << i;
}

}  // namespace
