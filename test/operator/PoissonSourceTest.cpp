//! \file PoissonSourceTest.cpp
//! Right-hand sides of the PPE: the MPS source (eq. 4) and the higher-order source HS (eq. 17 with
//! the sign derived in docs/methods.md). The signs are what makes a compressed region a pressure maximum:
//! the PPE is <lap p> = s and a maximum of p has <lap p> < 0, so compression must give s < 0.
//! (The solve itself, positive pressure in a compressed block, is in test/solver/PressureSignTest.)
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "LatticeFixtures.hpp"
#include "trimps/operator/NumberDensity.hpp"
#include "trimps/operator/PoissonSource.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The three lattice shells inside r_e = 2.1 l0, counted by hand (see LatticeConstantsTest.cpp):
// 4 at l0, 4 at sqrt(2) l0, 4 at 2 l0.
struct Shell {
  double distance;  // in units of l0
  int count;
};
const Shell kShells21[] = {{1.0, 4}, {std::sqrt(2.0), 4}, {2.0, 4}};

struct Scene {
  Cloud cloud;
  ParticleSet<2> particles;
  CellList<2> list;
};

Scene build(const Cloud& cloud, double cellSize) {
  Scene s{cloud, toParticles(cloud), CellList<2>()};
  s.list.build(s.particles.position, cellSize);
  return s;
}

//! HS source of a uniformly compressing field u = -A (r - r_c): u_ij = -A r_ij, so
//! r_ij . u_ij = -A r^2 and s_i = (rho / (n0 dt)) sum (r_e / r^3)(-A r^2) = -(rho A / (n0 dt)) sum r_e / r.
//! On an interior lattice particle, sum r_e / r is the hand sum over the shells; everywhere else
//! every pair still contributes with the same sign, so s_i < 0 on every particle with a neighbour.
//! Tolerance 1e-12 relative: the terms all have one sign (no cancellation in the sum), and forming
//! u_j - u_i loses ~eps |r - r_c| / l0 ~ 1e-14 relative.
TEST(PoissonSource, HigherOrderSourceOfUniformCompressionIsNegative) {
  const double l0 = 0.004, rho = 1000.0, dt = 5e-4, A = 3.0;
  const int side = 15;
  Cloud cloud;
  cloud.addBlock(side, side, l0, 0.2, 0.1, kFluid);
  const double xc = 0.2 + 7 * l0 + 0.3 * l0, yc = 0.1 + 7 * l0 - 0.2 * l0;  // off-centre on purpose
  for (int i = 0; i < cloud.size(); ++i) {
    cloud.u[i] = -A * (cloud.x[i] - xc);
    cloud.v[i] = -A * (cloud.y[i] - yc);
  }
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  Scene s = build(cloud, k.radius);
  ScalarView source("source", cloud.size());
  sourceHigherOrder(s.list, k, rho, dt, s.particles.velocity, s.particles.kind, source);
  const std::vector<double> hs = toHost(source);

  double shellSum = 0.0;  // sum_j r_e / r over the complete neighbourhood
  for (const Shell& sh : kShells21) shellSum += sh.count * 2.1 / sh.distance;
  const double expected = -(rho * A / (k.numberDensity * dt)) * shellSum;
  for (int i = 0; i < cloud.size(); ++i) {
    EXPECT_LT(hs[i], 0.0) << i;
    const int a = i % side, b = i / side;
    if (a >= 2 && a < side - 2 && b >= 2 && b < side - 2) {
      EXPECT_NEAR(hs[i], expected, 1e-12 * std::abs(expected)) << i;
    }
  }
}

