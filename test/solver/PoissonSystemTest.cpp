//! \file PoissonSystemTest.cpp
//! PoissonSystem::assemble on a hand-built tank with a droplet (TankScene.hpp): the assembled
//! matrix against an independent dense construction, symmetry, positive definiteness, the
//! Dirichlet rows, the isolated-cluster rule, and the bookkeeping of unknowns. Run on 1, 2 and 3
//! ranks: the scene is built replicated, then distributed by DistributedParticles<2> (owned particles
//! plus ghosts), the rows are the owned unknowns (numbered contiguously rank by rank), and every
//! property is checked globally, by particle global id, against the reference built from the whole
//! replicated scene.
#include <gtest/gtest.h>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_DefaultMpiComm.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <set>

#include "DenseReference.hpp"
#include "TankScene.hpp"
#include "trimps/operator/PoissonMatrix.hpp"

namespace {

using namespace trimps;
using namespace trimps::testing;

Teuchos::RCP<const Comm> worldComm() { return Teuchos::DefaultComm<int>::getComm(); }
Teuchos::RCP<const Comm> selfComm() { return Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF)); }

struct Assembled {
  TankScene scene;
  LocalScene local;
  PoissonSystem system;
  AssemblyReport report;
  DenseSystem reference;
  UnknownParticles unknowns;  // particle of each local row and column
};

Assembled assembleScene(TankScene scene) {
  LocalScene local = distributeScene(scene, worldComm());
  PoissonSystem system(worldComm());
  const AssemblyReport report =
      system.assemble(local.list, local.particles, local.halo(), local.source, scene.parameters, scene.dt);
  DenseSystem reference = referenceSystem(scene.cloud, scene.freeSurface, scene.source, scene.parameters, scene.dt);
  UnknownParticles unknowns = unknownParticles(system, local);
  return {std::move(scene), std::move(local), std::move(system), report, std::move(reference), std::move(unknowns)};
}

Assembled assembleTank(double artificialCompressibility = 0.0) {
  return assembleScene(makeTankScene(artificialCompressibility));
}

std::vector<double> randomVector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<double> x(n);
  for (double& v : x) v = d(rng);
  return x;
}

//! Collective: the Dirichlet flags of the owned particles, by global id, on every rank; and a
//! count of the ghosts whose flag differs from their owner's (every rank must reach the owner's
//! verdict, or a row would refer to a column its owner fixed at 0 and A would lose its symmetry).
std::vector<int> gatherDirichlet(const Assembled& a, long long& ghostMismatches) {
  const std::vector<int> local = toHost(a.system.dirichlet());
  const std::vector<int> global = gatherOwned(*worldComm(), a.local, local, a.scene.cloud.size());
  long long mismatches = 0;
  for (int i = a.local.numOwned; i < a.local.particles.size(); ++i) mismatches += local[i] != global[a.local.ids[i]];
  ghostMismatches = globalSum(*worldComm(), mismatches);
  return global;
}

