//! \file PressureSolverTest.cpp
//! PressureSolver (Belos CG + MueLu) on the assembled tank system: convergence to the Belos
//! tolerance, the reported true residual, agreement with a dense direct solve and with a solve on
//! a single rank (MPI_COMM_SELF) whatever the number of ranks, and parameter validation. On 2 and
//! 3 ranks the tank is distributed by DistributedParticles<2> (TankScene.hpp); solutions are gathered
//! by particle global id and compared with the replicated dense reference.
//!
//! The tank has 157 unknowns, fewer than the default "coarse: max size", so with the default
//! MueLu list the hierarchy would have a single level and the "preconditioner" would be the coarse
//! direct solve itself (CG converging in one iteration, which tests nothing about the tolerance).
//! The accuracy tests therefore use the defaults with "coarse: max size" = 30: a real multigrid
//! hierarchy (default smoother, coarse level repartitioned onto one rank as the defaults intend),
//! CG needing several iterations. The defaults themselves are exercised on the small system by
//! DefaultParametersSolveSmallSystems (see the known problem noted there) and on a larger one by
//! PressureSignTest.cpp.
#include <gtest/gtest.h>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_DefaultMpiComm.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>

#include "DenseReference.hpp"
#include "TankScene.hpp"
#include "trimps/operator/PoissonMatrix.hpp"
#include "trimps/solver/PressureSolver.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

Teuchos::RCP<const Comm> worldComm() { return Teuchos::DefaultComm<int>::getComm(); }
Teuchos::RCP<const Comm> selfComm() { return Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF)); }

struct Solved {
  SolveReport report;
  std::vector<double> pressure;   // per particle (global id), gathered from the owners, on every rank
  long long ghostMismatches = 0;  // ghosts (all ranks) whose scattered pressure differs from the owner's
};

// The default MueLu list with a small coarse size, so that the tank gets a multilevel hierarchy.
Teuchos::ParameterList multilevelMueLuParameters() {
  Teuchos::ParameterList muelu = defaultMueLuParameters();
  muelu.set("coarse: max size", 30);
  return muelu;
}

//! Collective over comm: the scattered local pressures of l (owned and ghost) gathered by global id,
//! and the count of ghost values that differ (bit for bit) from their owner's.
Solved gatherSolution(const Comm& comm, const LocalScene& l, const ScalarView& pressure, int globalCount) {
  Solved s;
  const std::vector<double> local = toHost(pressure);
  s.pressure = gatherOwned(comm, l, local, globalCount);
  long long mismatches = 0;
  for (int i = l.numOwned; i < l.particles.size(); ++i) mismatches += local[i] != s.pressure[l.ids[i]];
  s.ghostMismatches = globalSum(comm, mismatches);
  return s;
}

//! Assembles and solves the scene: distributed over comm by DistributedParticles<2>, or, with
//! distributed = false (comm must then have one rank), as it is with the trivial halo.
Solved solveTank(const TankScene& scene, const Teuchos::RCP<const Comm>& comm, double tolerance,
                 const Teuchos::ParameterList& muelu = multilevelMueLuParameters(), bool distributed = true) {
  const LocalScene l = distributed ? distributeScene(scene, comm) : undistributedScene(scene, comm);
  PoissonSystem system(comm);
  system.assemble(l.list, l.particles, l.halo(), l.source, scene.parameters, scene.dt);
  Teuchos::ParameterList belos = defaultBelosParameters();
  belos.set("Convergence Tolerance", tolerance);
  PressureSolver solver(belos, muelu);
  system.solution()->putScalar(0.0);
  const SolveReport report =
      solver.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates());
  ScalarView pressure("pressure", l.particles.size());
  Kokkos::deep_copy(pressure, -1.0);
  system.scatterSolution(pressure);
  Solved s = gatherSolution(*comm, l, pressure, scene.cloud.size());
  s.report = report;
  return s;
}

std::vector<double> unknownsOf(const DenseSystem& d, const std::vector<double>& perParticle) {
  std::vector<double> x(d.n);
  for (int u = 0; u < d.n; ++u) x[u] = perParticle[d.particleOfUnknown[u]];
  return x;
}

double relativeResidual(const DenseSystem& d, const std::vector<double>& x) {
  std::vector<double> r = multiply(d, x);
  for (int i = 0; i < d.n; ++i) r[i] = d.rhs[i] - r[i];
  return norm2(r) / norm2(d.rhs);
}

