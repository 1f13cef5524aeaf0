//! \file PressureGradientTest.cpp
//! Pressure-gradient models: standard MPS (eqs. 2-3) and CMPS (eq. 9) with the two choices of
//! p_hat, on regular lattices (consistency for linear fields) and on disordered particles
//! (momentum conservation).
//!
//! Linear field p = p0 + g . r on a complete lattice neighbourhood, gradient radius r_e:
//!   MPS: sum_j (p_j - p_hat_i) r_ij w / r^2 = sum_j (g . r_ij) r_ij w / r^2
//!        + (p_i - p_hat_i) sum_j r_ij w / r^2. The second sum vanishes by symmetry and
//!        sum_j dx^2 w / r^2 = sum_j dy^2 w / r^2 = n0 / 2 (x <-> y symmetry), sum dx dy w / r^2 = 0,
//!        so the model (d / n0) (...) = (2 / n0) g n0 / 2 = g: exact.
//!   CMPS, global p_hat (one constant m): pair = p_i + p_j - 2m, and the p_i - 2m part multiplies
//!        sum r_ij w / r^2 = 0, leaving the same sum as MPS: exact.
//!   CMPS, neighbourhood p_hat (eq. 3 as printed): p_hat_i = p_i + min_k g . r_ik, and on a lattice
//!        min_k g . r_ik is the same constant c for every interior particle. Then
//!        pair = (p_i + p_j) - (p_i + c + p_j + c) = -2c for every j, and the sum of a constant
//!        times r_ij w / r^2 vanishes: the gradient is ZERO. This is the known inconsistency of the
//!        literal eq. (9); it is why CmpsMinimum::Global is the default, and the test pins it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include "LatticeFixtures.hpp"
#include "trimps/operator/PressureGradient.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct GradientResult {
  std::vector<Vec2> gradient;
  std::vector<double> work, minimum;
};

GradientResult gradientOf(const Cloud& cloud, const LatticeConstants& k, GradientModel model, CmpsMinimum variant,
                          bool clamp, const std::vector<double>& pressure) {
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, k.radius);
  ScalarView work("work", cloud.size()), minimum("minimum", cloud.size());
  VectorView<2> gradient("gradient", cloud.size());
  pressureGradient(model, variant, list, k, clamp, toView(pressure), p.kind, work, minimum, gradient);
  return {toHost(gradient), toHost(work), toHost(minimum)};
}

// A round-off bound for a gradient sum at particle i: every pair term is at most
// 4 max|p| w / r in size (|r_ij| / r^2 = 1 / r, and the pair bracket of CMPS has four pressures),
// the sum of N terms has a forward error of at most (N + 4) eps times the sum of their sizes, and
// the factor d / n0 multiplies it. Cancellation of p0 is what makes this necessary: the result is
// |g|, the terms are p0 / l0.
double roundoffBound(const Cloud& cloud, int i, const LatticeConstants& k, double maxPressure) {
  double scale = 0.0;
  int terms = 0;
  forEachNeighbourBruteForce(cloud, i, k.radius, [&](int, double, double, double r) {
    scale += 4.0 * maxPressure * kernel(r, k.radius) / r;
    ++terms;
  });
  return 4.0 * (terms + 4) * kEps * spaceDim / k.numberDensity * scale;
}

struct LinearField {
  double p0, gx, gy;
};