//! The set-up the other tests rely on: every particle of the scene is owned by exactly one rank;
//! ghosts are faithful copies (position, kind) with the free-surface flag of their owner (the test
//! set-up writes the opposite flag into every ghost before the halo refresh); every neighbour of an
//! owned particle within the largest radius is on the rank (brute force over the replicated cloud
//! against the distributed cell list, by global id); and the number density of the owned particles
//! computed on the distributed list equals the replicated one bit for bit (the cell list orders
//! neighbours by global id whatever the distribution), so the free surface would be the same.
TEST(PoissonSystem, DistributedSceneHoldsEveryParticleOnceWithItsNeighbours) {
  const TankScene scene = makeTankScene();
  const LocalScene l = distributeScene(scene, worldComm());
  const int n = scene.cloud.size();
  const std::vector<int> owners = ownerCount(*worldComm(), l, n);
  for (int g = 0; g < n; ++g) ASSERT_EQ(owners[g], 1) << "particle " << g;
  EXPECT_EQ(l.distributed->globalCount(), n);
  EXPECT_EQ(l.halo().numOwned(), l.numOwned);
  EXPECT_EQ(l.halo().numGhosts(), l.particles.numGhosts());
  if (worldComm()->getSize() > 1) {
    EXPECT_GT(globalSum(*worldComm(), static_cast<long long>(l.particles.numGhosts())), 0);
    EXPECT_LT(l.numOwned, n);
  } else {
    EXPECT_EQ(l.numOwned, n);
    EXPECT_EQ(l.particles.numGhosts(), 0);
  }

  const auto position = toHost(l.particles.position);
  const auto kind = toHost(l.particles.kind);
  const auto flags = toHost(l.particles.freeSurface);
  for (int i = 0; i < l.particles.size(); ++i) {
    const long long g = l.ids[i];
    EXPECT_EQ(position[i].x, scene.cloud.x[g]) << g;
    EXPECT_EQ(position[i].y, scene.cloud.y[g]) << g;
    EXPECT_EQ(kind[i], scene.cloud.kind[g]) << g;
    EXPECT_EQ(flags[i], scene.freeSurface[g]) << (i < l.numOwned ? "owned " : "ghost ") << g;
  }
  for (int i = 1; i < l.numOwned; ++i) EXPECT_LT(l.ids[i - 1], l.ids[i]);  // owned sorted by global id

  const double radius = scene.parameters.largestRadius();
  EXPECT_EQ(l.list.size(), l.numOwned);
  EXPECT_EQ(l.list.numBinned(), l.particles.size());
  for (int i = 0; i < l.numOwned; ++i) {
    std::set<long long> expected, found;
    forEachNeighbourBruteForce(scene.cloud, static_cast<int>(l.ids[i]), radius,
                               [&](int j, double, double, double) { expected.insert(j); });
    l.list.forEachNeighbor(i, radius, [&](int j, const auto&, double) { found.insert(l.ids[j]); });
    EXPECT_EQ(found, expected) << "neighbours of particle " << l.ids[i];
  }

  ScalarView local("n", l.particles.size()), replicated("n", n);
  computeNumberDensity(l.list, scene.parameters.numberDensityKernel.radius, local);
  computeNumberDensity(scene.list, scene.parameters.numberDensityKernel.radius, replicated);
  const std::vector<double> nl = toHost(local), nr = toHost(replicated);
  for (int i = 0; i < l.numOwned; ++i) EXPECT_EQ(nl[i], nr[l.ids[i]]) << l.ids[i];

  const std::vector<int> rank = ownerRank(*worldComm(), l, n);
  std::set<int> dropletRanks;
  for (int g : scene.droplet) dropletRanks.insert(rank[g]);
  if (worldComm()->getRank() == 0)
    std::cout << worldComm()->getSize() << " rank(s): the droplet is owned by " << dropletRanks.size() << " rank(s)\n";
}