//! CG converges; the reported relative residual is the true one: it is at most the tolerance
//! (Belos stops on its recurrence residual at tol, and with right preconditioning that is the
//! unpreconditioned residual, which drifts from the true one only by round-off, ~eps kappa ||A||
//! ||x|| / ||b||, measured < 1e-3 tol here), and it matches the residual recomputed in the test
//! from the scattered pressures and the independent dense system to 1e-2 tol (same drift argument:
//! two evaluations of b - A x that differ only in summation order).
TEST(PressureSolver, SolvesToTheBelosToleranceWithTheReportedTrueResidual) {
  const TankScene scene = makeTankScene();
  const DenseSystem dense = referenceSystem(scene.cloud, scene.freeSurface, scene.source, scene.parameters, scene.dt);
  for (const double tolerance : {1e-8, 1e-10}) {
    const Solved s = solveTank(scene, worldComm(), tolerance);
    EXPECT_TRUE(s.report.converged) << tolerance;
    EXPECT_GT(s.report.iterations, 0);
    EXPECT_LE(s.report.relativeResidual, tolerance);
    const double mine = relativeResidual(dense, unknownsOf(dense, s.pressure));
    EXPECT_NEAR(mine, s.report.relativeResidual, 1e-2 * tolerance) << tolerance;
    EXPECT_GE(s.report.setupSeconds, 0.0);
    EXPECT_GE(s.report.solveSeconds, 0.0);
    EXPECT_TRUE(s.report.breakdown.empty()) << s.report.breakdown;
    EXPECT_EQ(s.ghostMismatches, 0);
    if (worldComm()->getRank() == 0)
      std::cout << "tolerance " << tolerance << ": " << s.report.iterations << " iterations, reported residual "
                << s.report.relativeResidual << ", recomputed " << mine << "\n";
  }
}

//! The solution equals the dense direct (Cholesky) solution of the independently built system,
//! within the bound that the solver tolerance implies: ||x - x*|| <= ||A^{-1}|| ||b - A x||, with
//! ||A^{-1}|| estimated by power iteration (taken x 2 against its underestimate) and the residual
//! recomputed here; plus 1e-12 ||x*|| for the round-off of the dense solve itself. This holds on
//! 1, 2 and 3 ranks, so the answer does not depend on the rank count beyond the tolerance.
//! Dirichlet particles (surface, droplet) and dummies are exactly 0.
TEST(PressureSolver, AgreesWithDenseDirectSolveOnAnyRankCount) {
  const TankScene scene = makeTankScene();
  const DenseSystem dense = referenceSystem(scene.cloud, scene.freeSurface, scene.source, scene.parameters, scene.dt);
  std::vector<double> factor = dense.matrix;
  ASSERT_TRUE(cholesky(factor, dense.n));
  const std::vector<double> exact = choleskySolve(factor, dense.n, dense.rhs);
  const double inverse = inverseNorm(factor, dense.n);

  const Solved s = solveTank(scene, worldComm(), 1e-10);
  ASSERT_TRUE(s.report.converged);
  const std::vector<double> x = unknownsOf(dense, s.pressure);
  std::vector<double> residual = multiply(dense, x), error(dense.n);
  for (int i = 0; i < dense.n; ++i) {
    residual[i] = dense.rhs[i] - residual[i];
    error[i] = x[i] - exact[i];
  }
  const double bound = 2.0 * inverse * norm2(residual) + 1e-12 * norm2(exact);
  if (worldComm()->getRank() == 0)
    std::cout << "||x - x_dense|| = " << norm2(error) << ", bound " << bound << ", ||x_dense|| = " << norm2(exact)
              << ", ||A^-1|| ~ " << inverse << ", ranks " << worldComm()->getSize() << "\n";
  EXPECT_LE(norm2(error), bound);
  EXPECT_LT(norm2(error), 1e-6 * norm2(exact));  // and it is a meaningful agreement
  for (int i = 0; i < scene.cloud.size(); ++i)
    if (!carriesPressure(scene.cloud.kind[i]) || dense.dirichlet[i]) {
      EXPECT_EQ(s.pressure[i], 0.0) << i;
    }
  for (int i : scene.droplet) EXPECT_EQ(s.pressure[i], 0.0);
}

