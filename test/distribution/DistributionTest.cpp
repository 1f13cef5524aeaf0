//! \file DistributionTest.cpp
//! DistributedParticles<2> on 1, 2 and 3 ranks. Every expectation is computed independently of the
//! layer: particle fields are functions of the global id, positions are replayed from the same
//! displacement formula, and the expected ghost set is found by brute force over all particles
//! gathered on every rank.
#include <gtest/gtest.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>
#include <vector>

#include "trimps/distribution/DistributedParticles.hpp"

namespace {

using namespace trimps;

constexpr int columns = 60, rows = 30;
constexpr double spacing = 0.01;
constexpr double haloWidth = 3.5 * spacing;

Teuchos::RCP<const Comm> world() { return Teuchos::DefaultComm<int>::getComm(); }

// Field values of particle id, as every rank can compute them.
double velocityX(long long id) { return 1.0e-3 * id; }
double velocityY(long long id) { return -0.5 * id; }
double pressureOf(long long id) { return 10.0 + 0.25 * id; }
int kindOf(long long id) { return static_cast<int>(id % 3); }
double initialX(long long id) { return (id % columns + 0.5) * spacing; }
double initialY(long long id) { return (id / columns + 0.5) * spacing; }

// A deterministic displacement of particle id in round k, up to 2 spacings: enough to change owner.
void displacement(long long id, int round, double& dx, double& dy) {
  const unsigned long long h = (static_cast<unsigned long long>(id) * 2654435761ULL + 97ULL * round) % 1000003ULL;
  dx = 2.0 * spacing * (static_cast<double>(h % 1000) / 999.0 - 0.5);
  dy = 2.0 * spacing * (static_cast<double>((h / 1000) % 1000) / 999.0 - 0.5);
}

ParticleSet<2> lattice() {
  ParticleSet<2> p(columns * rows);
  for (int i = 0; i < p.size(); ++i) {
    const long long id = (i * 7919LL) % p.size();  // ids not in index order: the layer must not assume it
    p.globalId(i) = id;
    p.position(i, 0) = initialX(id);
    p.position(i, 1) = initialY(id);
    p.velocity(i, 0) = velocityX(id);
    p.velocity(i, 1) = velocityY(id);
    p.pressure(i) = pressureOf(id);
    p.kind(i) = kindOf(id);
  }
  return p;
}

// Moves every owned particle by its round-k displacement (owners move their particles, as the stepper does).
void displaceOwned(DistributedParticles<2>& d, int round) {
  ParticleSet<2>& p = d.particles();
  for (int i = 0; i < p.numOwned; ++i) {
    double dx, dy;
    displacement(p.globalId(i), round, dx, dy);
    p.position(i, 0) += dx;
    p.position(i, 1) += dy;
  }
}

DistributionOptions options(double threshold = 1.1) {
  DistributionOptions o;
  o.haloWidth = haloWidth;
  o.imbalanceThreshold = threshold;
  return o;
}

// Every particle's (x, y, owner) gathered on every rank, indexed by global id.
struct Everyone {
  std::vector<double> x, y;
  std::vector<int> owner;
};
Everyone gather(const DistributedParticles<2>& d) {
  const auto& comm = *d.comm();
  const long long n = d.globalCount();
  std::vector<double> x(n, 0.0), y(n, 0.0), xs(n), ys(n);
  std::vector<int> owner(n, 0), owners(n);
  const ParticleSet<2>& p = d.particles();
  for (int i = 0; i < p.numOwned; ++i) {
    x[p.globalId(i)] = p.position(i, 0);
    y[p.globalId(i)] = p.position(i, 1);
    owner[p.globalId(i)] = comm.getRank();
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(n), x.data(), xs.data());
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(n), y.data(), ys.data());
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(n), owner.data(), owners.data());
  return {xs, ys, owners};
}

void expectFieldsFollowIds(const ParticleSet<2>& p) {
  for (int i = 0; i < p.size(); ++i) {
    const long long id = p.globalId(i);
    ASSERT_EQ(p.velocity(i, 0), velocityX(id)) << "particle " << id;
    ASSERT_EQ(p.velocity(i, 1), velocityY(id)) << "particle " << id;
    ASSERT_EQ(p.pressure(i), pressureOf(id)) << "particle " << id;
    ASSERT_EQ(p.kind(i), kindOf(id)) << "particle " << id;
  }
}