//! Unknowns are the fluid and wall particles, dummies have none. Rows are the owned unknowns in
//! local (== global id) order, each particle's row on exactly one rank, its global index the
//! particle's id minus the dummies below it (PoissonMatrix.hpp: Amesos2's direct solves need
//! indices without gaps; a fixed index lets a preconditioner outlive migration); columns are the
//! owned unknowns, then the ghost unknowns, and a ghost's column has its owner's global row index;
//! unknownOfParticle() is the local row / column index. (Exact integer comparisons.)
TEST(PoissonSystem, NumbersFluidAndWallParticles) {
  const Assembled a = assembleTank();
  const int particles = a.scene.cloud.size();
  EXPECT_EQ(a.system.numUnknowns(), a.reference.n);
  EXPECT_EQ(static_cast<long long>(a.system.rowMap()->getGlobalNumElements()), a.reference.n);
  EXPECT_TRUE(a.system.rowMap()->isOneToOne());
  const auto rowMap = a.system.rowMap();
  const auto columnMap = a.system.matrix()->getColMap();
  const int numRows = static_cast<int>(rowMap->getNodeNumElements());
  const std::vector<int> unknownOf = toHost(a.system.unknownOfParticle());
  ASSERT_EQ(static_cast<int>(unknownOf.size()), a.local.particles.size());
  int nextRow = 0, nextColumn = numRows;
  for (int i = 0; i < a.local.particles.size(); ++i) {
    const long long g = a.local.ids[i];
    if (!carriesPressure(a.scene.cloud.kind[g])) {
      EXPECT_EQ(unknownOf[i], -1) << g;
      continue;
    }
    if (i < a.local.numOwned) EXPECT_EQ(unknownOf[i], nextRow++) << g;  // owned unknowns: rows in local order
    else EXPECT_EQ(unknownOf[i], nextColumn++) << g;                    // ghost unknowns: columns after the owned ones
  }
  EXPECT_EQ(nextRow, numRows);
  EXPECT_EQ(static_cast<int>(columnMap->getNodeNumElements()), nextColumn);
  for (int u = 0; u < numRows; ++u) EXPECT_EQ(columnMap->getGlobalElement(u), rowMap->getGlobalElement(u));

  // the global row index of a particle: its global id minus the dummies with smaller ids, so 0..N-1
  // without gaps and independent of the owner (a preconditioner survives migration)
  std::vector<long long> indexOfId(particles, -1);
  for (long long g = 0, next = 0; g < particles; ++g)
    if (carriesPressure(a.scene.cloud.kind[g])) indexOfId[g] = next++;
  for (int i = 0; i < a.local.particles.size(); ++i)
    if (unknownOf[i] >= 0)
      EXPECT_EQ(columnMap->getGlobalElement(unknownOf[i]), indexOfId[a.local.ids[i]]) << a.local.ids[i];

  // every pressure particle has one row; the column of every local copy (owned or ghost) of a
  // particle has the global index of that particle's row on its owner
  std::vector<long long> rowOf(particles, 0), rowOfGlobal(particles, 0);
  std::vector<int> rows(particles, 0), rowsGlobal(particles, 0);
  for (int i = 0; i < a.local.numOwned; ++i)
    if (unknownOf[i] >= 0) {
      rowOf[a.local.ids[i]] = rowMap->getGlobalElement(unknownOf[i]) + 1;
      ++rows[a.local.ids[i]];
    }
  Teuchos::reduceAll(*worldComm(), Teuchos::REDUCE_SUM, particles, rowOf.data(), rowOfGlobal.data());
  Teuchos::reduceAll(*worldComm(), Teuchos::REDUCE_SUM, particles, rows.data(), rowsGlobal.data());
  for (int g = 0; g < particles; ++g) EXPECT_EQ(rowsGlobal[g], carriesPressure(a.scene.cloud.kind[g]) ? 1 : 0) << g;
  for (int i = 0; i < a.local.particles.size(); ++i)
    if (unknownOf[i] >= 0) {
      EXPECT_EQ(columnMap->getGlobalElement(unknownOf[i]) + 1, rowOfGlobal[a.local.ids[i]])
          << (i < a.local.numOwned ? "owned " : "ghost ") << a.local.ids[i];
    }
}