//! MPS gradient (neighbourhood p_hat) and CMPS gradient with the global p_hat reproduce the
//! gradient of a linear pressure field exactly (to the round-off bound above) on every interior
//! particle of a 21 x 21 lattice, for r_e = 2.1 and 3.1 l0, with and without clamping (the field
//! is positive so clamping must not matter). A wrong factor d / n0, a missing p_hat or a sign error
//! gives O(1) relative errors.
TEST(PressureGradient, MpsAndGlobalCmpsAreExactForLinearFieldsOnLattice) {
  const double l0 = 0.004;
  const int side = 21;
  Cloud cloud;
  cloud.addBlock(side, side, l0, 0.1, 0.05, kFluid);
  const LinearField field{2000.0, 30.0, -9810.0};  // hydrostatic-like: dominated by -rho g
  std::vector<double> pressure(cloud.size());
  double maxPressure = 0.0;
  for (int i = 0; i < cloud.size(); ++i) {
    pressure[i] = field.p0 + field.gx * cloud.x[i] + field.gy * cloud.y[i];
    ASSERT_GT(pressure[i], 0.0);
    maxPressure = std::max(maxPressure, std::abs(pressure[i]));
  }
  struct Variant {
    GradientModel model;
    CmpsMinimum minimum;
    const char* name;
  };
  for (const double reOverL0 : {2.1, 3.1}) {
    const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
    const int reach = static_cast<int>(std::ceil(reOverL0));
    for (const Variant v : {Variant{GradientModel::MPS, CmpsMinimum::Neighbourhood, "MPS"},
                            Variant{GradientModel::MPS, CmpsMinimum::Global, "MPS (cmpsMinimum ignored)"},
                            Variant{GradientModel::CMPS, CmpsMinimum::Global, "CMPS global"}}) {
      for (const bool clamp : {false, true}) {
        const GradientResult result = gradientOf(cloud, k, v.model, v.minimum, clamp, pressure);
        for (int b = reach; b < side - reach; ++b) {
          for (int a = reach; a < side - reach; ++a) {
            const int i = b * side + a;
            const double bound = roundoffBound(cloud, i, k, maxPressure);
            ASSERT_NEAR(result.gradient[i].x, field.gx, bound) << v.name << ", r_e = " << reOverL0 << ", i = " << i;
            ASSERT_NEAR(result.gradient[i].y, field.gy, bound) << v.name << ", r_e = " << reOverL0 << ", i = " << i;
          }
        }
      }
    }
  }
}

//! Regression pin of the known inconsistency of the literal eq. (9): with p_hat the neighbourhood
//! minimum, the CMPS gradient of a linear field is ZERO (to round-off) on every particle whose
//! neighbours all have complete neighbourhoods (2 reach from the edge), see the file comment.
//! Meanwhile the same field's true gradient is ~1e4 Pa/m, so this is not a tolerance artefact.
//! Near the edge (incomplete neighbourhoods) it is not zero, which also shows the test can fail.
TEST(PressureGradient, NeighbourhoodMinimumCmpsVanishesForLinearFields) {
  const double l0 = 0.004;
  const int side = 21;
  Cloud cloud;
  cloud.addBlock(side, side, l0, 0.1, 0.05, kFluid);
  std::vector<double> pressure(cloud.size());
  double maxPressure = 0.0;
  for (int i = 0; i < cloud.size(); ++i) {
    pressure[i] = 2000.0 + 30.0 * cloud.x[i] - 9810.0 * cloud.y[i];
    maxPressure = std::max(maxPressure, pressure[i]);
  }
  for (const double reOverL0 : {2.1, 3.1}) {
    const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
    const int reach = static_cast<int>(std::ceil(reOverL0));
    const GradientResult result =
        gradientOf(cloud, k, GradientModel::CMPS, CmpsMinimum::Neighbourhood, false, pressure);
    for (int b = 2 * reach; b < side - 2 * reach; ++b) {
      for (int a = 2 * reach; a < side - 2 * reach; ++a) {
        const int i = b * side + a;
        const double bound = roundoffBound(cloud, i, k, maxPressure);
        ASSERT_NEAR(result.gradient[i].x, 0.0, bound) << "r_e = " << reOverL0 << ", i = " << i;
        ASSERT_NEAR(result.gradient[i].y, 0.0, bound) << "r_e = " << reOverL0 << ", i = " << i;
      }
    }
    // reach rows below the top: its upper neighbours have truncated neighbourhoods
    const int edge = (side - 1 - reach) * side + side / 2;
    // measured 75 Pa/m at r_e = 2.1 l0, round-off ~1e-10
    EXPECT_GT(std::abs(result.gradient[edge].y), 1.0) << "r_e = " << reOverL0;
  }
}