//! The same system solved on MPI_COMM_SELF (one rank, each rank on its own, the scene undistributed
//! with the trivial halo) and distributed on all ranks agrees to the bound both tolerances imply,
//! (||r_world|| + ||r_self||) ||A^{-1}|| x 2 (see above); and every ghost copy holds its owner's
//! scattered pressure bit for bit (the ghost values come through the column importer).
TEST(PressureSolver, DistributedSolveMatchesSingleRankSolve) {
  const TankScene scene = makeTankScene();
  const DenseSystem dense = referenceSystem(scene.cloud, scene.freeSurface, scene.source, scene.parameters, scene.dt);
  std::vector<double> factor = dense.matrix;
  ASSERT_TRUE(cholesky(factor, dense.n));
  const double inverse = inverseNorm(factor, dense.n);
  const Solved world = solveTank(scene, worldComm(), 1e-10);
  const Solved self = solveTank(scene, selfComm(), 1e-12, multilevelMueLuParameters(), false);
  ASSERT_TRUE(world.report.converged);
  ASSERT_TRUE(self.report.converged);
  EXPECT_GT(world.report.iterations, 1);  // a real multigrid-preconditioned CG, not a direct solve
  const std::vector<double> xw = unknownsOf(dense, world.pressure), xs = unknownsOf(dense, self.pressure);
  std::vector<double> difference(dense.n);
  for (int i = 0; i < dense.n; ++i) difference[i] = xw[i] - xs[i];
  const double bound =
      2.0 * inverse * norm2(dense.rhs) * (world.report.relativeResidual + self.report.relativeResidual) +
      1e-13 * norm2(xs);
  EXPECT_LE(norm2(difference), bound);

  EXPECT_EQ(world.ghostMismatches, 0);
  if (worldComm()->getSize() > 1) {  // the ghosts exist and carry solved values
    const LocalScene l = distributeScene(scene, worldComm());
    EXPECT_GT(globalSum(*worldComm(), static_cast<long long>(l.particles.numGhosts())), 0);
  }
}

//! The default parameters on the small tank (157 unknowns <= the default "coarse: max size", so the
//! default hierarchy would be a single level, the coarse level, solved by KLU2). On one rank this
//! is a direct solve: CG converges at once, to round-off (1e-12 relative residual: eps times a
//! condition number of ~1e3). On several ranks it must still converge to the default tolerance
//! 1e-8 with a residual the test recomputes from the dense system.
//!
//! Regression test for a problem found while writing these tests: on 2 and 3 ranks CG did not
//! converge (500 iterations, relative residual 0.2156). Root cause, measured: Amesos2 KLU2 on a
//! matrix distributed over several ranks returns a wrong solution in this Trilinos build (the
//! assembled PPE: max error 1.44 against |x| ~ 2; a 100 x 100 tridiagonal matrix built with
//! insertGlobalValues: relative residual 0.50 on 2 and 3 ranks, 3e-16 on 1), and the defaults'
//! guard, repartitioning the coarse level onto one rank from "repartition: start level" 1, never
//! applied when the fine level was itself the coarse level. PressureSolver::solve now lowers
//! "coarse: max size" on several ranks for such small systems; this test fails if that goes.
//!
//! It also guards the numbering of the rows: with gaps in the global row indices (as the particle
//! global ids of the fluid and wall particles have), MueLu's Amesos2Smoother sets KLU2's
//! "IsContiguous" = false, and that path of Amesos2 KLU2 returns a wrong solution in this Trilinos
//! build (measured: 100 x 100 tridiagonal matrix on one rank, relative residual 0.50 with
//! IsContiguous = false, 3e-16 without; the tank numbered by particle id on one rank: 500
//! iterations, relative residual 0.2156). PoissonSystem numbers its rows contiguously for this.
TEST(PressureSolver, DefaultParametersSolveSmallSystems) {
  const TankScene scene = makeTankScene();
  const DenseSystem dense = referenceSystem(scene.cloud, scene.freeSurface, scene.source, scene.parameters, scene.dt);
  const Teuchos::ParameterList defaults = defaultMueLuParameters();
  ASSERT_LE(dense.n, defaults.get<int>("coarse: max size"))
      << "the default coarse size no longer makes the tank a one-level problem: enlarge the check";
  const Solved s =
      solveTank(scene, worldComm(), defaultBelosParameters().get<double>("Convergence Tolerance"), defaults);
  EXPECT_TRUE(s.report.converged) << s.report.iterations << " iterations, relative residual "
                                  << s.report.relativeResidual;
  EXPECT_LE(s.report.relativeResidual, 1e-8);
  EXPECT_LE(relativeResidual(dense, unknownsOf(dense, s.pressure)), 1e-8);
  if (worldComm()->getSize() == 1) {
    EXPECT_LE(s.report.iterations, 2);
    EXPECT_LE(s.report.relativeResidual, 1e-12);
  }
}