//! The assembled matrix and right-hand side equal the dense matrix built independently from the
//! operator definition (DenseReference.hpp), entry by entry (by global id), to 1e-12 of the largest
//! diagonal: both sum the same ~30 positive kernel values per diagonal in different orders (~30
//! eps), and the off-diagonals are single products. This pins the coupling constant 2d / (lambda
//! n0), the radius, the kinds that couple, the Dirichlet treatment, the sign b = -s, and (on several
//! ranks) the ghost columns. Every row is owned once and every stored index is a pressure particle.
//! (Rows and columns are matched to particles through their local indices; apply() below checks
//! that the global indices connect them correctly across ranks.)
TEST(PoissonSystem, MatchesIndependentDenseAssembly) {
  const Assembled a = assembleTank();
  const int n = a.reference.n;
  const GatheredMatrix g = gatherDense(*a.system.matrix(), a.unknowns, a.reference, *worldComm());
  EXPECT_EQ(g.strayEntries, 0);
  for (int u = 0; u < n; ++u) ASSERT_EQ(g.rowCopies[u], 1) << "unknown " << u;
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, std::abs(a.reference.at(i, i)));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      ASSERT_NEAR(g.at(n, i, j), a.reference.at(i, j), 1e-12 * scale)
          << "entry " << i << ", " << j << " (particles " << a.reference.particleOfUnknown[i] << ", "
          << a.reference.particleOfUnknown[j] << ")";
  const std::vector<double> rhs = gatherVector(*a.system.rightHandSide(), a.unknowns, a.reference, *worldComm());
  for (int i = 0; i < n; ++i) EXPECT_EQ(rhs[i], a.reference.rhs[i]) << i;
  // Tpetra's apply (column map and import across ranks) agrees with the dense product: relative
  // to |A| |x| row by row, 1e-13 (a row has ~30 terms)
  const std::vector<double> xs = randomVector(n, 99);
  auto x = distribute(a.system.rowMap(), a.unknowns, a.reference, xs);
  Vector ax(a.system.rowMap());
  a.system.matrix()->apply(*x, ax);
  const std::vector<double> axGlobal = gatherVector(ax, a.unknowns, a.reference, *worldComm());
  for (int i = 0; i < n; ++i) {
    double want = 0.0, size = 0.0;
    for (int j = 0; j < n; ++j) {
      want += a.reference.at(i, j) * xs[j];
      size += std::abs(a.reference.at(i, j) * xs[j]);
    }
    EXPECT_NEAR(axGlobal[i], want, 1e-13 * size) << "row " << i;
  }
  // the stored pattern: one entry per non-zero (no explicit zeros), as counted by the report
  long long nonzeros = 0, stored = 0;
  for (size_t k = 0; k < g.dense.size(); ++k) nonzeros += g.dense[k] != 0.0;
  for (int u = 0; u < n; ++u) stored += g.entriesPerRow[u];
  EXPECT_EQ(a.report.globalNonzeros, nonzeros);
  EXPECT_EQ(stored, nonzeros);
}

//! The distributed assembly is the single-rank assembly, bit for bit: the same matrix assembled
//! from the undistributed scene on MPI_COMM_SELF (every particle owned, trivial halo) has the same
//! entries, right-hand side and report. The cell list orders neighbours by global id whatever the
//! distribution, so every row sums the same terms in the same order (CellList.hpp).
TEST(PoissonSystem, DistributedAssemblyEqualsSingleRankAssemblyBitForBit) {
  const Assembled a = assembleTank();
  const LocalScene single = undistributedScene(a.scene, selfComm());
  PoissonSystem system(selfComm());
  const AssemblyReport report =
      system.assemble(single.list, single.particles, single.halo(), single.source, a.scene.parameters, a.scene.dt);
  const int n = a.reference.n;
  const GatheredMatrix world = gatherDense(*a.system.matrix(), a.unknowns, a.reference, *worldComm());
  const UnknownParticles selfUnknowns = unknownParticles(system, single);
  const GatheredMatrix self = gatherDense(*system.matrix(), selfUnknowns, a.reference, *selfComm());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) ASSERT_EQ(world.at(n, i, j), self.at(n, i, j)) << "entry " << i << ", " << j;
  EXPECT_EQ(world.entriesPerRow, self.entriesPerRow);
  EXPECT_EQ(gatherVector(*a.system.rightHandSide(), a.unknowns, a.reference, *worldComm()),
            gatherVector(*system.rightHandSide(), selfUnknowns, a.reference, *selfComm()));
  EXPECT_EQ(a.report.dirichletUnknowns, report.dirichletUnknowns);
  EXPECT_EQ(a.report.isolatedParticles, report.isolatedParticles);
  EXPECT_EQ(a.report.isolatedClusters, report.isolatedClusters);
  EXPECT_EQ(a.report.globalNonzeros, report.globalNonzeros);
}

