//! \file ThreeDimensionsTest.cpp
//! The operators compiled for Dim = 3 on the cubic lattice and on a disordered 3D cloud: the number
//! density equals n0 of the cubic lattice, the Laplacian is exact for a quadratic field and the
//! pressure gradient for a linear one on the full lattice, the corrected gradient is exact for a
//! linear field on the disordered cloud (the 3 x 3 inverse), the shifting's velocity correction is
//! exact for a linear velocity, a collision keeps momentum, and the PPE matrix is symmetric with
//! zero row sums inside the fluid.
#include <gtest/gtest.h>

#include <Teuchos_DefaultComm.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "trimps/operator/Collision.hpp"
#include "trimps/operator/GradientCorrection.hpp"
#include "trimps/operator/Laplacian.hpp"
#include "trimps/operator/NumberDensity.hpp"
#include "trimps/operator/ParticleShifting.hpp"
#include "trimps/operator/PoissonMatrix.hpp"
#include "trimps/operator/PressureGradient.hpp"

namespace {

using namespace trimps;
using Point = std::array<double, 3>;

constexpr double l0 = 0.1;
constexpr int side = 11;  // particles per edge of the lattice block

//! The cubic lattice block, x fastest; jitter > 0 displaces every particle by up to jitter l0 per axis.
std::vector<Point> latticeBlock(double jitter, unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter * l0, jitter * l0);
  std::vector<Point> p;
  for (int c = 0; c < side; ++c)
    for (int b = 0; b < side; ++b)
      for (int a = 0; a < side; ++a) p.push_back({a * l0 + u(rng), b * l0 + u(rng), c * l0 + u(rng)});
  return p;
}

ParticleSet<3> particlesAt(const std::vector<Point>& points) {
  ParticleSet<3> set(static_cast<int>(points.size()));
  auto h = copyToHost(set);
  for (size_t i = 0; i < points.size(); ++i) {
    for (int d = 0; d < 3; ++d) h.position(i, d) = points[i][d];
    h.globalId(i) = static_cast<long long>(i);
    h.kind(i) = kindCode(ParticleKind::Fluid);
  }
  Kokkos::deep_copy(set.position, h.position);
  Kokkos::deep_copy(set.globalId, h.globalId);
  Kokkos::deep_copy(set.kind, h.kind);
  return set;
}

//! Whether particle (a, b, c) of the block has its whole neighbourhood within the radius inside it.
bool interior(int i, double radiusInSpacings) {
  const int reach = static_cast<int>(std::ceil(radiusInSpacings));
  const int index[3] = {i % side, (i / side) % side, i / (side * side)};
  for (int d = 0; d < 3; ++d)
    if (index[d] < reach || index[d] >= side - reach) return false;
  return true;
}

ScalarView scalarField(const std::vector<Point>& p, double (*f)(const Point&)) {
  ScalarView v("field", p.size());
  auto h = Kokkos::create_mirror_view(v);
  for (size_t i = 0; i < p.size(); ++i) h(i) = f(p[i]);
  Kokkos::deep_copy(v, h);
  return v;
}

double quadratic(const Point& r) { return r[0] * r[0] + 2.0 * r[1] * r[1] + 3.0 * r[2] * r[2] + r[0] - 4.0 * r[2]; }
constexpr double quadraticLaplacian = 2.0 + 4.0 + 6.0;
double linear(const Point& r) { return 2.0 * r[0] - 3.0 * r[1] + 5.0 * r[2] + 7.0; }
constexpr double linearGradient[3] = {2.0, -3.0, 5.0};

//! n_i = n0 of the cubic lattice inside the block, and the standard Laplacian of a quadratic is
//! exact there (the lattice's symmetry makes the odd moments vanish and the second ones lambda n0 / 3):
//! to rounding, 1e-9 relative to the field's size over l0^2.
TEST(ThreeDimensions, NumberDensityAndLaplacianOnTheCubicLattice) {
  const std::vector<Point> p = latticeBlock(0.0);
  const ParticleSet<3> set = particlesAt(p);
  for (const double re : {2.1, 3.1}) {
    const LatticeConstants k = computeLatticeConstants(3, l0, re * l0);
    CellList<3> list;
    list.build(set.position, k.radius);
    computeNumberDensity(list, k.radius, set.numberDensity);
    ScalarView laplacian("laplacian", p.size());
    laplacianOfScalar(list, k, scalarField(p, quadratic), laplacian);
    auto n = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), set.numberDensity);
    auto lap = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), laplacian);
    int checked = 0;
    for (int i = 0; i < static_cast<int>(p.size()); ++i) {
      if (!interior(i, re)) continue;
      ++checked;
      ASSERT_NEAR(n(i), k.numberDensity, 1e-12 * k.numberDensity) << i;
      ASSERT_NEAR(lap(i), quadraticLaplacian, 1e-9 * quadraticLaplacian) << i;
    }
    EXPECT_GE(checked, 27);  // (11 - 2 x 4)^3 at 3.1 l0
  }
}

