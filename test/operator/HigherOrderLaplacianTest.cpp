//! \file HigherOrderLaplacianTest.cpp
//! The higher-order Laplacian HL of the PPE (PoissonSystem::assemble with
//! PoissonScheme{LaplacianModel::HigherOrder}): rows A_ii = (c / n0) sum_j K_ij, A_ij = -(c / n0) K_ij,
//! K = r_e / r^3, c = MpsParameters::higherOrderLaplacianCoefficient; its lattice constant
//! LatticeConstants::higherOrderSum; and its relation to the HS divergence.
//!
//! The lattice algebra. Let S = sum_j 1 / r_ij over a complete lattice neighbourhood (r < r_e).
//!  * HL of a quadratic q(r) = a x^2 + b xy + c' y^2 + (linear) on an interior row: q_j - q_i =
//!    grad q_i . r_ij + a dx^2 + b dx dy + c' dy^2; the odd moments vanish by symmetry and
//!    sum (r_e / r^3) dx^2 = sum (r_e / r^3) dy^2 = (1/2) sum r_e / r = r_e S / 2, so
//!    -(A q)_i = (c / n0) (a + c') r_e S / 2 = (c r_e S / (4 n0)) lap q. For p = x^2 + y^2,
//!    (A p)_i = -(c r_e S / (4 n0)) x 4.
//!  * HS divergence (numberDensityRate, eq. 16) of a linear velocity u = G r: u_ij = G r_ij, so
//!    Dn/Dt = -sum (r_e / r^3) r_ij^T G r_ij = -(r_e S / 2) tr G, while the continuum gives
//!    Dn/Dt = -n0 div u = -n0 tr G: the HS divergence -(1/n0) Dn/Dt is tr G times the factor
//!    F = r_e S / (2 n0) (F = 1.417 at r_e = 2.1 l0, 1.238 at 3.1 l0: it overestimates).
//!  * The MPS gradient of a quadratic is exact on the lattice interior (the quadratic part of
//!    q_j - q_i times r_ij is odd), so HS-divergence(MPS-gradient(q)) = F lap q, and HL with c = 2 is
//!    (2 r_e S / (4 n0)) lap q = F lap q: the same. With c = 2, HL on the lattice IS the composition of
//!    the two operators the projection uses (the source's divergence and the correction's gradient),
//!    which is what makes the pressure of HS + HL consistent with the velocity update.
#include <gtest/gtest.h>

#include <Teuchos_DefaultMpiComm.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "LatticeFixtures.hpp"
#include "trimps/operator/PoissonMatrix.hpp"
#include "trimps/operator/PoissonSource.hpp"
#include "trimps/operator/PressureGradient.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

constexpr double kEps = std::numeric_limits<double>::epsilon();

// sum_j r_e / r^3 and sum_j 1 / r over the complete lattice neighbourhood of the centre of a
// (2 reach + 1)^2 block, by brute force over particles placed at a l0, b l0.
struct LatticeSums {
  double higherOrder = 0.0, inverseDistance = 0.0;
  int neighbours = 0;
};

LatticeSums bruteForceLatticeSums(double l0, double re) {
  const int reach = static_cast<int>(std::ceil(re / l0));
  Cloud cloud;
  cloud.addBlock(2 * reach + 1, 2 * reach + 1, l0, -reach * l0, -reach * l0, kFluid);
  const int centre = cloud.nearest(0.0, 0.0);
  LatticeSums s;
  forEachNeighbourBruteForce(cloud, centre, re, [&](int, double, double, double r) {
    s.higherOrder += re / (r * r * r);
    s.inverseDistance += 1.0 / r;
    ++s.neighbours;
  });
  return s;
}

//! LatticeConstants::higherOrderSum = sum_j r_e / r_ij^3 over the lattice neighbourhood equals a
//! brute-force sum over a particle lattice, for r_e = 2.1, 2.5, 3.1 l0 and two spacings (it scales
//! as 1 / l0^2), and the hand value at r_e = 2.1 l0: shells 4 x l0, 4 x sqrt2 l0, 4 x 2 l0, so
//! 2.1 (4 + 4 / 2^1.5 + 4 / 8) / l0^2. Tolerance 1e-13 relative: positive terms summed in a
//! different order, each with a few eps of rounding.
TEST(HigherOrderLaplacian, LatticeSumMatchesBruteForce) {
  for (const double l0 : {0.004, 0.01}) {
    for (const double reOverL0 : {2.1, 2.5, 3.1}) {
      const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
      const LatticeSums s = bruteForceLatticeSums(l0, k.radius);
      EXPECT_NEAR(k.higherOrderSum, s.higherOrder, 1e-13 * s.higherOrder) << "l0 " << l0 << ", r_e " << reOverL0;
    }
    const double hand = 2.1 * (4.0 + 4.0 / std::pow(2.0, 1.5) + 4.0 / 8.0) / (l0 * l0);
    EXPECT_NEAR(computeLatticeConstants(2, l0, 2.1 * l0).higherOrderSum, hand, 1e-13 * hand);
  }
}