//! Symmetry: the entries A_ij and A_ji are equal (to 1e-12 of the diagonal scale; they are the same
//! product c w(r) of a distance computed both ways, so in fact bit for bit; on several ranks one of
//! the two is often a ghost column), and for random distributed vectors x^T A y = y^T A x to 1e-12
//! relative to |x|^T |A| |y| (two global dot products of ~3000 terms: a few hundred eps at most).
TEST(PoissonSystem, MatrixIsSymmetric) {
  const Assembled a = assembleTank();
  const int n = a.reference.n;
  const GatheredMatrix g = gatherDense(*a.system.matrix(), a.unknowns, a.reference, *worldComm());
  double diagonalScale = 0.0;
  for (int i = 0; i < n; ++i) diagonalScale = std::max(diagonalScale, g.at(n, i, i));
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) ASSERT_NEAR(g.at(n, i, j), g.at(n, j, i), 1e-12 * diagonalScale) << i << ", " << j;

  const auto map = a.system.rowMap();
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const std::vector<double> xs = randomVector(n, 10 * seed), ys = randomVector(n, 10 * seed + 1);
    auto x = distribute(map, a.unknowns, a.reference, xs), y = distribute(map, a.unknowns, a.reference, ys);
    Vector ax(map), ay(map);
    a.system.matrix()->apply(*x, ax);
    a.system.matrix()->apply(*y, ay);
    const double xAy = x->dot(ay), yAx = y->dot(ax);
    double scale = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) scale += std::abs(xs[i]) * std::abs(g.at(n, i, j)) * std::abs(ys[j]);
    EXPECT_NEAR(xAy, yAx, 1e-12 * scale) << "seed " << seed;
  }
}

//! Positive definiteness: x^T A x > 0 for random x, and the dense Cholesky factorisation of the
//! gathered matrix succeeds (every pivot positive), which proves it for this matrix up to
//! round-off. Without the isolated-cluster rule the droplet's 9 rows would have a zero-sum,
//! singular block and the factorisation would fail there.
TEST(PoissonSystem, MatrixIsPositiveDefinite) {
  const Assembled a = assembleTank();
  const int n = a.reference.n;
  GatheredMatrix g = gatherDense(*a.system.matrix(), a.unknowns, a.reference, *worldComm());
  const auto map = a.system.rowMap();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    auto x = distribute(map, a.unknowns, a.reference, randomVector(n, seed));
    Vector ax(map);
    a.system.matrix()->apply(*x, ax);
    EXPECT_GT(x->dot(ax), 0.0) << seed;
  }
  EXPECT_TRUE(cholesky(g.dense, n));
}

//! Dirichlet rows (free surface and isolated particles) hold exactly one entry, the diagonal, with
//! the interior-sized value c n0, and a zero right-hand side; no other row refers to a Dirichlet
//! unknown (its column is empty apart from the diagonal), which is what keeps A symmetric. Ghost
//! copies carry their owner's Dirichlet flag.
TEST(PoissonSystem, DirichletRowsHaveOnlyTheDiagonal) {
  const Assembled a = assembleTank();
  const int n = a.reference.n;
  const GatheredMatrix g = gatherDense(*a.system.matrix(), a.unknowns, a.reference, *worldComm());
  const std::vector<double> rhs = gatherVector(*a.system.rightHandSide(), a.unknowns, a.reference, *worldComm());
  const auto& k = a.scene.parameters.laplacianKernel;
  const double interiorDiagonal = 2.0 * spaceDim / (k.lambda * k.numberDensity) * k.numberDensity;
  long long ghostMismatches = -1;
  const std::vector<int> dirichlet = gatherDirichlet(a, ghostMismatches);
  EXPECT_EQ(ghostMismatches, 0);
  int dirichletRows = 0;
  for (int u = 0; u < n; ++u) {
    const int i = a.reference.particleOfUnknown[u];
    if (!dirichlet[i]) continue;
    ++dirichletRows;
    EXPECT_EQ(g.entriesPerRow[u], 1) << "unknown " << u;
    EXPECT_NEAR(g.at(n, u, u), interiorDiagonal, 1e-14 * interiorDiagonal);
    for (int v = 0; v < n; ++v)
      if (v != u) {
        EXPECT_EQ(g.at(n, v, u), 0.0) << "row " << v << " refers to Dirichlet " << u;
      }
    EXPECT_EQ(rhs[u], 0.0) << "unknown " << u;
  }
  EXPECT_GT(dirichletRows, 10);  // the tank's surface row and wall tops, and the droplet
  EXPECT_EQ(a.report.dirichletUnknowns, dirichletRows);
}