//! HS source against a brute-force evaluation of s_i = (rho / (n0 dt)) sum_j (r_e / r^3) r_ij . u_ij
//! for a random velocity field on a jittered cloud with fluid, wall and dummy particles: every kind
//! of neighbour counts, dummy particles get s = 0. Tolerance: forward-error bound of the sum,
//! 4 (N + 4) eps times the sum of |terms| (the terms have both signs here).
TEST(PoissonSource, HigherOrderSourceMatchesBruteForce) {
  const double l0 = 0.004, rho = 998.0, dt = 2e-4;
  Cloud cloud;
  cloud.addBlock(14, 12, l0, 0.0, 0.0, kFluid);
  std::mt19937 rng(42);
  cloud.jitter(0.2 * l0, rng);
  std::uniform_real_distribution<double> vel(-0.5, 0.5);
  std::uniform_int_distribution<int> kindOf(0, 9);
  for (int i = 0; i < cloud.size(); ++i) {
    cloud.u[i] = vel(rng);
    cloud.v[i] = vel(rng);
    const int r = kindOf(rng);
    cloud.kind[i] = r < 6 ? kFluid : (r < 8 ? kWall : kDummy);
  }
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  Scene s = build(cloud, k.radius);
  ScalarView source("source", cloud.size());
  sourceHigherOrder(s.list, k, rho, dt, s.particles.velocity, s.particles.kind, source);
  const std::vector<double> hs = toHost(source);
  const double factor = rho / (k.numberDensity * dt);
  for (int i = 0; i < cloud.size(); ++i) {
    if (!carriesPressure(cloud.kind[i])) {
      EXPECT_EQ(hs[i], 0.0) << i;
      continue;
    }
    double sum = 0.0, size = 0.0;
    int terms = 0;
    forEachNeighbourBruteForce(cloud, i, k.radius, [&](int j, double dx, double dy, double r) {
      const double term = k.radius / (r * r * r) * (dx * (cloud.u[j] - cloud.u[i]) + dy * (cloud.v[j] - cloud.v[i]));
      sum += term;
      size += std::abs(term);
      ++terms;
    });
    EXPECT_NEAR(hs[i], factor * sum, 4.0 * (terms + 4) * kEps * factor * size) << i;
  }
}

//! Incompressible motions give no HS source: a uniform translation (u_ij = 0, exactly 0) and a
//! rigid rotation u = Omega (-(y - yc), x - xc) (r_ij . u_ij = Omega (-dy dx + dx dy) = 0; round-off
//! of forming u_j - u_i only, bounded by 1e-12 of the compression source of the same rate).
TEST(PoissonSource, HigherOrderSourceVanishesForRigidMotion) {
  const double l0 = 0.004, rho = 1000.0, dt = 1e-3, omega = 5.0;
  Cloud translation, rotation;
  translation.addBlock(9, 9, l0, 0.0, 0.0, kFluid);
  rotation = translation;
  const double xc = 4 * l0, yc = 4 * l0;
  for (int i = 0; i < translation.size(); ++i) {
    translation.u[i] = 0.7;
    translation.v[i] = -1.3;
    rotation.u[i] = -omega * (rotation.y[i] - yc);
    rotation.v[i] = omega * (rotation.x[i] - xc);
  }
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  double shellSum = 0.0;
  for (const Shell& sh : kShells21) shellSum += sh.count * 2.1 / sh.distance;
  const double compressionScale = rho * omega / (k.numberDensity * dt) * shellSum;
  for (const Cloud* c : {&translation, &rotation}) {
    Scene s = build(*c, k.radius);
    ScalarView source("source", c->size());
    sourceHigherOrder(s.list, k, rho, dt, s.particles.velocity, s.particles.kind, source);
    for (double v : toHost(source)) {
      if (c == &translation) {
        EXPECT_EQ(v, 0.0);
      } else {
        EXPECT_NEAR(v, 0.0, 1e-12 * compressionScale);
      }
    }
  }
}

// Number density on the lattice of spacing a l0 with r_e = 2.1 l0, the three shells of 2.1:
// valid for 0.94 < a < 1.05 (sqrt5 a > 2.1 and 2 a < 2.1).
double handNumberDensity(double a) {
  double n = 0.0;
  for (const Shell& sh : kShells21) n += sh.count * (2.1 / (a * sh.distance) - 1.0);
  return n;
}