// A lattice block assembled on one rank (MPI_COMM_SELF, the trivial halo) with the HL scheme: the
// outer ring is the free surface (Dirichlet), which grounds the system; interior rows at least
// reach from the ring have a complete neighbourhood and no Dirichlet neighbour.
struct HlSystem {
  Cloud cloud;
  PoissonSystem system;
  std::vector<int> rowOf;  // particle -> local row (== local column on one rank), -1 for dummies
};

HlSystem assembleBlock(int side, double l0, const MpsParameters& parameters) {
  HlSystem h;
  h.cloud.addBlock(side, side, l0, -0.5 * (side - 1) * l0 + 0.3 * l0, -0.5 * (side - 1) * l0 - 0.2 * l0, kFluid);
  ParticleSet<2> particles = toParticles(h.cloud);
  std::vector<int> ring(h.cloud.size(), 0);
  for (int i = 0; i < h.cloud.size(); ++i) {
    const int a = i % side, b = i / side;
    ring[i] = a == 0 || b == 0 || a == side - 1 || b == side - 1;
  }
  Kokkos::deep_copy(particles.freeSurface, toView(ring));
  CellList<2> list;
  list.build(particles.position, parameters.largestRadius());
  auto self = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
  std::vector<long long> ids(h.cloud.size());
  for (int i = 0; i < h.cloud.size(); ++i) ids[i] = i;
  Halo halo(self, ids, {}, {});
  h.system = PoissonSystem(self);
  PoissonScheme scheme;
  scheme.laplacian = LaplacianModel::HigherOrder;
  h.system.assemble(list, particles, halo, ScalarView("source", h.cloud.size()), parameters, 1e-3, scheme);
  h.rowOf = toHost(h.system.unknownOfParticle());
  return h;
}

//! (A q) on the local rows, q given per particle, and the size sum |A_ij q_j| of each row's sum.
void applyRows(const HlSystem& h, const std::vector<double>& q, std::vector<double>& aq, std::vector<double>& size,
               std::vector<double>& diagonal) {
  const CrsMatrix& a = *h.system.matrix();
  const int rows = static_cast<int>(a.getRowMap()->getNodeNumElements());
  std::vector<int> particleOf(rows, -1);
  for (int i = 0; i < h.cloud.size(); ++i)
    if (h.rowOf[i] >= 0) particleOf[h.rowOf[i]] = i;
  const size_t maxEntries = a.getNodeMaxNumRowEntries();
  CrsMatrix::nonconst_local_inds_host_view_type indices("indices", maxEntries);
  CrsMatrix::nonconst_values_host_view_type values("values", maxEntries);
  aq.assign(h.cloud.size(), 0.0);
  size.assign(h.cloud.size(), 0.0);
  diagonal.assign(h.cloud.size(), 0.0);
  for (int row = 0; row < rows; ++row) {
    size_t count = 0;
    a.getLocalRowCopy(row, indices, values, count);
    const int i = particleOf[row];
    for (size_t k = 0; k < count; ++k) {
      const int j = particleOf[indices(k)];
      aq[i] += values(k) * q[j];
      size[i] += std::abs(values(k) * q[j]);
      if (j == i) diagonal[i] = values(k);
    }
  }
}

MpsParameters parametersFor(double l0, double reOverL0, double c) {
  MpsParameters p;
  p.spacing = l0;
  p.numberDensityKernel = computeLatticeConstants(2, l0, reOverL0 * l0);
  p.gradientKernel = p.numberDensityKernel;
  p.laplacianKernel = p.numberDensityKernel;
  p.higherOrderLaplacianCoefficient = c;
  return p;
}

