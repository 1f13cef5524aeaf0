//! \file LaplacianTest.cpp
//! The MPS Laplacian model <lap phi>_i = (2d / (lambda n0)) sum_j (phi_j - phi_i) w_ij and the
//! viscous term built on it.
//!
//! Why quadratics are exact on a full lattice: with r_ij = (dx, dy), a quadratic
//! phi = a x^2 + b xy + c y^2 + d x + e y + f has phi_j - phi_i = grad phi_i . r_ij
//! + a dx^2 + b dx dy + c dy^2. On a complete square-lattice neighbourhood the kernel sums of the
//! odd moments (dx, dy, dx dy) vanish by symmetry and sum dx^2 w = sum dy^2 w = (1/2) sum r^2 w,
//! which is (1/2) lambda n0 by the very definition of lambda. So the sum is (a + c) lambda n0 / 2
//! and the model returns (2d / (lambda n0)) (a + c) lambda n0 / 2 = 2 (a + c) for d = 2: exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include "LatticeFixtures.hpp"
#include "trimps/operator/Laplacian.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct Quadratic {
  double a, b, c, d, e, f;
  double operator()(double x, double y) const { return a * x * x + b * x * y + c * y * y + d * x + e * y + f; }
  double laplacian() const { return 2.0 * (a + c); }
};

std::vector<double> sample(const Cloud& cloud, const Quadratic& q) {
  std::vector<double> phi(cloud.size());
  for (int i = 0; i < cloud.size(); ++i) phi[i] = q(cloud.x[i], cloud.y[i]);
  return phi;
}

std::vector<double> laplacianOf(const Cloud& cloud, const LatticeConstants& k, const std::vector<double>& phi) {
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, k.radius);
  ScalarView out("laplacian", cloud.size());
  laplacianOfScalar(list, k, toView(phi), out);
  return toHost(out);
}

//! On every interior particle of a 21 x 21 lattice (complete neighbourhood for the radius), the
//! Laplacian of x^2 + y^2 is 4 and that of a general quadratic with linear and constant parts is
//! 2 (a + c), for r_e = 2.1, 3.1 and 4.0 l0, off the origin (so the gradient part must cancel).
//! Tolerance: a forward-error bound for the sum, 4 (N + 4) eps S with N the number of neighbours
//! and S = (2d / (lambda n0)) sum_j (|phi_j| + |phi_i|) w_ij the size of what is summed (the
//! differences phi_j - phi_i cancel, so the error scales with |phi|, not with the result). A wrong
//! lambda, n0 or factor 2d shows up at O(1) relative, far above this.
TEST(Laplacian, ExactForQuadraticsOnInteriorLatticeParticles) {
  const double l0 = 0.01, x0 = 0.37, y0 = -0.21;
  const int side = 21;
  Cloud cloud;
  cloud.addBlock(side, side, l0, x0, y0, kFluid);
  const Quadratic paraboloid{1, 0, 1, 0, 0, 0};
  const Quadratic general{3.0, -1.7, 0.8, 2.0, -5.0, 1.0};
  for (const double reOverL0 : {2.1, 3.1, 4.0}) {
    const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
    const int reach = static_cast<int>(std::ceil(reOverL0));
    for (const Quadratic& q : {paraboloid, general}) {
      const std::vector<double> phi = sample(cloud, q);
      const std::vector<double> lap = laplacianOf(cloud, k, phi);
      const double coefficient = 2.0 * spaceDim / (k.lambda * k.numberDensity);
      int checked = 0;
      for (int b = reach; b < side - reach; ++b) {
        for (int a = reach; a < side - reach; ++a) {
          const int i = b * side + a;
          double scale = 0.0;
          int terms = 0;
          forEachNeighbourBruteForce(cloud, i, k.radius, [&](int j, double, double, double r) {
            scale += (std::abs(phi[j]) + std::abs(phi[i])) * kernel(r, k.radius);
            ++terms;
          });
          scale *= coefficient;
          const double bound = 4.0 * (terms + 4) * kEps * scale;
          ASSERT_NEAR(lap[i], q.laplacian(), bound)
              << "r_e = " << reOverL0 << " l0, particle (" << a << ", " << b << ")";
          ++checked;
        }
      }
      EXPECT_EQ(checked, (side - 2 * reach) * (side - 2 * reach));
    }
  }
}

struct ErrorStatistics {
  double worst = 0.0, mean = 0.0;
};