//! The droplet (9 fluid particles out of reach of everything, free-surface flags forced to 0) is
//! found as one isolated cluster of 9 particles (global counts), the same as a breadth-first search
//! in the test finds; its particles, and only they besides the free surface, become Dirichlet, on
//! their owners and on every ghost copy; the tank itself is grounded through its free surface.
TEST(PoissonSystem, DetectsIsolatedCluster) {
  const Assembled a = assembleTank();
  EXPECT_EQ(a.report.isolatedParticles, 9);
  EXPECT_EQ(a.report.isolatedClusters, 1);
  EXPECT_EQ(a.reference.isolatedParticles, 9);
  EXPECT_EQ(a.reference.isolatedClusters, 1);
  EXPECT_GE(a.report.clusterRounds, 1);
  std::vector<int> expected = a.scene.freeSurface;
  for (int i : a.scene.droplet) expected[i] = 1;
  for (int i = 0; i < a.scene.cloud.size(); ++i)
    if (!carriesPressure(a.scene.cloud.kind[i])) expected[i] = 0;
  long long ghostMismatches = -1;
  EXPECT_EQ(gatherDirichlet(a, ghostMismatches), expected);
  EXPECT_EQ(ghostMismatches, 0);
  EXPECT_EQ(a.reference.dirichlet, expected);
}

//! The tank scene plus a closed ring of fluid particles around it at 4 to 5 l0 from the walls (out
//! of the Laplacian radius 3.1 l0 of every pressure particle of the tank and of the droplet), with
//! free-surface flags 0: a second isolated cluster. Every rank owns particles and the boxes are
//! convex, so on several ranks the ring necessarily straddles ranks, whatever the partition.
//! surfaceParticle >= 0: the ring particle with that index (in ring order) is on the free surface.
TankScene tankWithRing(int surfaceParticle, std::vector<int>& ring) {
  TankScene s = makeTankScene();
  const double l0 = s.parameters.spacing;
  const int left = -6, right = 15, bottom = -7, top = 13;
  ring.clear();
  for (int a = left; a <= right; ++a) ring.push_back(s.cloud.add(a * l0, bottom * l0, kFluid));
  for (int b = bottom + 1; b <= top; ++b) ring.push_back(s.cloud.add(right * l0, b * l0, kFluid));
  for (int a = right - 1; a >= left; --a) ring.push_back(s.cloud.add(a * l0, top * l0, kFluid));
  for (int b = top - 1; b > bottom; --b) ring.push_back(s.cloud.add(left * l0, b * l0, kFluid));
  s.particles = toParticles(s.cloud);
  s.list.build(s.particles.position, s.parameters.largestRadius());
  s.freeSurface.resize(s.cloud.size(), 0);
  if (surfaceParticle >= 0) s.freeSurface[ring[surfaceParticle]] = 1;
  std::mt19937 rng(4321);
  std::uniform_real_distribution<double> d(-2.0e4, 2.0e4);
  s.source.resize(s.cloud.size());
  for (int i : ring) s.source[i] = d(rng);
  return s;
}

