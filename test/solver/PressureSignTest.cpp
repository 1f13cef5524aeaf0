//! \file PressureSignTest.cpp
//! The sign of the whole PPE chain: a compressed block of fluid must get a positive pressure with
//! its maximum in the middle. Number density -> free surface (detectFreeSurface) -> source (HS or
//! MPS) -> PoissonSystem::assemble -> PressureSolver::solve with the default parameters, on the
//! block distributed over 1, 2 or 3 ranks by DistributedParticles.
//!
//! Why positive: the assembled matrix is -<lap> with Dirichlet rows, an M-matrix (positive
//! diagonal, non-positive off-diagonals, weakly diagonally dominant, strictly on rows next to the
//! surface, irreducible within the block), so A p = b >= 0 with b != 0 gives p > 0 at every
//! non-Dirichlet unknown (discrete maximum principle). Compression gives s < 0, i.e. b = -s > 0.
//! With the printed (wrong) sign of eq. (17) the pressure would be negative everywhere.
//!
//! The block is 47 x 47 = 2209 unknowns, more than the default "coarse: max size" (checked), so
//! the default MueLu list builds a real multigrid hierarchy whose coarse level is repartitioned
//! onto one rank, as the defaults intend on several ranks (a one-level-sized block would hit the
//! problem described in PressureSolverTest.cpp on 2 and 3 ranks).
#include <gtest/gtest.h>

#include <Teuchos_DefaultComm.hpp>

#include <cmath>

#include "TankScene.hpp"
#include "trimps/operator/PoissonMatrix.hpp"
#include "trimps/operator/PoissonSource.hpp"
#include "trimps/solver/PressureSolver.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

constexpr int kSide = 47;

struct BlockSolution {
  Cloud cloud;
  std::vector<double> pressure;
  std::vector<int> dirichlet;
  int centre;
  SolveReport report;
  long long ghostMismatches = 0;  // ghost pressures (all ranks) that differ from their owner's
};

// A side x side block of fluid particles at spacing a l0 (n0 from l0), moving with u, built on
// every rank, then distributed over all ranks and taken through the PPE chain as the time stepper
// does: number density and free surface of the owned particles, the flags refreshed on the ghosts,
// source, assembly, solve, scatter. The pressure and Dirichlet flags are gathered by global id.
BlockSolution solveBlock(SourceModel model, double a, double compressionRate) {
  const double l0 = 0.004, dt = 1e-3;
  const int side = kSide;
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  BlockSolution out;
  out.cloud.addBlock(side, side, a * l0, 0.0, 0.0, kFluid);
  out.centre = (side / 2) * side + side / 2;
  const double xc = out.cloud.x[out.centre], yc = out.cloud.y[out.centre];
  for (int i = 0; i < out.cloud.size(); ++i) {
    out.cloud.u[i] = -compressionRate * (out.cloud.x[i] - xc);
    out.cloud.v[i] = -compressionRate * (out.cloud.y[i] - yc);
  }
  const MpsParameters parameters = standardParameters(l0);
  DistributedParticles<2> distributed(toParticles(out.cloud), comm, distributionOptions(parameters));
  ParticleSet<2>& p = distributed.particles();
  const Halo& halo = distributed.halo();
  const std::pair<int, int> owned(0, p.numOwned);
  CellList<2> list;
  list.build(p.position, parameters.largestRadius(), p.numOwned, p.globalId);
  computeNumberDensity(list, parameters.numberDensityKernel.radius, p.numberDensity);
  detectFreeSurface(Kokkos::subview(p.numberDensity, owned), Kokkos::subview(p.kind, owned),
                    parameters.numberDensityKernel.numberDensity, parameters.freeSurfaceThreshold,
                    Kokkos::subview(p.freeSurface, owned));
  halo.refresh(p.freeSurface);
  ScalarView source("source", p.size()), work("work", p.size());
  poissonSource(model, parameters, dt, list, p.numberDensity, p.velocity, p.kind, work, source);
  PoissonSystem system(comm);
  system.assemble(list, p, halo, source, parameters, dt);
  EXPECT_GT(system.numUnknowns(), defaultMueLuParameters().get<int>("coarse: max size"));
  PressureSolver solver(defaultBelosParameters(), defaultMueLuParameters());
  out.report = solver.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates());
  system.scatterSolution(p.pressure);
  LocalScene l;  // only for the gathers by global id
  l.particles = p;
  l.ids = globalIdsOf(p);
  l.numOwned = p.numOwned;
  const std::vector<double> pressure = toHost(p.pressure);
  out.pressure = gatherOwned(*comm, l, pressure, out.cloud.size());
  out.dirichlet = gatherOwned(*comm, l, toHost(system.dirichlet()), out.cloud.size());
  long long mismatches = 0;
  for (int i = p.numOwned; i < p.size(); ++i) mismatches += pressure[i] != out.pressure[l.ids[i]];
  out.ghostMismatches = globalSum(*comm, mismatches);
  return out;
}