// Relative error |<lap phi_i>_i - 4| / 4 of phi_i(r) = |r - c_i|^2 at every interior particle i of
// a 17 x 17 lattice whose particles are displaced by independent uniform offsets in
// [-amplitude, amplitude]^2, c_i being the undisplaced site of i, over several realisations.
ErrorStatistics jitteredLaplacianErrors(double reOverL0, double amplitudeOverL0, int realisations, std::mt19937& rng) {
  const double l0 = 0.01;
  const int side = 17;
  const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
  const int reach = static_cast<int>(std::ceil(reOverL0)) + 1;  // + 1: jitter may pull a site out
  ErrorStatistics stats;
  int samples = 0;
  for (int realisation = 0; realisation < realisations; ++realisation) {
    Cloud lattice;
    lattice.addBlock(side, side, l0, 0.0, 0.0, kFluid);
    Cloud cloud = lattice;
    cloud.jitter(amplitudeOverL0 * l0, rng);
    ParticleSet<2> p = toParticles(cloud);
    CellList<2> list;
    list.build(p.position, k.radius);
    ScalarView phi("phi", cloud.size()), out("laplacian", cloud.size());
    auto phiHost = Kokkos::create_mirror_view(phi);
    for (int b = reach; b < side - reach; ++b) {
      for (int a = reach; a < side - reach; ++a) {
        const int i = b * side + a;
        for (int j = 0; j < cloud.size(); ++j)
          phiHost(j) = std::pow(cloud.x[j] - lattice.x[i], 2) + std::pow(cloud.y[j] - lattice.y[i], 2);
        Kokkos::deep_copy(phi, phiHost);
        laplacianOfScalar(list, k, phi, out);
        double value;
        Kokkos::deep_copy(value, Kokkos::subview(out, i));
        const double error = std::abs(value - 4.0) / 4.0;
        stats.worst = std::max(stats.worst, error);
        stats.mean += error;
        ++samples;
      }
    }
  }
  stats.mean /= samples;
  return stats;
}

//! On a lattice with every particle displaced by an independent uniform offset of up to 5% of l0
//! per component, the Laplacian of phi_i(r) = |r - c_i|^2 (c_i the undisplaced site of the particle
//! evaluated, so grad phi_i at i is O(jitter), as for any smooth field sampled at the scale of l0)
//! has a bounded relative error, over 100 realisations x all interior particles, for each radius:
//! 8% (r_e = 2.1 l0), 4% (3.1 l0), 2.5% (4.0 l0).
//!
//! Why the error is O(jitter): the second moment sum r^2 w = sum (r_e r - r^2) moves by
//! sum (r_e - 2 r) delta r, and the first moment sum r_ij w = sum (r_e rhat - r_ij), which vanished
//! on the lattice, becomes O(r_e delta / r) per neighbour and is multiplied by
//! grad phi_i = 2 (r_i - c_i) = O(delta); both are first order in delta / l0 = 0.05, weighted
//! towards the nearest shells where w is largest, so a larger radius (more, flatter-weighted
//! neighbours) averages the error down. Measured worst cases over seeds 2024, 1, 77 of the
//! generator: 4.3-4.9% (2.1), 2.0-2.5% (3.1), 1.2-1.4% (4.0); each bound is 1.6-1.8x the worst seen.
//! First order is also checked directly: halving the jitter halves the mean error (ratio within
//! [1.6, 2.4]). A wrong constant gives O(1) errors, an error that does not shrink with the jitter
//! (e.g. a kernel evaluated at undisplaced distances, or a lambda from the wrong radius) fails the
//! ratio.
TEST(Laplacian, BoundedFirstOrderErrorOnJitteredLattice) {
  struct Case {
    double reOverL0, bound;
  };
  std::mt19937 rng(2024);
  for (const Case c : {Case{2.1, 0.08}, Case{3.1, 0.04}, Case{4.0, 0.025}}) {
    const ErrorStatistics full = jitteredLaplacianErrors(c.reOverL0, 0.05, 100, rng);
    const ErrorStatistics half = jitteredLaplacianErrors(c.reOverL0, 0.025, 30, rng);
    RecordProperty("worst_relative_error_re" + std::to_string(static_cast<int>(10 * c.reOverL0)),
                   std::to_string(full.worst));
    std::cout << "jittered-lattice Laplacian, r_e = " << c.reOverL0 << " l0: worst relative error " << full.worst
              << ", mean " << full.mean << ", mean at half the jitter " << half.mean << "\n";
    EXPECT_LT(full.worst, c.bound) << "r_e = " << c.reOverL0 << " l0";
    EXPECT_GT(full.worst, 1e-4);  // the jitter really perturbs the lattice
    EXPECT_GT(full.mean / half.mean, 1.6) << "r_e = " << c.reOverL0 << " l0";
    EXPECT_LT(full.mean / half.mean, 2.4) << "r_e = " << c.reOverL0 << " l0";
  }
}