//! The isolated-cluster search across ranks: the ring of tankWithRing straddles the ranks (checked)
//! and the droplet may too; both are found (global counts: 2 clusters, 9 + ring particles, as the
//! breadth-first search finds), every member is Dirichlet on its owner and on every ghost copy,
//! and the matrix still equals the dense reference. On several ranks the search needs more than one
//! label exchange.
TEST(PoissonSystem, DetectsIsolatedClustersStraddlingRanks) {
  std::vector<int> ring;
  const Assembled a = assembleScene(tankWithRing(-1, ring));
  const long long ringSize = static_cast<long long>(ring.size());
  EXPECT_EQ(a.reference.isolatedClusters, 2);
  EXPECT_EQ(a.reference.isolatedParticles, 9 + ringSize);
  EXPECT_EQ(a.report.isolatedClusters, 2);
  EXPECT_EQ(a.report.isolatedParticles, 9 + ringSize);
  const std::vector<int> rank = ownerRank(*worldComm(), a.local, a.scene.cloud.size());
  std::set<int> ringRanks, dropletRanks;
  for (int g : ring) ringRanks.insert(rank[g]);
  for (int g : a.scene.droplet) dropletRanks.insert(rank[g]);
  EXPECT_EQ(ringRanks.size() > 1, worldComm()->getSize() > 1);
  if (worldComm()->getSize() > 1) {
    EXPECT_GE(a.report.clusterRounds, 2);
  }
  if (worldComm()->getRank() == 0)
    std::cout << "ring of " << ringSize << " on " << ringRanks.size() << " rank(s), droplet on " << dropletRanks.size()
              << ", " << a.report.clusterRounds << " label exchange(s)\n";
  long long ghostMismatches = -1;
  EXPECT_EQ(gatherDirichlet(a, ghostMismatches), a.reference.dirichlet);
  EXPECT_EQ(ghostMismatches, 0);
  const int n = a.reference.n;
  const GatheredMatrix g = gatherDense(*a.system.matrix(), a.unknowns, a.reference, *worldComm());
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, std::abs(a.reference.at(i, i)));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) ASSERT_NEAR(g.at(n, i, j), a.reference.at(i, j), 1e-12 * scale) << i << ", " << j;
}

//! One free-surface particle grounds the whole ring, even though on several ranks most of the ring
//! is owned elsewhere: groundedness travels around the ring through the label exchanges. The
//! surface particle is placed at the opposite corner from where the ring starts.
TEST(PoissonSystem, SurfaceParticleGroundsAClusterAcrossRanks) {
  std::vector<int> ring;
  tankWithRing(-1, ring);
  const int opposite = static_cast<int>(ring.size()) / 2;
  const Assembled a = assembleScene(tankWithRing(opposite, ring));
  EXPECT_EQ(a.reference.isolatedClusters, 1);
  EXPECT_EQ(a.report.isolatedClusters, 1);  // the droplet only
  EXPECT_EQ(a.report.isolatedParticles, 9);
  long long ghostMismatches = -1;
  const std::vector<int> dirichlet = gatherDirichlet(a, ghostMismatches);
  EXPECT_EQ(ghostMismatches, 0);
  for (size_t k = 0; k < ring.size(); ++k)
    EXPECT_EQ(dirichlet[ring[k]], static_cast<int>(k) == opposite ? 1 : 0) << "ring particle " << k;
  EXPECT_EQ(dirichlet, a.reference.dirichlet);
}

//! A droplet with one free-surface particle is grounded: nothing is isolated and only the flagged
//! particle of the droplet is Dirichlet.
TEST(PoissonSystem, ClusterWithASurfaceParticleIsNotIsolated) {
  TankScene scene = makeTankScene();
  scene.freeSurface[scene.droplet[4]] = 1;
  Assembled a = assembleScene(std::move(scene));
  EXPECT_EQ(a.report.isolatedParticles, 0);
  EXPECT_EQ(a.report.isolatedClusters, 0);
  long long ghostMismatches = -1;
  const std::vector<int> dirichlet = gatherDirichlet(a, ghostMismatches);
  EXPECT_EQ(ghostMismatches, 0);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(dirichlet[a.scene.droplet[k]], k == 4 ? 1 : 0) << k;
}