TEST(Decomposition, BoxesTileThePlane) {
  const ParticleSet<2> all = lattice();
  DistributedParticles<2> d(all, world(), options());
  const auto& boxes = d.decomposition().boxes();
  ASSERT_EQ(static_cast<int>(boxes.size()), world()->getSize());
  for (double x = -1.0; x <= 2.0; x += 0.00731) {
    for (double y = -1.0; y <= 2.0; y += 0.00917) {
      const double point[2] = {x, y};
      int containing = 0;
      for (const auto& b : boxes) containing += b.contains(point) ? 1 : 0;
      ASSERT_EQ(containing, 1) << "point (" << x << ", " << y << ")";
    }
  }
  const double far[2] = {1.0e30, -1.0e30};
  int containing = 0;
  for (const auto& b : boxes) containing += b.contains(far) ? 1 : 0;
  EXPECT_EQ(containing, 1);
}

TEST(DistributedParticles, OwnsEveryParticleOnceInsideItsBox) {
  const ParticleSet<2> all = lattice();
  DistributedParticles<2> d(all, world(), options());
  EXPECT_NO_THROW(d.checkGlobalIds());
  const ParticleSet<2>& p = d.particles();
  const Box& mine = d.decomposition().boxes()[world()->getRank()];
  for (int i = 0; i < p.numOwned; ++i) {
    const double point[2] = {p.position(i, 0), p.position(i, 1)};
    EXPECT_TRUE(mine.contains(point));
    if (i > 0) EXPECT_LT(p.globalId(i - 1), p.globalId(i)) << "owned particles sorted by id";
  }
  expectFieldsFollowIds(p);
  if (world()->getSize() > 1) EXPECT_GT(d.particles().numGhosts(), 0);
  else EXPECT_EQ(d.particles().numGhosts(), 0);
}

TEST(DistributedParticles, ConservesIdsAndFieldsThroughRepeatedMigrationAndRebalancing) {
  const ParticleSet<2> all = lattice();
  // Threshold 1: every round whose imbalance is not perfect repartitions as well as migrates.
  for (double threshold : {1.0, 10.0}) {
    DistributedParticles<2> d(all, world(), options(threshold));
    long long migrated = 0, rebalances = 0;
    for (int round = 0; round < 12; ++round) {
      displaceOwned(d, round);
      const RedistributionReport report = d.redistribute();
      migrated += report.migrated;
      rebalances += report.rebalanced ? 1 : 0;
      ASSERT_NO_THROW(d.checkGlobalIds()) << "round " << round;
      EXPECT_EQ(globalSum(*world(), static_cast<long long>(d.particles().numOwned)), d.globalCount());
      expectFieldsFollowIds(d.particles());
      // Positions replayed independently: the initial lattice plus every displacement so far.
      const ParticleSet<2>& q = d.particles();
      const Box& mine = d.decomposition().boxes()[world()->getRank()];
      for (int i = 0; i < q.size(); ++i) {
        const long long id = q.globalId(i);
        double x = initialX(id), y = initialY(id);
        for (int k = 0; k <= round; ++k) {
          double dx, dy;
          displacement(id, k, dx, dy);
          x += dx;
          y += dy;
        }
        ASSERT_EQ(q.position(i, 0), x) << "particle " << id << " round " << round;
        ASSERT_EQ(q.position(i, 1), y) << "particle " << id << " round " << round;
        const double point[2] = {x, y};
        if (i < q.numOwned) ASSERT_TRUE(mine.contains(point)) << "owned particle " << id << " outside the box";
      }
    }
    if (world()->getSize() > 1) {
      EXPECT_GT(migrated, 100) << "the displacements must make particles change owner";
      if (threshold == 1.0) EXPECT_GT(rebalances, 0);
      else EXPECT_EQ(rebalances, 0);
    }
  }
}

TEST(DistributedParticles, GhostsAreExactlyTheOtherRanksParticlesWithinTheHalo) {
  const ParticleSet<2> all = lattice();
  DistributedParticles<2> d(all, world(), options(1.0));
  for (int round = 0; round < 3; ++round) {
    displaceOwned(d, round);
    d.redistribute();
    const Everyone everyone = gather(d);
    const int rank = world()->getRank();
    const Box& mine = d.decomposition().boxes()[rank];
    std::set<long long> expected, found;
    for (long long id = 0; id < d.globalCount(); ++id) {
      const double point[2] = {everyone.x[id], everyone.y[id]};
      if (everyone.owner[id] != rank && mine.distance(point) < haloWidth) expected.insert(id);
    }
    const ParticleSet<2>& q = d.particles();
    const Halo& halo = d.halo();
    ASSERT_EQ(halo.numGhosts(), q.numGhosts());
    for (int g = 0; g < q.numGhosts(); ++g) {
      const int i = q.numOwned + g;
      const long long id = q.globalId(i);
      found.insert(id);
      EXPECT_EQ(halo.ghostOwner(g), everyone.owner[id]) << "ghost " << id;
      EXPECT_EQ(q.position(i, 0), everyone.x[id]);
      EXPECT_EQ(q.position(i, 1), everyone.y[id]);
    }
    EXPECT_EQ(static_cast<size_t>(q.numGhosts()), found.size()) << "a ghost appears twice";
    EXPECT_EQ(found, expected) << "round " << round;
  }
}