//! The Laplacian of a constant is zero to round-off on every particle, including the surface of
//! the block (there the model is incomplete, but phi_j - phi_i = 0 term by term). Exact.
TEST(Laplacian, ConstantFieldHasZeroLaplacianEverywhere) {
  Cloud cloud;
  cloud.addBlock(9, 7, 0.004, 0.0, 0.0, kFluid);
  std::mt19937 rng(3);
  cloud.jitter(0.001, rng);
  const LatticeConstants k = computeLatticeConstants(2, 0.004, 3.1 * 0.004);
  const std::vector<double> lap = laplacianOf(cloud, k, std::vector<double>(cloud.size(), 1234.5));
  for (double v : lap) EXPECT_EQ(v, 0.0);
}

//! Viscous term: nu <lap u> is 0 for a linear velocity field and nu (2 (a + c)) per component for a
//! quadratic one, on interior lattice fluid particles (same exactness argument and round-off bound
//! as above with |u| in place of |phi|: S ~ nu (4 / lambda) |u| with lambda = 1.39 l0^2, l0 = 0.01,
//! |u| <~ 1, times 4 (N + 4) eps = 1.4e-14 gives ~4e-10 nu; 1e-8 nu, relative to results of ~2.6 nu,
//! keeps a 25x margin and still catches any wrong constant). Wall and
//! dummy particles get zero acceleration (only fluid particles are advanced by it).
TEST(Laplacian, ViscousAccelerationOfPolynomialVelocityFields) {
  const double l0 = 0.01, nu = 1.0e-6 * 3.0;
  const int side = 13;
  Cloud cloud;
  cloud.addBlock(side, side, l0, 0.1, 0.2, kFluid);
  for (int a = 0; a < side; ++a) cloud.kind[a] = kWall;  // bottom row wall
  cloud.kind[side * side - 1] = kDummy;
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  const Quadratic qu{1.5, 0.3, -0.2, 1.0, 2.0, 0.1}, qv{-0.4, 2.0, 2.2, -3.0, 0.5, 0.0};
  std::vector<Vec2> u(cloud.size()), linear(cloud.size());
  for (int i = 0; i < cloud.size(); ++i) {
    u[i] = {qu(cloud.x[i], cloud.y[i]), qv(cloud.x[i], cloud.y[i])};
    linear[i] = {0.5 + 2.0 * cloud.x[i] - cloud.y[i], -1.0 + 0.3 * cloud.x[i] + 4.0 * cloud.y[i]};
  }
  ParticleSet<2> p = toParticles(cloud);
  CellList<2> list;
  list.build(p.position, k.radius);
  VectorView<2> acc("acceleration", cloud.size());
  viscousAcceleration(list, k, nu, toView(u), p.kind, acc);
  const std::vector<Vec2> a = toHost(acc);
  viscousAcceleration(list, k, nu, toView(linear), p.kind, acc);
  const std::vector<Vec2> a0 = toHost(acc);
  for (int b = 2; b < side - 2; ++b) {
    for (int c = 2; c < side - 2; ++c) {
      const int i = b * side + c;
      EXPECT_NEAR(a[i].x, nu * qu.laplacian(), 1e-8 * nu * std::abs(qu.laplacian())) << i;
      EXPECT_NEAR(a[i].y, nu * qv.laplacian(), 1e-8 * nu * std::abs(qv.laplacian())) << i;
      EXPECT_NEAR(a0[i].x, 0.0, 1e-8 * nu) << i;
      EXPECT_NEAR(a0[i].y, 0.0, 1e-8 * nu) << i;
    }
  }
  for (int i = 0; i < cloud.size(); ++i) {
    if (isFluid(cloud.kind[i])) continue;
    EXPECT_EQ(a[i].x, 0.0);
    EXPECT_EQ(a[i].y, 0.0);
  }
}

}  // namespace