//! A zero right-hand side is solved without iterating: x = 0, converged, residual 0 (CG scaled by
//! ||b|| would otherwise divide by zero).
TEST(PressureSolver, ZeroRightHandSideGivesZero) {
  TankScene scene = makeTankScene();
  std::fill(scene.source.begin(), scene.source.end(), 0.0);
  const LocalScene l = distributeScene(scene, worldComm());
  PoissonSystem system(worldComm());
  system.assemble(l.list, l.particles, l.halo(), l.source, scene.parameters, scene.dt);
  system.solution()->putScalar(3.0);
  PressureSolver solver(defaultBelosParameters(), multilevelMueLuParameters());
  const SolveReport r = solver.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates());
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.relativeResidual, 0.0);
  EXPECT_EQ(system.solution()->normInf(), 0.0);
}

//! The documented defaults: CG to 1e-8 scaled by ||b||; tolerance() reads back what was set.
TEST(PressureSolver, DefaultsAndTolerance) {
  const Teuchos::ParameterList belos = defaultBelosParameters();
  EXPECT_EQ(belos.get<double>("Convergence Tolerance"), 1e-8);
  EXPECT_EQ(belos.get<std::string>("Implicit Residual Scaling"), "Norm of RHS");
  EXPECT_EQ(PressureSolver(belos, defaultMueLuParameters()).tolerance(), 1e-8);
  Teuchos::ParameterList tight = belos;
  tight.set("Convergence Tolerance", 1e-11);
  EXPECT_EQ(PressureSolver(tight, defaultMueLuParameters()).tolerance(), 1e-11);
}

// The exception validateSolverParameters throws for (belos, muelu), or a note that it threw none.
struct Rejection {
  bool thrown = false;
  std::string message, list, key;
};

Rejection rejectionOf(const Teuchos::ParameterList& belos, const Teuchos::ParameterList& muelu) {
  Rejection r;
  try {
    validateSolverParameters(belos, muelu);
  } catch (const SolverParameterError& e) {
    r = {true, e.what(), e.list(), e.key()};
  }
  return r;
}

//! validateSolverParameters accepts the defaults and MueLu sublists, and rejects an unknown Belos
//! key and an unknown MueLu key with a SolverParameterError (a std::invalid_argument) that says
//! which list and key, and whose message (what(), all a caller catching std::invalid_argument
//! sees) names the offending key; the PressureSolver constructor validates too.
TEST(PressureSolver, ValidationNamesUnknownKeys) {
  const Teuchos::ParameterList belos = defaultBelosParameters(), muelu = defaultMueLuParameters();
  EXPECT_NO_THROW(validateSolverParameters(belos, muelu));
  Teuchos::ParameterList withSublist = muelu;
  withSublist.sublist("smoother: params").set("relaxation: sweeps", 2);
  withSublist.sublist("level 1").set("smoother: type", "RELAXATION");
  EXPECT_NO_THROW(validateSolverParameters(belos, withSublist));

  Teuchos::ParameterList badBelos = belos;
  badBelos.set("Convergence Tolerence", 1e-6);  // sic
  const Rejection b = rejectionOf(badBelos, muelu);
  ASSERT_TRUE(b.thrown);
  EXPECT_EQ(b.list, "Belos");
  EXPECT_EQ(b.key, "Convergence Tolerence");
  EXPECT_NE(b.message.find("Convergence Tolerence"), std::string::npos) << "message: " << b.message;

  Teuchos::ParameterList badMueLu = muelu;
  badMueLu.set("smoother: tpye", "CHEBYSHEV");  // sic
  const Rejection m = rejectionOf(belos, badMueLu);
  ASSERT_TRUE(m.thrown);
  EXPECT_EQ(m.list, "MueLu");
  EXPECT_EQ(m.key, "smoother: tpye");
  EXPECT_NE(m.message.find("smoother: tpye"), std::string::npos) << "message: " << m.message;

  EXPECT_THROW(PressureSolver(badBelos, muelu), std::invalid_argument);
  EXPECT_THROW(PressureSolver(belos, badMueLu), std::invalid_argument);
}