//! p_hat: pressureMinimum is the minimum over i and its pressure-carrying neighbours (dummy
//! pressures are ignored), pressureGlobalMinimum the minimum over all pressure-carrying particles;
//! both compared exactly (a min is exact) with a brute-force search on a jittered mixed cloud.
TEST(PressureGradient, MinimaMatchBruteForce) {
  const double l0 = 0.01;
  Cloud cloud;
  cloud.addBlock(12, 12, l0, 0.0, 0.0, kFluid);
  std::mt19937 rng(7);
  cloud.jitter(0.2 * l0, rng);
  std::uniform_int_distribution<int> kindOf(0, 9);
  std::uniform_real_distribution<double> p(-500.0, 3000.0);
  std::vector<double> pressure(cloud.size());
  for (int i = 0; i < cloud.size(); ++i) {
    const int r = kindOf(rng);
    cloud.kind[i] = r < 6 ? kFluid : (r < 8 ? kWall : kDummy);
    pressure[i] = p(rng);
  }
  cloud.kind[5] = kDummy;
  pressure[5] = -1.0e6;  // a dummy with a huge negative pressure must not count
  const double radius = 2.1 * l0;
  ParticleSet<2> particles = toParticles(cloud);
  CellList<2> list;
  list.build(particles.position, radius);
  ScalarView minimum("minimum", cloud.size());
  pressureMinimum(list, radius, toView(pressure), particles.kind, minimum);
  const std::vector<double> local = toHost(minimum);
  pressureGlobalMinimum(toView(pressure), particles.kind, minimum);
  const std::vector<double> global = toHost(minimum);
  double globalExpected = INFINITY;
  for (int i = 0; i < cloud.size(); ++i)
    if (carriesPressure(cloud.kind[i])) globalExpected = std::min(globalExpected, pressure[i]);
  for (int i = 0; i < cloud.size(); ++i) {
    double expected = pressure[i];
    forEachNeighbourBruteForce(cloud, i, radius, [&](int j, double, double, double) {
      if (carriesPressure(cloud.kind[j])) expected = std::min(expected, pressure[j]);
    });
    EXPECT_EQ(local[i], expected) << i;
    EXPECT_EQ(global[i], globalExpected) << i;
  }
}

//! Clamping: with clamp set, the pressure used (work) is max(p, 0) and the gradient equals the
//! unclamped gradient of max(p, 0) bit for bit; without it, work is p. Dummies get zero gradient.
TEST(PressureGradient, ClampUsesNonNegativePressure) {
  const double l0 = 0.01;
  Cloud cloud;
  cloud.addBlock(10, 10, l0, 0.0, 0.0, kFluid);
  for (int i = 0; i < 10; ++i) cloud.kind[i] = kDummy;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> p(-1000.0, 1000.0);
  std::vector<double> pressure(cloud.size()), clamped(cloud.size());
  for (int i = 0; i < cloud.size(); ++i) {
    pressure[i] = p(rng);
    clamped[i] = std::max(pressure[i], 0.0);
  }
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  for (const GradientModel model : {GradientModel::MPS, GradientModel::CMPS}) {
    for (const CmpsMinimum variant : {CmpsMinimum::Neighbourhood, CmpsMinimum::Global}) {
      const GradientResult withClamp = gradientOf(cloud, k, model, variant, true, pressure);
      const GradientResult reference = gradientOf(cloud, k, model, variant, false, clamped);
      const GradientResult raw = gradientOf(cloud, k, model, variant, false, pressure);
      for (int i = 0; i < cloud.size(); ++i) {
        EXPECT_EQ(withClamp.work[i], clamped[i]);
        EXPECT_EQ(raw.work[i], pressure[i]);
        EXPECT_EQ(withClamp.gradient[i].x, reference.gradient[i].x);
        EXPECT_EQ(withClamp.gradient[i].y, reference.gradient[i].y);
        if (cloud.kind[i] == kDummy) {
          EXPECT_EQ(raw.gradient[i].x, 0.0);
          EXPECT_EQ(raw.gradient[i].y, 0.0);
        }
      }
    }
  }
}

// Disordered particles: a 16 x 16 lattice jittered by up to 25% of l0 per component (so no two
// particles come closer than 0.5 l0), kinds drawn at random (60% fluid, 25% wall, 15% dummy), and
// a random pressure field with negative values (unclamped) or clamped.
struct Disordered {
  Cloud cloud;
  std::vector<double> pressure;
};