//! HL rows on a regular lattice: every interior row (complete neighbourhood, no Dirichlet
//! neighbour) has the diagonal (c / n0) higherOrderSum, and applied to p = x^2 + y^2 (off-centre
//! block, so the gradient part must cancel) gives -(c r_e S / (4 n0)) x 4 (file comment), for
//! r_e = 2.1 and 3.1 l0 and c = 2 (the default) and 3 (the coefficient printed in the paper: the
//! parameter must be the one used). With c = 2 this is -4 F, F = r_e S / (2 n0) the HS overestimate
//! factor (checked as an identity of the numbers, and printed). Dirichlet rows of the ring have the
//! single diagonal entry (c / n0) higherOrderSum. Tolerance: the forward-error bound 4 (N + 4) eps
//! sum_j |A_ij p_j| for the row sums (they cancel: the result is ~5, the terms ~1e2), 1e-13
//! relative for the diagonals (positive sums). The standard Laplacian's coupling or a missing 1/n0
//! would be O(1) off.
TEST(HigherOrderLaplacian, AssembledRowsOfAQuadraticOnTheLattice) {
  const double l0 = 0.01;
  const int side = 17;
  for (const double reOverL0 : {2.1, 3.1}) {
    for (const double c : {2.0, 3.0}) {
      const MpsParameters parameters = parametersFor(l0, reOverL0, c);
      const LatticeConstants& k = parameters.laplacianKernel;
      const HlSystem h = assembleBlock(side, l0, parameters);
      const LatticeSums sums = bruteForceLatticeSums(l0, k.radius);
      const double S = sums.inverseDistance;
      const double expected = -(c * k.radius * S / (4.0 * k.numberDensity)) * 4.0;
      const double F = k.radius * S / (2.0 * k.numberDensity);
      if (c == 2.0) {
        EXPECT_NEAR(expected, -4.0 * F, 1e-14 * 4.0 * F);
        std::cout << "r_e = " << reOverL0 << " l0: HL(c = 2) of x^2 + y^2 on the lattice = " << -expected << " = 4 x "
                  << F << " (the HS divergence factor r_e S / (2 n0))\n";
      }
      std::vector<double> p(h.cloud.size());
      for (int i = 0; i < h.cloud.size(); ++i) p[i] = h.cloud.x[i] * h.cloud.x[i] + h.cloud.y[i] * h.cloud.y[i];
      std::vector<double> ap, size, diagonal;
      applyRows(h, p, ap, size, diagonal);
      const double latticeDiagonal = c / k.numberDensity * k.higherOrderSum;
      const int reach = static_cast<int>(std::ceil(reOverL0));
      int interior = 0, ring = 0;
      for (int i = 0; i < h.cloud.size(); ++i) {
        const int a = i % side, b = i / side;
        SCOPED_TRACE("r_e = " + std::to_string(reOverL0) + ", c = " + std::to_string(c) + ", particle (" +
                     std::to_string(a) + ", " + std::to_string(b) + ")");
        if (a == 0 || b == 0 || a == side - 1 || b == side - 1) {
          EXPECT_NEAR(diagonal[i], latticeDiagonal, 1e-13 * latticeDiagonal);
          EXPECT_EQ(ap[i], diagonal[i] * p[i]);  // the diagonal is the row's only entry
          ++ring;
          continue;
        }
        if (a < reach || b < reach || a >= side - reach || b >= side - reach) continue;
        EXPECT_NEAR(diagonal[i], latticeDiagonal, 1e-13 * latticeDiagonal);
        EXPECT_NEAR(ap[i], expected, 4.0 * (sums.neighbours + 5) * kEps * size[i]);
        ++interior;
      }
      EXPECT_EQ(ring, 4 * (side - 1));
      EXPECT_EQ(interior, (side - 2 * reach) * (side - 2 * reach));
    }
  }
}

//! The HS divergence of a linear velocity u = G r (G with shear, rotation and unequal diagonal)
//! on the lattice interior: numberDensityRate = -n0 F tr G with F = r_e S / (2 n0) (file comment),
//! for r_e = 2.1 and 3.1 l0. Tolerance: forward-error bound 4 (N + 4) eps sum_j |term_j| (the
//! traceless part of G cancels between neighbours, so the sum is smaller than its terms), times
//! 1 + max|r| / l0 for the rounding of u_j - u_i (u ~ |G| |r|, u_ij ~ |G| l0).
TEST(HigherOrderLaplacian, HsDivergenceOverestimatesALinearVelocityByTheLatticeFactor) {
  const double l0 = 0.01;
  const int side = 13;
  const double gxx = -1.3, gxy = 0.7, gyx = -2.1, gyy = 0.4;  // tr G = -0.9
  for (const double reOverL0 : {2.1, 3.1}) {
    const LatticeConstants k = computeLatticeConstants(2, l0, reOverL0 * l0);
    Cloud cloud;
    cloud.addBlock(side, side, l0, -0.02, 0.03, kFluid);
    for (int i = 0; i < cloud.size(); ++i) {
      cloud.u[i] = gxx * cloud.x[i] + gxy * cloud.y[i];
      cloud.v[i] = gyx * cloud.x[i] + gyy * cloud.y[i];
    }
    ParticleSet<2> particles = toParticles(cloud);
    CellList<2> list;
    list.build(particles.position, k.radius);
    ScalarView rate("rate", cloud.size());
    numberDensityRate(list, k, particles.velocity, particles.kind, rate);
    const std::vector<double> r = toHost(rate);
    const LatticeSums sums = bruteForceLatticeSums(l0, k.radius);
    const double F = k.radius * sums.inverseDistance / (2.0 * k.numberDensity);
    const double expected = -k.numberDensity * F * (gxx + gyy);
    double farthest = 0.0;
    for (int i = 0; i < cloud.size(); ++i) farthest = std::max(farthest, std::hypot(cloud.x[i], cloud.y[i]));
    const int reach = static_cast<int>(std::ceil(reOverL0));
    for (int b = reach; b < side - reach; ++b) {
      for (int a = reach; a < side - reach; ++a) {
        const int i = b * side + a;
        double size = 0.0;
        forEachNeighbourBruteForce(cloud, i, k.radius, [&](int j, double dx, double dy, double rij) {
          size += k.radius / (rij * rij * rij) *
                  (std::abs(dx * (cloud.u[j] - cloud.u[i])) + std::abs(dy * (cloud.v[j] - cloud.v[i])));
        });
        ASSERT_NEAR(r[i], expected, 4.0 * (sums.neighbours + 4) * kEps * size * (1.0 + farthest / l0))
            << "r_e = " << reOverL0 << ", (" << a << ", " << b << ")";
      }
    }
  }
}