//! Types: a value of the wrong type for a known key is rejected naming the key (a string where
//! Belos expects a real); an integer where a real is expected is accepted and
//! normalizeSolverParameters turns it into that real (YAML reads "1" as an integer).
TEST(PressureSolver, ValidationChecksTypesAndNormalizesIntegers) {
  Teuchos::ParameterList belos = defaultBelosParameters(), muelu = defaultMueLuParameters();
  Teuchos::ParameterList wrongType = belos;
  wrongType.set("Convergence Tolerance", std::string("tight"));
  const Rejection r = rejectionOf(wrongType, muelu);
  ASSERT_TRUE(r.thrown);
  EXPECT_EQ(r.key, "Convergence Tolerance");

  belos.set("Convergence Tolerance", 1);  // an int
  EXPECT_NO_THROW(validateSolverParameters(belos, muelu));
  normalizeSolverParameters(belos, muelu);
  EXPECT_TRUE(belos.isType<double>("Convergence Tolerance"));
  EXPECT_EQ(belos.get<double>("Convergence Tolerance"), 1.0);
}

// ||x - x*|| against the dense direct solution x* of d, and the bound the residual of x implies
// (see AgreesWithDenseDirectSolveOnAnyRankCount).
struct ErrorAndBound {
  double error = 0.0, bound = 0.0, exact = 0.0;
};
ErrorAndBound errorAgainstDense(const DenseSystem& d, const std::vector<double>& perParticle) {
  std::vector<double> factor = d.matrix;
  ErrorAndBound e;
  if (!cholesky(factor, d.n)) {
    e.error = INFINITY;
    return e;
  }
  const std::vector<double> exact = choleskySolve(factor, d.n, d.rhs);
  const std::vector<double> x = unknownsOf(d, perParticle);
  std::vector<double> residual = multiply(d, x), error(d.n);
  for (int i = 0; i < d.n; ++i) {
    residual[i] = d.rhs[i] - residual[i];
    error[i] = x[i] - exact[i];
  }
  e.error = norm2(error);
  e.exact = norm2(exact);
  e.bound = 2.0 * inverseNorm(factor, d.n) * norm2(residual) + 1e-12 * e.exact;
  return e;
}

//! The owned particles of l take their positions from cloud (by global id); ghosts are left as they are.
void moveOwnedParticles(LocalScene& l, const Cloud& cloud) {
  auto position = Kokkos::create_mirror_view(l.particles.position);
  Kokkos::deep_copy(position, l.particles.position);
  for (int i = 0; i < l.numOwned; ++i) {
    position(i, 0) = cloud.x[l.ids[i]];
    position(i, 1) = cloud.y[l.ids[i]];
  }
  Kokkos::deep_copy(l.particles.position, position);
}