//! MPS source s = (rho / dt^2) (n0 - n*) / n0: a lattice compressed to 0.95 l0 (n* > n0) gives
//! s < 0 (a pressure maximum), one stretched to 1.04 l0 gives s > 0, with the value computed from
//! the hand lattice sums of n* and n0 (relative 1e-12: sums of a dozen positive terms, then one
//! subtraction n0 - n* that loses a factor n0 / |n0 - n*| ~ 10 of relative accuracy). Dummy
//! particles get s = 0.
TEST(PoissonSource, MpsSourceSignFollowsCompression) {
  const double l0 = 0.004, rho = 1000.0, dt = 1e-3;
  const LatticeConstants k = computeLatticeConstants(2, l0, 2.1 * l0);
  const double n0 = handNumberDensity(1.0);
  ASSERT_NEAR(k.numberDensity, n0, 1e-13 * n0);
  for (const double a : {0.95, 1.04}) {
    Cloud cloud;
    cloud.addBlock(9, 9, a * l0, 0.0, 0.0, kFluid);
    cloud.kind[0] = kDummy;
    Scene s = build(cloud, k.radius);
    ScalarView n("n", cloud.size()), source("source", cloud.size());
    computeNumberDensity(s.list, k.radius, n);
    sourceMPS(n, k, rho, dt, s.particles.kind, source);
    const std::vector<double> values = toHost(source);
    const double expected = rho / (dt * dt) * (n0 - handNumberDensity(a)) / n0;
    const int centre = 4 * 9 + 4;
    EXPECT_NEAR(values[centre], expected, 1e-12 * std::abs(expected)) << a;
    if (a < 1.0) {
      EXPECT_LT(values[centre], 0.0);
    } else {
      EXPECT_GT(values[centre], 0.0);
    }
    EXPECT_EQ(values[0], 0.0);
  }
}

//! poissonSource dispatches on the model and uses the number-density kernel: MPS gives sourceMPS,
//! HigherOrder gives sourceHigherOrder, and with gamma > 0 the mixed source HS + gamma MPS. The
//! composition is checked against the two sources computed separately (one multiply-add of
//! round-off: 1e-14 relative to the larger of the two).
// Fluid particles get velocities uniform in [-0.2, 0.2] m/s; wall and dummy particles stay at rest.
void randomFluidVelocities(Cloud& cloud, std::mt19937& rng) {
  std::uniform_real_distribution<double> vel(-0.2, 0.2);
  for (int i = 0; i < cloud.size(); ++i) {
    if (cloud.kind[i] != kFluid) continue;
    cloud.u[i] = vel(rng);
    cloud.v[i] = vel(rng);
  }
}

// Radii in multiples of l0; the gradient's is the number density's.
MpsParameters sourceParameters(double l0, double numberDensityRadius, double laplacianRadius) {
  MpsParameters parameters;
  parameters.spacing = l0;
  parameters.numberDensityKernel = computeLatticeConstants(2, l0, numberDensityRadius * l0);
  parameters.gradientKernel = parameters.numberDensityKernel;
  parameters.laplacianKernel = computeLatticeConstants(2, l0, laplacianRadius * l0);
  return parameters;
}