Disordered disordered(unsigned seed, double l0) {
  Disordered d;
  d.cloud.addBlock(16, 16, l0, -0.02, 0.3, kFluid);
  std::mt19937 rng(seed);
  d.cloud.jitter(0.25 * l0, rng);
  std::uniform_int_distribution<int> kindOf(0, 19);
  std::uniform_real_distribution<double> p(-200.0, 5000.0);
  for (int i = 0; i < d.cloud.size(); ++i) {
    const int r = kindOf(rng);
    d.cloud.kind[i] = r < 12 ? kFluid : (r < 17 ? kWall : kDummy);
    d.pressure.push_back(p(rng));
  }
  return d;
}

//! Momentum: the CMPS pair term is antisymmetric in (i, j) (r_ji = -r_ij, the bracket and w are
//! symmetric, and both p_hat variants are per-particle values), so the sum of <grad p>_i over all
//! pressure-carrying particles vanishes for any pressure field and any particle arrangement.
//! Tolerance: |sum| < 1e-12 sum |grad|: the pair terms cancel exactly in exact arithmetic (and in
//! floating point each pair's two terms are exact negatives: dx_ji = -dx_ij bit for bit), so only
//! the summation rounds; the sum of the ~4000 pair terms has a relative error of at most
//! ~4000 eps ~ 1e-12 in the worst case, typically sqrt(4000) eps ~ 1e-14 (measured: below 1e-16).
//! The standard MPS gradient (always repulsive, not antisymmetric) on the same data is not
//! balanced: |sum| > 1e-3 sum |grad|. Its pair residue (p_j - p_i - p_hat_i + p_hat_j) r_ij w / r^2
//! is random here, so the net force is a random walk, ~1/sqrt(#pairs) of sum |grad|; measured at
//! least 7.5e-3 over these 3 seeds x 2 radii (fixed seeds, so this is deterministic), and at least
//! 4 orders of magnitude above the CMPS round-off.
TEST(PressureGradient, CmpsConservesMomentumOnDisorderedParticlesMpsDoesNot) {
  const double l0 = 0.004;
  double worst[2] = {0.0, INFINITY};  // largest CMPS ratio, smallest MPS ratio
  for (const unsigned seed : {1u, 2u, 3u}) {
    const Disordered d = disordered(seed, l0);
    for (const double reOverL0 : {2.1, 3.1}) {
      const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
      struct Variant {
        GradientModel model;
        CmpsMinimum minimum;
        bool clamp;
      };
      for (const Variant v : {Variant{GradientModel::CMPS, CmpsMinimum::Global, false},
                              Variant{GradientModel::CMPS, CmpsMinimum::Global, true},
                              Variant{GradientModel::CMPS, CmpsMinimum::Neighbourhood, false},
                              Variant{GradientModel::CMPS, CmpsMinimum::Neighbourhood, true},
                              Variant{GradientModel::MPS, CmpsMinimum::Neighbourhood, true}}) {
        const GradientResult result = gradientOf(d.cloud, k, v.model, v.minimum, v.clamp, d.pressure);
        double sx = 0.0, sy = 0.0, magnitude = 0.0;
        for (int i = 0; i < d.cloud.size(); ++i) {
          if (!carriesPressure(d.cloud.kind[i])) {
            EXPECT_EQ(result.gradient[i].x, 0.0);
            EXPECT_EQ(result.gradient[i].y, 0.0);
            continue;
          }
          sx += result.gradient[i].x;
          sy += result.gradient[i].y;
          magnitude += std::hypot(result.gradient[i].x, result.gradient[i].y);
        }
        const double ratio = std::hypot(sx, sy) / magnitude;
        SCOPED_TRACE("seed " + std::to_string(seed) + ", r_e = " + std::to_string(reOverL0) + ", model " +
                     (v.model == GradientModel::CMPS ? "CMPS" : "MPS") +
                     (v.minimum == CmpsMinimum::Global ? " global" : " neighbourhood") + (v.clamp ? " clamped" : ""));
        ASSERT_GT(magnitude, 0.0);
        worst[v.model == GradientModel::CMPS ? 0 : 1] =
            v.model == GradientModel::CMPS ? std::max(worst[0], ratio) : std::min(worst[1], ratio);
        if (v.model == GradientModel::CMPS) {
          EXPECT_LT(ratio, 1e-12);
        } else {
          EXPECT_GT(ratio, 1e-3);
        }
      }
    }
  }
  std::cout << "|sum grad| / sum |grad|: CMPS at most " << worst[0] << ", MPS at least " << worst[1] << "\n";
}

}  // namespace