//! One PressureSolver reused for a second, different system (the time-stepping pattern: same
//! PoissonSystem, owned particles moved, ghosts refreshed through the halo, particles
//! redistributed, matrix re-assembled, hierarchy set up again through the persistent objects)
//! solves the second system as accurately as a fresh one: within the same residual-based bound as
//! AgreesWithDenseDirectSolveOnAnyRankCount, against the dense direct solution of the moved
//! configuration. The two matrices differ by far more than the solver tolerance (checked), so a
//! stale preconditioner or operator would show.
TEST(PressureSolver, ReusedSolverSolvesAChangedSystem) {
  TankScene scene = makeTankScene();
  LocalScene l = distributeScene(scene, worldComm());
  PoissonSystem system(worldComm());
  Teuchos::ParameterList belos = defaultBelosParameters();
  belos.set("Convergence Tolerance", 1e-10);
  PressureSolver solver(belos, multilevelMueLuParameters());
  system.assemble(l.list, l.particles, l.halo(), l.source, scene.parameters, scene.dt);
  system.solution()->putScalar(0.0);
  const SolveReport first =
      solver.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates());
  ASSERT_TRUE(first.converged);
  const DenseSystem before = referenceSystem(scene.cloud, scene.freeSurface, scene.source, scene.parameters, scene.dt);

  // move the fluid particles (5% of l0, fixed seed, the same on every rank) and change the source
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> d(-0.05 * scene.parameters.spacing, 0.05 * scene.parameters.spacing);
  std::uniform_real_distribution<double> s(-2.0e4, 2.0e4);
  for (int i = 0; i < scene.cloud.size(); ++i) {
    if (scene.cloud.kind[i] == kFluid) {
      scene.cloud.x[i] += d(rng);
      scene.cloud.y[i] += d(rng);
    }
    if (carriesPressure(scene.cloud.kind[i])) scene.source[i] = s(rng);
  }
  {  // the owners move their particles; the ghosts follow through the halo
    moveOwnedParticles(l, scene.cloud);
    l.halo().refresh(l.particles.position);
    const auto moved = toHost(l.particles.position);
    for (int i = 0; i < l.particles.size(); ++i) {
      EXPECT_EQ(moved[i].x, scene.cloud.x[l.ids[i]]) << l.ids[i];
      EXPECT_EQ(moved[i].y, scene.cloud.y[l.ids[i]]) << l.ids[i];
    }
  }
  const RedistributionReport redistribution = l.distributed->redistribute();
  l.particles = l.distributed->particles();
  setUpLocal(l, scene.parameters, scene.freeSurface, scene.source);
  system.assemble(l.list, l.particles, l.halo(), l.source, scene.parameters, scene.dt);
  system.setInitialGuess(ScalarView("zero", l.particles.size()));
  const SolveReport second =
      solver.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates());
  ASSERT_TRUE(second.converged);
  EXPECT_LE(second.relativeResidual, 1e-10);
  if (worldComm()->getRank() == 0)
    std::cout << "redistribution: " << redistribution.migrated << " migrated, " << redistribution.ghosts << " ghosts; "
              << first.iterations << " then " << second.iterations << " iterations\n";

  const DenseSystem after = referenceSystem(scene.cloud, scene.freeSurface, scene.source, scene.parameters, scene.dt);
  double change = 0.0, size = 0.0;
  for (size_t k = 0; k < after.matrix.size(); ++k) {
    change = std::max(change, std::abs(after.matrix[k] - before.matrix[k]));
    size = std::max(size, std::abs(before.matrix[k]));
  }
  EXPECT_GT(change, 1e-3 * size);

  ScalarView pressure("pressure", l.particles.size());
  system.scatterSolution(pressure);
  const Solved solved = gatherSolution(*worldComm(), l, pressure, scene.cloud.size());
  EXPECT_EQ(solved.ghostMismatches, 0);
  const ErrorAndBound e = errorAgainstDense(after, solved.pressure);
  EXPECT_LE(e.error, e.bound);
  EXPECT_LT(e.error, 1e-6 * e.exact);
}

//! The same PressureSolver and PoissonSystem, reused for a system with a different row map (a wider
//! tank, freshly distributed: different particles, different owners): the solver must notice
//! the new map (new Belos problem, new coordinates for the repartitioning) and solve the new system
//! as accurately as a fresh solver would (same bound as above). The multilevel parameters, so that
//! this checks the change of row map on any rank count (the one-level defaults on small systems are
//! DefaultParametersSolveSmallSystems's concern). Small, wide, small: the maps change twice.
TEST(PressureSolver, ReusedSolverSolvesASystemOnANewRowMap) {
  const TankScene small = makeTankScene();
  const TankScene wide = makeTankScene(0.0, 777u, 14, 8);
  Teuchos::ParameterList belos = defaultBelosParameters();
  belos.set("Convergence Tolerance", 1e-10);
  PressureSolver solver(belos, multilevelMueLuParameters());
  PoissonSystem system(worldComm());
  for (const TankScene* scene : {&small, &wide, &small}) {
    const LocalScene l = distributeScene(*scene, worldComm());
    system.assemble(l.list, l.particles, l.halo(), l.source, scene->parameters, scene->dt);
    system.solution()->putScalar(0.0);
    const SolveReport r =
        solver.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates());
    EXPECT_TRUE(r.converged) << scene->cloud.size() << " particles: " << r.iterations << " iterations, residual "
                             << r.relativeResidual;
    EXPECT_LE(r.relativeResidual, 1e-10);
    ScalarView pressure("pressure", l.particles.size());
    system.scatterSolution(pressure);
    const Solved solved = gatherSolution(*worldComm(), l, pressure, scene->cloud.size());
    EXPECT_EQ(solved.ghostMismatches, 0);
    const DenseSystem dense =
        referenceSystem(scene->cloud, scene->freeSurface, scene->source, scene->parameters, scene->dt);
    const ErrorAndBound e = errorAgainstDense(dense, solved.pressure);
    EXPECT_LE(e.error, e.bound) << scene->cloud.size() << " particles";
    EXPECT_LT(e.error, 1e-6 * e.exact) << scene->cloud.size() << " particles";
  }
}