//! The MPS, CMPS (global minimum) and difference gradients of a linear pressure are exact inside
//! the full cubic lattice (the pair sums give (n0 / 3) I, which d / n0 undoes).
TEST(ThreeDimensions, GradientOfALinearFieldOnTheCubicLattice) {
  const std::vector<Point> p = latticeBlock(0.0);
  const ParticleSet<3> set = particlesAt(p);
  const LatticeConstants k = computeLatticeConstants(3, l0, 2.1 * l0);
  CellList<3> list;
  list.build(set.position, k.radius);
  const ScalarView pressure = scalarField(p, linear);
  for (const GradientModel model : {GradientModel::MPS, GradientModel::CMPS, GradientModel::Difference}) {
    ScalarView work("work", p.size()), minimum("minimum", p.size());
    VectorView<3> gradient("gradient", p.size());
    pressureGradient(model, CmpsMinimum::Global, list, k, false, pressure, set.kind, work, minimum, gradient);
    auto g = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), gradient);
    for (int i = 0; i < static_cast<int>(p.size()); ++i) {
      if (!interior(i, 2.1)) continue;
      for (int d = 0; d < 3; ++d) ASSERT_NEAR(g(i, d), linearGradient[d], 1e-9) << i << " " << d;
    }
  }
}

//! On a disordered cloud (every particle moved by up to 0.2 l0 per axis) the difference gradient
//! corrected by the 3 x 3 corrective matrix is exact for a linear pressure wherever the matrix is
//! invertible, the block's faces and corners included (a one-sided neighbourhood still spans space);
//! uncorrected, it is not (the check has teeth).
TEST(ThreeDimensions, CorrectedGradientIsExactOnADisorderedCloud) {
  const std::vector<Point> p = latticeBlock(0.2);
  const ParticleSet<3> set = particlesAt(p);
  const LatticeConstants k = computeLatticeConstants(3, l0, 2.1 * l0);
  CellList<3> list;
  list.build(set.position, k.radius);
  const ScalarView pressure = scalarField(p, linear);
  SymmetricTensorView<3> correction("correction", p.size());
  // A low determinant floor: the corner particles see an eighth of a neighbourhood (det ~ 1/512 of
  // the lattice's), still invertible.
  const int fallbacks = correctiveMatrix(list, k, 1e-6, set.kind, correction);
  EXPECT_EQ(fallbacks, 0);
  ScalarView work("work", p.size()), minimum("minimum", p.size());
  VectorView<3> corrected("corrected", p.size()), plain("plain", p.size());
  pressureGradient(GradientModel::Difference, CmpsMinimum::Global, list, k, false, pressure, set.kind, work, minimum,
                   corrected, nullptr, correction);
  pressureGradient(GradientModel::Difference, CmpsMinimum::Global, list, k, false, pressure, set.kind, work, minimum,
                   plain);
  auto g = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), corrected);
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plain);
  double worstPlain = 0.0;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    for (int d = 0; d < 3; ++d) {
      ASSERT_NEAR(g(i, d), linearGradient[d], 1e-9) << i << " " << d;
      worstPlain = std::max(worstPlain, std::abs(u(i, d) - linearGradient[d]));
    }
  }
  EXPECT_GT(worstPlain, 0.1);
}