TEST(Halo, RefreshCopiesTheOwnersValuesIntoGhosts) {
  const ParticleSet<2> all = lattice();
  DistributedParticles<2> d(all, world(), options());
  ParticleSet<2>& p = d.particles();
  for (int i = 0; i < p.numOwned; ++i) {
    p.pressure(i) = 3.0 * p.globalId(i) + 1.0;
    p.freeSurface(i) = static_cast<int>(p.globalId(i) % 2);
    p.position(i, 0) += 1.0e-4 * p.globalId(i);
    p.velocity(i, 1) = -2.0 * p.globalId(i);
  }
  for (int i = p.numOwned; i < p.size(); ++i) {
    p.pressure(i) = -1.0;
    p.freeSurface(i) = -1;
    p.position(i, 0) = -1.0;
    p.velocity(i, 1) = -1.0;
  }
  d.halo().refresh(p.pressure);
  d.halo().refresh(p.freeSurface);
  d.halo().refresh(p.position, p.velocity);
  for (int i = p.numOwned; i < p.size(); ++i) {
    const long long id = p.globalId(i);
    EXPECT_EQ(p.pressure(i), 3.0 * id + 1.0);
    EXPECT_EQ(p.freeSurface(i), static_cast<int>(id % 2));
    EXPECT_EQ(p.position(i, 0), initialX(id) + 1.0e-4 * id);
    EXPECT_EQ(p.position(i, 1), initialY(id));
    EXPECT_EQ(p.velocity(i, 1), -2.0 * id);
  }
  if (world()->getSize() > 1) EXPECT_GT(globalSum(*world(), d.halo().bytesSent()), 0LL);
}

TEST(DistributedParticles, RebalancesWhenTheLoadConcentrates) {
  const ParticleSet<2> all = lattice();
  DistributedParticles<2> d(all, world(), options(1.1));
  // Squeeze every particle into the left fifth of the lattice: the initial boxes become unbalanced.
  ParticleSet<2>& p = d.particles();
  for (int i = 0; i < p.numOwned; ++i) p.position(i, 0) *= 0.2;
  const RedistributionReport report = d.redistribute();
  EXPECT_NO_THROW(d.checkGlobalIds());
  if (world()->getSize() > 1) {
    EXPECT_TRUE(report.rebalanced);
    EXPECT_LE(report.imbalance, 1.1);
  }
  EXPECT_EQ(report.imbalance, loadImbalance(d.particles(), d.options().weights, *world()));
}

TEST(DistributedParticles, OwnedInGlobalIdOrderGivesContiguousBlocks) {
  const ParticleSet<2> all = lattice();
  DistributedParticles<2> d(all, world(), options());
  const HostParticles<2> block = d.ownedInGlobalIdOrder();
  const long long n = d.globalCount();
  const int size = world()->getSize(), rank = world()->getRank();
  long long before = 0;
  std::vector<long long> sizes(size, 0), allSizes(size);
  sizes[rank] = block.size();
  Teuchos::reduceAll(*world(), Teuchos::REDUCE_SUM, size, sizes.data(), allSizes.data());
  for (int r = 0; r < rank; ++r) before += allSizes[r];
  EXPECT_EQ(std::accumulate(allSizes.begin(), allSizes.end(), 0LL), n);
  for (int k = 0; k < block.size(); ++k) {
    const long long id = block.globalId(k);
    ASSERT_EQ(id, before + k);
    EXPECT_EQ(block.position(k, 0), initialX(id));
    EXPECT_EQ(block.position(k, 1), initialY(id));
    EXPECT_EQ(block.velocity(k, 0), velocityX(id));
    EXPECT_EQ(block.pressure(k), pressureOf(id));
    EXPECT_EQ(block.kind(k), kindOf(id));
  }
}

TEST(DistributedParticles, RejectsIdsThatAreNotZeroToNMinusOne) {
  ParticleSet<2> all = lattice();
  all.globalId(5) = all.globalId(6);
  EXPECT_THROW(DistributedParticles<2>(all, world(), options()), std::invalid_argument);
}

TEST(Collective, AFailureOnOneRankIsRaisedOnEveryRank) {
  const auto comm = world();
  const int last = comm->getSize() - 1;
  try {
    agreeOnFailure(*comm, [&] {
      if (comm->getRank() == last) throw std::runtime_error("disk full");
    });
    FAIL() << "expected a throw on every rank";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("disk full"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(agreeOnFailure(*comm, [] {}));
}

}  // namespace