TEST(PoissonSource, DispatchAndMixedSource) {
  const double l0 = 0.004, dt = 1e-3;
  Cloud cloud;
  cloud.addBlock(10, 10, l0, 0.0, 0.0, kFluid);
  std::mt19937 rng(9);
  cloud.jitter(0.1 * l0, rng);
  randomFluidVelocities(cloud, rng);
  // the Laplacian's radius differs: it must not be the one used
  MpsParameters parameters = sourceParameters(l0, 2.1, 3.1);
  Scene s = build(cloud, parameters.largestRadius());
  ScalarView n("n", cloud.size()), work("work", cloud.size()), source("source", cloud.size());
  ScalarView mps("mps", cloud.size()), hs("hs", cloud.size());
  computeNumberDensity(s.list, parameters.numberDensityKernel.radius, n);
  sourceMPS(n, parameters.numberDensityKernel, parameters.density, dt, s.particles.kind, mps);
  sourceHigherOrder(s.list, parameters.numberDensityKernel, parameters.density, dt, s.particles.velocity,
                    s.particles.kind, hs);
  const std::vector<double> mpsHost = toHost(mps), hsHost = toHost(hs);

  poissonSource(SourceModel::MPS, parameters, dt, s.list, n, s.particles.velocity, s.particles.kind, work, source);
  EXPECT_EQ(toHost(source), mpsHost);
  poissonSource(SourceModel::HigherOrder, parameters, dt, s.list, n, s.particles.velocity, s.particles.kind, work,
                source);
  EXPECT_EQ(toHost(source), hsHost);
  parameters.mixedSourceCoefficient = 0.1;
  poissonSource(SourceModel::HigherOrder, parameters, dt, s.list, n, s.particles.velocity, s.particles.kind, work,
                source);
  const std::vector<double> mixed = toHost(source);
  for (int i = 0; i < cloud.size(); ++i) {
    const double expected = hsHost[i] + 0.1 * mpsHost[i];
    EXPECT_NEAR(mixed[i], expected, 1e-14 * std::max(std::abs(hsHost[i]), std::abs(mpsHost[i]))) << i;
  }
}

// The wall source: with wallDivergenceOnly the wall particles get the HS source and nothing else,
// whatever the model and the mixed share; fluid particles keep theirs. A dry tank (wall and dummy
// layers, no fluid near a stretch of wall) at rest with a moving fluid block elsewhere: the dry
// wall's number density is short of n0, which the MPS term reads as expansion.
TEST(PoissonSource, WallDivergenceOnlyGivesWallParticlesTheHsSourceAlone) {
  const double l0 = 0.004, dt = 1e-3;
  Cloud cloud = tank(12, 4, 6, l0);  // the side walls stand 6 rows above the water: dry there
  std::mt19937 rng(3);
  randomFluidVelocities(cloud, rng);
  MpsParameters parameters = sourceParameters(l0, 3.1, 3.1);
  parameters.mixedSourceCoefficient = 0.01;
  Scene s = build(cloud, parameters.largestRadius());
  const int n = cloud.size();
  ScalarView nd("n", n), work("work", n), source("source", n), mps("mps", n), hs("hs", n);
  computeNumberDensity(s.list, parameters.numberDensityKernel.radius, nd);
  sourceMPS(nd, parameters.numberDensityKernel, parameters.density, dt, s.particles.kind, mps);
  sourceHigherOrder(s.list, parameters.numberDensityKernel, parameters.density, dt, s.particles.velocity,
                    s.particles.kind, hs);
  const std::vector<double> mpsHost = toHost(mps), hsHost = toHost(hs);
  int dryWall = 0;
  for (SourceModel model : {SourceModel::MPS, SourceModel::HigherOrder}) {
    poissonSource(model, parameters, dt, s.list, nd, s.particles.velocity, s.particles.kind, work, source, IntView(),
                  true);
    const std::vector<double> got = toHost(source);
    for (int i = 0; i < n; ++i) {
      const double fluidValue = model == SourceModel::MPS ? mpsHost[i] : hsHost[i] + 0.01 * mpsHost[i];
      if (cloud.kind[i] == kWall) {
        EXPECT_DOUBLE_EQ(got[i], hsHost[i]) << "wall particle " << i;
        // a dry wall particle high on a side wall: at rest among particles at rest, no source at all,
        // where the MPS term alone would read its deficit (n < n0: s > 0, a suction in the PPE's
        // sign convention) as expansion
        if (cloud.y[i] > 7.0 * l0) {
          ++dryWall;
          EXPECT_EQ(got[i], 0.0);
          EXPECT_GT(mpsHost[i], 0.0) << "the dry wall is short of n0";
        }
      } else if (cloud.kind[i] == kFluid) {
        EXPECT_NEAR(got[i], fluidValue, 1e-12 * (std::abs(hsHost[i]) + std::abs(mpsHost[i]))) << "fluid " << i;
      }
    }
  }
  EXPECT_GT(dryWall, 0);
}

}  // namespace