//! The shifting's velocity update u += (grad u) dr with grad u from the corrected difference form:
//! exact for a linear velocity field u = G r on the disordered cloud, for every interior particle
//! that moved (1e-9 relative to |G dr|).
TEST(ThreeDimensions, ShiftingCarriesALinearVelocityExactly) {
  const std::vector<Point> p = latticeBlock(0.2, 11);
  ParticleSet<3> set = particlesAt(p);
  const double G[3][3] = {{0.3, -0.2, 0.1}, {0.5, 0.1, -0.4}, {-0.1, 0.2, 0.25}};
  {
    auto h = Kokkos::create_mirror_view(set.velocity);
    for (size_t i = 0; i < p.size(); ++i)
      for (int a = 0; a < 3; ++a) h(i, a) = G[a][0] * p[i][0] + G[a][1] * p[i][1] + G[a][2] * p[i][2];
    Kokkos::deep_copy(set.velocity, h);
  }
  const LatticeConstants k = computeLatticeConstants(3, l0, 2.1 * l0);
  CellList<3> list;
  list.build(set.position, k.radius);
  VectorView<3> shift("shift", p.size()), change("change", p.size());
  const ShiftReport report =
      shiftParticles(list, k, l0, 2.0, 0.1, 0.01, set.kind, set.freeSurface, set.velocity, set.position, shift, change);
  EXPECT_GT(report.shifted, 1000);
  auto s = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), shift);
  auto du = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), change);
  int checked = 0;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    if (!interior(i, 2.1)) continue;
    for (int a = 0; a < 3; ++a) {
      const double expected = G[a][0] * s(i, 0) + G[a][1] * s(i, 1) + G[a][2] * s(i, 2);
      ASSERT_NEAR(du(i, a), expected, 1e-9 * (std::abs(expected) + 1e-6)) << i << " " << a;
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

//! Two fluid particles approaching along a skew 3D line closer than the collision distance: the
//! collision keeps their total momentum and reverses their approach speed times the restitution.
TEST(ThreeDimensions, CollisionKeepsMomentum) {
  const Point e = {1.0 / std::sqrt(14.0), 2.0 / std::sqrt(14.0), 3.0 / std::sqrt(14.0)};
  const double gap = 0.3 * l0;
  ParticleSet<3> set = particlesAt({{0.0, 0.0, 0.0}, {gap * e[0], gap * e[1], gap * e[2]}});
  auto h = Kokkos::create_mirror_view(set.velocity);
  const double u0[3] = {0.4, -0.1, 0.2}, u1[3] = {-0.3, 0.2, -0.5};
  for (int d = 0; d < 3; ++d) {
    h(0, d) = u0[d];
    h(1, d) = u1[d];
  }
  Kokkos::deep_copy(set.velocity, h);
  CellList<3> list;
  list.build(set.position, 0.5 * l0);
  VectorView<3> change("change", 2);
  const double restitution = 0.2;
  EXPECT_EQ(applyCollisions(list, 0.5 * l0, restitution, 1e-3, set.kind, set.velocity, set.position, change), 2);
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), set.velocity);
  double approachBefore = 0.0, approachAfter = 0.0;
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(u(0, d) + u(1, d), u0[d] + u1[d], 1e-15) << d;
    approachBefore += (u1[d] - u0[d]) * e[d];
    approachAfter += (u(1, d) - u(0, d)) * e[d];
  }
  EXPECT_LT(approachBefore, 0.0);
  EXPECT_NEAR(approachAfter, -restitution * approachBefore, 1e-14);
}

//! The PPE matrix of a 3D block with its top layer on the free surface: symmetric, the coordinates
//! three columns, and inside the fluid (away from the surface and the block's sides) each row sums
//! to zero with the diagonal c n0 (the standard Laplacian, c = 6 / (lambda n0)).
TEST(ThreeDimensions, PoissonMatrixIsSymmetricWithZeroRowSums) {
  const std::vector<Point> p = latticeBlock(0.0);
  ParticleSet<3> set = particlesAt(p);
  {
    auto surface = Kokkos::create_mirror_view(set.freeSurface);
    for (size_t i = 0; i < p.size(); ++i) surface(i) = (i / (side * side) == side - 1) ? surfaceDirichlet : 0;
    Kokkos::deep_copy(set.freeSurface, surface);
  }
  MpsParameters parameters;
  parameters.spacing = l0;
  parameters.laplacianKernel = computeLatticeConstants(3, l0, 2.1 * l0);
  parameters.numberDensityKernel = parameters.gradientKernel = parameters.laplacianKernel;
  CellList<3> list;
  list.build(set.position, parameters.largestRadius());
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  std::vector<long long> ids(p.size());
  for (size_t i = 0; i < p.size(); ++i) ids[i] = static_cast<long long>(i);
  const Halo halo(comm, ids, {}, {});
  ScalarView source("source", p.size());
  PoissonSystem system(comm);
  system.assemble(list, set, halo, source, parameters, 1e-3);
  EXPECT_EQ(system.coordinates()->getNumVectors(), 3u);
  const auto A = system.matrix()->getLocalMatrixHost();
  const int n = A.numRows();
  ASSERT_EQ(n, static_cast<int>(p.size()));
  std::vector<std::vector<double>> dense(n, std::vector<double>(n, 0.0));
  for (int row = 0; row < n; ++row)
    for (auto k = A.graph.row_map(row); k < A.graph.row_map(row + 1); ++k) dense[row][A.graph.entries(k)] = A.values(k);
  const LatticeConstants& kernel = parameters.laplacianKernel;
  const double diagonal = 6.0 / (kernel.lambda * kernel.numberDensity) * kernel.numberDensity;
  int interiorRows = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) ASSERT_EQ(dense[i][j], dense[j][i]) << i << " " << j;
    // Rows whose neighbourhood is full and free of Dirichlet particles.
    const int c = i / (side * side);
    if (!interior(i, 2.1) || c + 3 >= side - 1) continue;
    double sum = 0.0;
    for (int j = 0; j < n; ++j) sum += dense[i][j];
    EXPECT_NEAR(sum, 0.0, 1e-9 * diagonal) << i;
    EXPECT_NEAR(dense[i][i], diagonal, 1e-12 * diagonal) << i;
    ++interiorRows;
  }
  EXPECT_GT(interiorRows, 50);
}

}  // namespace