//! With artificial compressibility alpha > 0 every row gets rho alpha / dt^2 on its diagonal, the
//! matrix is definite without the isolated-cluster rule, and the droplet keeps its unknowns: no
//! particle is reported isolated, and the matrix still equals the dense reference (same tolerance
//! as MatchesIndependentDenseAssembly) and factorises.
TEST(PoissonSystem, ArtificialCompressibilityGroundsEveryRow) {
  const Assembled a = assembleTank(1.0e-7);
  EXPECT_EQ(a.report.isolatedParticles, 0);
  EXPECT_EQ(a.report.isolatedClusters, 0);
  const int n = a.reference.n;
  GatheredMatrix g = gatherDense(*a.system.matrix(), a.unknowns, a.reference, *worldComm());
  EXPECT_EQ(g.strayEntries, 0);
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, std::abs(a.reference.at(i, i)));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) ASSERT_NEAR(g.at(n, i, j), a.reference.at(i, j), 1e-12 * scale) << i << ", " << j;
  const int u = a.reference.unknownOfParticle[a.scene.droplet[4]];
  const double alphaDiagonal = a.scene.parameters.density * 1.0e-7 / (a.scene.dt * a.scene.dt);
  EXPECT_GT(alphaDiagonal, 0.0);
  EXPECT_NEAR(g.at(n, u, u) - a.reference.at(u, u), 0.0, 1e-12 * scale);
  EXPECT_GT(g.entriesPerRow[u], 1);  // the droplet's centre is coupled to its 8 neighbours, not Dirichlet
  long long ghostMismatches = -1;
  const std::vector<int> dirichlet = gatherDirichlet(a, ghostMismatches);
  EXPECT_EQ(ghostMismatches, 0);
  for (int i : a.scene.droplet) EXPECT_EQ(dirichlet[i], 0) << i;
  EXPECT_TRUE(cholesky(g.dense, n));
}

//! setInitialGuess copies the owned particles' pressures into the solution, except on Dirichlet
//! rows (0); scatterSolution writes the solution back to every local particle, owned and ghost
//! (dummies and Dirichlet particles exactly 0). The ghosts' own input pressures are deliberately
//! different from their owners' (-7): each ghost must come back with its owner's value, by global
//! id. Round trip checked exactly.
TEST(PoissonSystem, InitialGuessAndScatterRoundTrip) {
  Assembled a = assembleTank();
  const LocalScene& l = a.local;
  const int local = l.particles.size();
  std::vector<double> pressure(local);
  for (int i = 0; i < local; ++i) pressure[i] = i < l.numOwned ? 1000.0 + static_cast<double>(l.ids[i]) : -7.0;
  a.system.setInitialGuess(toView(pressure));
  ScalarView out("pressure", local);
  Kokkos::deep_copy(out, -1.0);
  a.system.scatterSolution(out);
  const std::vector<double> back = toHost(out);
  long long ghostMismatches = -1;
  const std::vector<int> dirichlet = gatherDirichlet(a, ghostMismatches);
  EXPECT_EQ(ghostMismatches, 0);
  long long ghostsChecked = 0;
  for (int i = 0; i < local; ++i) {
    const long long g = l.ids[i];
    const double expected =
        (!carriesPressure(a.scene.cloud.kind[g]) || dirichlet[g]) ? 0.0 : 1000.0 + static_cast<double>(g);
    EXPECT_EQ(back[i], expected) << (i < l.numOwned ? "owned " : "ghost ") << g;
    if (i >= l.numOwned && expected != 0.0) ++ghostsChecked;
  }
  // on several ranks some ghosts carry a solved (non-zero) pressure, so the import is exercised
  EXPECT_EQ(globalSum(*worldComm(), ghostsChecked) > 0, worldComm()->getSize() > 1);
  // and the owned values, gathered, are the particle pressures (each id once)
  const std::vector<double> gathered = gatherOwned(*worldComm(), l, back, a.scene.cloud.size());
  for (int g = 0; g < a.scene.cloud.size(); ++g) {
    const double expected = (!carriesPressure(a.scene.cloud.kind[g]) || dirichlet[g]) ? 0.0 : 1000.0 + g;
    EXPECT_EQ(gathered[g], expected) << g;
  }
}

}  // namespace