//! The composition, numerically: p = quadratic (with a cross term and linear part), u = the MPS
//! gradient of p (Difference form: on a lattice the MPS gradient with p_hat = p_i), then the HS
//! divergence -(1/n0) numberDensityRate(u). On every particle 2 reach from the edge (so that all
//! the u_j it reads are exact gradients) it equals the HL (c = 2) Laplacian -(A p)_i of the assembled
//! matrix, for r_e = 2.1 and 3.1 l0; and both differ from the true Laplacian 2 (a + c') by the
//! factor F (> 1.2 at both radii, so this is not the trivial identity of two exact operators).
//! Tolerance 1e-11 relative to the result: the HL row sum cancels terms ~300 times larger than its
//! result (bound ~30 x 4 x 300 eps ~ 1e-11 at worst), the gradient and the rate each lose a factor
//! ~10 to cancellation (~1e-13); measured largest relative difference 5.7e-13, printed.
TEST(HigherOrderLaplacian, EqualsHsDivergenceOfMpsGradientOnTheLattice) {
  const double l0 = 0.01;
  const int side = 21;
  const double qa = 1.5, qb = -0.8, qc = 0.6, qd = 3.0, qe = -2.0;
  const double trueLaplacian = 2.0 * (qa + qc);
  for (const double reOverL0 : {2.1, 3.1}) {
    const MpsParameters parameters = parametersFor(l0, reOverL0, 2.0);
    const LatticeConstants& k = parameters.laplacianKernel;
    const HlSystem h = assembleBlock(side, l0, parameters);
    const Cloud& cloud = h.cloud;
    std::vector<double> p(cloud.size());
    for (int i = 0; i < cloud.size(); ++i) {
      const double x = cloud.x[i], y = cloud.y[i];
      p[i] = qa * x * x + qb * x * y + qc * y * y + qd * x + qe * y;
    }
    ParticleSet<2> particles = toParticles(cloud);
    CellList<2> list;
    list.build(particles.position, k.radius);
    VectorView<2> gradient("gradient", cloud.size());
    pressureGradientDifference(list, k, toView(p), particles.kind, gradient);
    ScalarView rate("rate", cloud.size());
    numberDensityRate(list, k, gradient, particles.kind, rate);
    const std::vector<double> r = toHost(rate);
    std::vector<double> ap, size, diagonal;
    applyRows(h, p, ap, size, diagonal);
    const double F = k.radius * bruteForceLatticeSums(l0, k.radius).inverseDistance / (2.0 * k.numberDensity);
    EXPECT_GT(F, 1.2);
    const int reach = static_cast<int>(std::ceil(reOverL0));
    int checked = 0;
    double worst = 0.0;
    for (int b = 2 * reach; b < side - 2 * reach; ++b) {
      for (int a = 2 * reach; a < side - 2 * reach; ++a) {
        const int i = b * side + a;
        const double divergence = -r[i] / k.numberDensity;
        const double hl = -ap[i];
        EXPECT_NEAR(divergence, hl, 1e-11 * std::abs(hl)) << "r_e = " << reOverL0 << ", (" << a << ", " << b << ")";
        EXPECT_NEAR(hl, F * trueLaplacian, 1e-11 * std::abs(hl)) << "r_e = " << reOverL0;
        worst = std::max(
            {worst, std::abs(divergence - hl) / std::abs(hl), std::abs(hl - F * trueLaplacian) / std::abs(hl)});
        ++checked;
      }
    }
    std::cout << "r_e = " << reOverL0 << " l0: HS div of MPS grad vs HL(c = 2): largest relative difference " << worst
              << ", HL / true Laplacian = " << F << "\n";
    EXPECT_EQ(checked, (side - 4 * reach) * (side - 4 * reach));
  }
}

}  // namespace