std::vector<double> otherSource(const TankScene& scene, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> s(-2.0e4, 2.0e4);
  std::vector<double> source(scene.cloud.size(), 0.0);
  for (int i = 0; i < scene.cloud.size(); ++i)
    if (carriesPressure(scene.cloud.kind[i])) source[i] = s(rng);
  return source;
}

//! The next system after particles changed owner, solved with the hierarchy of the first (rebuild
//! interval 10): the fluid moved by 0.6 l0 in x and y (across the boxes' faces, so that on several
//! ranks particles migrate) and a new source. No set-up, the vectors moved to the hierarchy's rows
//! and back, and the solution as accurate as a fresh solve's (the residual-based bound of the tests
//! above, against the dense direct solution of the moved tank).
TEST(PressureSolver, ReusedHierarchySolvesAfterMigration) {
  TankScene scene = makeTankScene();
  Teuchos::ParameterList belos = defaultBelosParameters();
  belos.set("Convergence Tolerance", 1e-10);
  PreconditionerReuse reuse;
  reuse.rebuildInterval = 10;
  PressureSolver solver(belos, multilevelMueLuParameters(), reuse);
  PoissonSystem system(worldComm());

  LocalScene l = distributeScene(scene, worldComm());
  system.assemble(l.list, l.particles, l.halo(), l.source, scene.parameters, scene.dt);
  system.solution()->putScalar(0.0);
  const SolveReport built =
      solver.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates());
  ASSERT_TRUE(built.converged);
  EXPECT_TRUE(built.preconditionerBuilt);

  const double shift = 0.6 * scene.parameters.spacing;
  for (int i = 0; i < scene.cloud.size(); ++i)
    if (scene.cloud.kind[i] == kFluid) {
      scene.cloud.x[i] += shift;
      scene.cloud.y[i] += shift;
    }
  scene.source = otherSource(scene, 4242u);
  moveOwnedParticles(l, scene.cloud);
  const RedistributionReport redistribution = l.distributed->redistribute();
  if (worldComm()->getSize() > 1) EXPECT_GT(redistribution.migrated, 0) << "the move must change owners";
  l.particles = l.distributed->particles();
  setUpLocal(l, scene.parameters, scene.freeSurface, scene.source);
  system.assemble(l.list, l.particles, l.halo(), l.source, scene.parameters, scene.dt);
  system.solution()->putScalar(0.0);
  const SolveReport reused =
      solver.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates());
  EXPECT_FALSE(reused.preconditionerBuilt);
  EXPECT_EQ(reused.setups, 0);
  ASSERT_TRUE(reused.converged) << reused.iterations << " iterations, residual " << reused.relativeResidual;
  EXPECT_LE(reused.relativeResidual, 1e-10);
  if (worldComm()->getRank() == 0)
    std::cout << redistribution.migrated << " particles changed owner; " << built.iterations << " iterations built, "
              << reused.iterations << " reused\n";

  ScalarView pressure("pressure", l.particles.size());
  system.scatterSolution(pressure);
  const Solved solved = gatherSolution(*worldComm(), l, pressure, scene.cloud.size());
  EXPECT_EQ(solved.ghostMismatches, 0);
  const DenseSystem dense = referenceSystem(scene.cloud, scene.freeSurface, scene.source, scene.parameters, scene.dt);
  const ErrorAndBound e = errorAgainstDense(dense, solved.pressure);
  EXPECT_LE(e.error, e.bound);
  EXPECT_LT(e.error, 1e-6 * e.exact);
}