void expectPositiveWithCentralMaximum(const BlockSolution& s) {
  ASSERT_TRUE(s.report.converged);
  EXPECT_LE(s.report.relativeResidual, 1e-8);
  EXPECT_EQ(s.ghostMismatches, 0);
  int argmax = 0, interior = 0;
  for (int i = 0; i < s.cloud.size(); ++i) {
    if (s.pressure[i] > s.pressure[argmax]) argmax = i;
    if (s.dirichlet[i]) {
      EXPECT_EQ(s.pressure[i], 0.0) << i;
    } else {
      ++interior;
      EXPECT_GT(s.pressure[i], 0.0) << i;
    }
  }
  EXPECT_EQ(interior, (kSide - 2) * (kSide - 2));  // the outer ring is the free surface (NumberDensityTest)
  // The block and the data are symmetric about the centre particle; the maximum sits there
  // (within 0.1 l0: it is that particle, not a neighbour).
  EXPECT_LT(s.cloud.distance(argmax, s.centre), 0.1 * 0.004) << "maximum at particle " << argmax;
  // and the pressure falls monotonically along the centre row towards the surface: p of a
  // continuous -lap p = const problem is a dome; 1e-6 relative slack for the solver tolerance 1e-8.
  const int side = kSide, row = side / 2;
  for (int a = side / 2; a + 1 < side; ++a) {
    EXPECT_GT(s.pressure[row * side + a] * (1 + 1e-6), s.pressure[row * side + a + 1]) << a;
    EXPECT_GT(s.pressure[row * side + (side - 1 - a)] * (1 + 1e-6), s.pressure[row * side + (side - 2 - a)]) << a;
  }
}

//! CMPS-HS source (eq. 17 with the derived sign) of a uniformly compressing velocity field: the
//! solved pressure is positive inside and maximal at the centre.
TEST(PressureSign, UniformCompressionWithHigherOrderSourceGivesCentralMaximum) {
  expectPositiveWithCentralMaximum(solveBlock(SourceModel::HigherOrder, 1.0, 2.0));
}

//! MPS source (eq. 4) of a lattice compressed to 0.98 l0 (n* > n0 in the interior): positive
//! pressure, maximal at the centre.
TEST(PressureSign, CompressedLatticeWithMpsSourceGivesCentralMaximum) {
  expectPositiveWithCentralMaximum(solveBlock(SourceModel::MPS, 0.98, 0.0));
}

//! And the opposite motion: a uniformly expanding field gives a negative interior pressure (the
//! same maximum principle applied to -p), so the sign really follows the data.
TEST(PressureSign, UniformExpansionWithHigherOrderSourceGivesNegativePressure) {
  const BlockSolution s = solveBlock(SourceModel::HigherOrder, 1.0, -2.0);
  ASSERT_TRUE(s.report.converged);
  for (int i = 0; i < s.cloud.size(); ++i)
    if (!s.dirichlet[i]) {
      EXPECT_LT(s.pressure[i], 0.0) << i;
    }
}

}  // namespace