//! Memory: between solves the solver holds no matrix but the one its hierarchy was built for, and
//! the system lets go of last step's matrix when it assembles the next. Otherwise a step's peak
//! holds three fine matrices (the caller's new one, the last one, the hierarchy's) instead of two,
//! and a rebuild would hold two hierarchies. Counted by the matrices' reference counts: the test
//! keeps one reference to each.
TEST(PressureSolver, HoldsNoMatrixButTheOneItsHierarchyWasBuiltFor) {
  const TankScene scene = makeTankScene();
  const LocalScene l = distributeScene(scene, worldComm());
  PreconditionerReuse reuse;
  reuse.rebuildInterval = 2;  // built, reused, built
  PressureSolver solver(defaultBelosParameters(), multilevelMueLuParameters(), reuse);
  PoissonSystem system(worldComm());
  auto assembleAndSolve = [&] {
    system.assemble(l.list, l.particles, l.halo(), l.source, scene.parameters, scene.dt);
    const SolveReport r =
        solver.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates());
    EXPECT_TRUE(r.converged);
    return std::make_pair(Teuchos::RCP<const CrsMatrix>(system.matrix()), r.preconditionerBuilt);
  };
  const auto [first, firstBuilt] = assembleAndSolve();
  ASSERT_TRUE(firstBuilt);
  const auto [second, secondBuilt] = assembleAndSolve();
  ASSERT_FALSE(secondBuilt);
  EXPECT_GT(first.strong_count(), 1) << "the hierarchy applies the matrix it was built for";
  EXPECT_EQ(second.strong_count(), 2) << "held by the test and the system only, not by the solver";
  const auto [third, thirdBuilt] = assembleAndSolve();
  ASSERT_TRUE(thirdBuilt);
  EXPECT_EQ(first.strong_count(), 1) << "the old hierarchy is gone";
  EXPECT_EQ(second.strong_count(), 1) << "the system let go of the last step's matrix";
  EXPECT_GT(third.strong_count(), 2);
}

//! Reuse never turns a solvable system into a failure: with "Maximum Iterations" set to what a
//! fresh hierarchy needs for a much changed system (particles moved by up to 0.3 l0), the stale
//! hierarchy runs out of iterations, and the solver builds a new one and solves again from the same
//! starting guess: one set-up in the call, after the failed attempt; converged, and the iteration
//! count holds both attempts.
TEST(PressureSolver, FailedSolveWithAReusedHierarchyIsRedoneWithANewOne) {
  TankScene scene = makeTankScene();
  TankScene movedScene = scene;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> d(-0.3 * scene.parameters.spacing, 0.3 * scene.parameters.spacing);
  for (int i = 0; i < movedScene.cloud.size(); ++i)
    if (movedScene.cloud.kind[i] == kFluid) {
      movedScene.cloud.x[i] += d(rng);
      movedScene.cloud.y[i] += d(rng);
    }
  movedScene.particles = toParticles(movedScene.cloud);
  movedScene.list.build(movedScene.particles.position, movedScene.parameters.largestRadius());
  movedScene.source = otherSource(scene, 31u);

  // what a fresh hierarchy needs for the moved system
  Teuchos::ParameterList belos = defaultBelosParameters();
  belos.set("Convergence Tolerance", 1e-10);
  int freshIterations = 0;
  {
    PressureSolver fresh(belos, multilevelMueLuParameters());
    PoissonSystem system(worldComm());
    const LocalScene l = distributeScene(movedScene, worldComm());
    system.assemble(l.list, l.particles, l.halo(), l.source, movedScene.parameters, movedScene.dt);
    system.solution()->putScalar(0.0);
    const SolveReport r = fresh.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates());
    ASSERT_TRUE(r.converged);
    freshIterations = r.iterations;
  }
  belos.set("Maximum Iterations", freshIterations);
  PreconditionerReuse reuse;
  reuse.rebuildInterval = 10;
  PressureSolver solver(belos, multilevelMueLuParameters(), reuse);
  PoissonSystem system(worldComm());
  {
    const LocalScene l = distributeScene(scene, worldComm());
    system.assemble(l.list, l.particles, l.halo(), l.source, scene.parameters, scene.dt);
    system.solution()->putScalar(0.0);
    ASSERT_TRUE(
        solver.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates()).converged);
  }
  const LocalScene l = distributeScene(movedScene, worldComm());
  system.assemble(l.list, l.particles, l.halo(), l.source, movedScene.parameters, movedScene.dt);
  system.solution()->putScalar(0.0);
  const SolveReport r = solver.solve(system.matrix(), system.rightHandSide(), system.solution(), system.coordinates());
  if (worldComm()->getRank() == 0)
    std::cout << "fresh " << freshIterations << " iterations; reused then rebuilt: " << r.iterations << " in all, "
              << r.setups << " set-up(s)\n";
  EXPECT_EQ(r.setups, 1);
  EXPECT_TRUE(r.preconditionerBuilt);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.relativeResidual, 1e-10);
  EXPECT_GT(r.iterations, freshIterations);  // the stale attempt's iterations are counted
}

}  // namespace
