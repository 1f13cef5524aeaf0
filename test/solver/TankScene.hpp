//! \file TankScene.hpp
//! The particle scene of the solver tests: a small tank built by hand (10 x 8 fluid particles,
//! two wall and two dummy layers, side walls two rows above the water) plus a 3 x 3 droplet of
//! fluid particles 9 l0 above the walls, out of reach of every other particle for the Laplacian
//! radius 3.1 l0. The free surface comes from detectFreeSurface on the number density, except on
//! the droplet, whose flags are forced to 0 so that it is an isolated cluster with no Dirichlet
//! particle. The source is random (fixed seed): the linear-algebra properties must hold for any
//! right-hand side.
//!
//! The scene is built the same on every rank (replicated, global id = particle index), which is
//! what the dense reference reads; distributeScene() then hands it to DistributedParticles<2>, as a
//! run does: every rank keeps its spatial share (owned, sorted by global id) plus ghosts within
//! the halo width, and the tests compare the distributed system with the reference by global id.
#pragma once

#include <Teuchos_CommHelpers.hpp>

#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "DenseReference.hpp"
#include "LatticeFixtures.hpp"
#include "trimps/distribution/DistributedParticles.hpp"
#include "trimps/operator/MpsParameters.hpp"
#include "trimps/operator/NumberDensity.hpp"
#include "trimps/operator/PoissonMatrix.hpp"

namespace trimps::testing {

//! The replicated scene (every rank holds all of it, indexed by particle index == global id).
struct TankScene {
  Cloud cloud;
  ParticleSet<2> particles;  // replicated, globalId(i) = i
  CellList<2> list;          // on the replicated particles, every particle a query
  MpsParameters parameters;
  std::vector<int> freeSurface;  // per particle (global id)
  std::vector<double> source;    // per particle (global id)
  std::vector<int> droplet;      // particle indices (global ids) of the droplet
  double dt = 1e-3;
};

inline MpsParameters standardParameters(double l0) {
  MpsParameters p;
  p.spacing = l0;
  p.density = 1000.0;
  p.numberDensityKernel = computeLatticeConstants(2, l0, 2.1 * l0);
  p.gradientKernel = p.numberDensityKernel;
  p.laplacianKernel = computeLatticeConstants(2, l0, 3.1 * l0);
  return p;
}

//! The halo of the tests: the largest radius plus one spacing of skin (particles here do not move
//! between distribution and assembly, except by 0.05 l0 in the reuse test).
inline DistributionOptions distributionOptions(const MpsParameters& parameters) {
  DistributionOptions o;
  o.haloWidth = parameters.largestRadius() + parameters.spacing;
  return o;
}

//! The tank scene; width x depth fluid particles (10 x 8 unless a test needs a different system).
inline TankScene makeTankScene(double artificialCompressibility = 0.0, unsigned seed = 12345u, int width = 10,
                               int depth = 8) {
  const double l0 = 0.004;
  TankScene s;
  s.cloud = tank(width, depth, 2, l0);
  for (int b = depth + 10; b < depth + 13; ++b)
    for (int a = 3; a < 6; ++a) s.droplet.push_back(s.cloud.add(a * l0, b * l0, kFluid));
  s.parameters = standardParameters(l0);
  s.parameters.artificialCompressibility = artificialCompressibility;
  s.particles = toParticles(s.cloud);  // sets globalId(i) = i
  s.list.build(s.particles.position, s.parameters.largestRadius());

  ScalarView n("n", s.cloud.size());
  computeNumberDensity(s.list, s.parameters.numberDensityKernel.radius, n);
  IntView flags("freeSurface", s.cloud.size());
  detectFreeSurface(n, s.particles.kind, s.parameters.numberDensityKernel.numberDensity,
                    s.parameters.freeSurfaceThreshold, flags);
  s.freeSurface = toHost(flags);
  for (int i : s.droplet) s.freeSurface[i] = 0;

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-2.0e4, 2.0e4);
  s.source.assign(s.cloud.size(), 0.0);
  for (int i = 0; i < s.cloud.size(); ++i)
    if (carriesPressure(s.cloud.kind[i])) s.source[i] = d(rng);
  return s;
}

//! The host copy of the global ids of a particle set, in local order.
inline std::vector<long long> globalIdsOf(const ParticleSet<2>& p) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.globalId);
  return std::vector<long long>(h.data(), h.data() + h.extent(0));
}

//! One rank's share of a replicated scene, set up the way the time stepper does it.
struct LocalScene {
  std::shared_ptr<DistributedParticles<2>> distributed;  // null when the particles are not distributed
  std::shared_ptr<Halo> trivialHalo;                     // the halo when they are not
  ParticleSet<2> particles;                              // owned (0..numOwned-1), then ghosts
  CellList<2> list;                                      // all local particles binned, the owned ones the queries
  ScalarView source;           // owned: the scene's source by global id; ghosts: NaN (must not be read)
  std::vector<long long> ids;  // global id of each local particle
  int numOwned = 0;
  const Halo& halo() const { return distributed ? distributed->halo() : *trivialHalo; }
};

//! Fills the local list, free-surface flags and source of a LocalScene from the particles it holds:
//! the free-surface flags of the owned particles from freeSurface (by global id), refreshed on the
//! ghosts through the halo; the source of the owned particles from source (by global id).
inline void setUpLocal(LocalScene& l, const MpsParameters& parameters, const std::vector<int>& freeSurface,
                       const std::vector<double>& source) {
  l.ids = globalIdsOf(l.particles);
  l.numOwned = l.particles.numOwned;
  l.list.build(l.particles.position, parameters.largestRadius(), l.numOwned, l.particles.globalId);
  {
    auto flags = Kokkos::create_mirror_view(l.particles.freeSurface);
    Kokkos::deep_copy(flags, l.particles.freeSurface);
    // The ghosts' flags start wrong on purpose (the opposite of the owner's): only the halo
    // refresh can make them right.
    for (int i = 0; i < l.particles.size(); ++i)
      flags(i) = i < l.numOwned ? freeSurface[l.ids[i]] : 1 - freeSurface[l.ids[i]];
    Kokkos::deep_copy(l.particles.freeSurface, flags);
  }
  l.halo().refresh(l.particles.freeSurface);
  l.source = ScalarView("source", l.particles.size());
  auto s = Kokkos::create_mirror_view(l.source);
  for (int i = 0; i < l.particles.size(); ++i)
    s(i) = i < l.numOwned ? source[l.ids[i]] : std::numeric_limits<double>::quiet_NaN();
  Kokkos::deep_copy(l.source, s);
}

//! The scene distributed over comm (DistributedParticles<2> with distributionOptions()); the
//! free-surface flags and source default to the scene's.
inline LocalScene distributeScene(const TankScene& scene, const Teuchos::RCP<const Comm>& comm,
                                  const std::vector<int>* freeSurface = nullptr,
                                  const std::vector<double>* source = nullptr) {
  LocalScene l;
  l.distributed =
      std::make_shared<DistributedParticles<2>>(scene.particles, comm, distributionOptions(scene.parameters));
  l.particles = l.distributed->particles();
  setUpLocal(l, scene.parameters, freeSurface ? *freeSurface : scene.freeSurface, source ? *source : scene.source);
  return l;
}

//! The scene as it is, every particle owned by this rank, with the trivial halo (no ghosts): the
//! single-rank reference, run on a communicator of one rank (MPI_COMM_SELF).
inline LocalScene undistributedScene(const TankScene& scene, const Teuchos::RCP<const Comm>& selfComm) {
  LocalScene l;
  l.particles = scene.particles;
  l.trivialHalo =
      std::make_shared<Halo>(selfComm, globalIdsOf(scene.particles), std::vector<long long>{}, std::vector<int>{});
  setUpLocal(l, scene.parameters, scene.freeSurface, scene.source);
  return l;
}

//! Collective: a per-particle value of the owned particles, gathered into a global-id-indexed
//! array on every rank (each id is owned by exactly one rank; see ownerCount).
inline std::vector<double> gatherOwned(const Comm& comm, const LocalScene& l, const std::vector<double>& local,
                                       int globalCount) {
  std::vector<double> mine(globalCount, 0.0), all(globalCount, 0.0);
  for (int i = 0; i < l.numOwned; ++i) mine[l.ids[i]] += local[i];
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, globalCount, mine.data(), all.data());
  return all;
}

inline std::vector<int> gatherOwned(const Comm& comm, const LocalScene& l, const std::vector<int>& local,
                                    int globalCount) {
  std::vector<int> mine(globalCount, 0), all(globalCount, 0);
  for (int i = 0; i < l.numOwned; ++i) mine[l.ids[i]] += local[i];
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, globalCount, mine.data(), all.data());
  return all;
}

//! Collective: how many ranks own each global id (must be 1 everywhere).
inline std::vector<int> ownerCount(const Comm& comm, const LocalScene& l, int globalCount) {
  return gatherOwned(comm, l, std::vector<int>(l.particles.size(), 1), globalCount);
}

//! Collective: which rank owns each global id.
inline std::vector<int> ownerRank(const Comm& comm, const LocalScene& l, int globalCount) {
  return gatherOwned(comm, l, std::vector<int>(l.particles.size(), comm.getRank()), globalCount);
}

//! The particle global id of each local row and column of the last assembly of system on l, from
//! unknownOfParticle() (a local row for owned particles, a local column for ghosts; owned
//! unknowns are also the first columns). Entries no particle claims stay -1.
inline UnknownParticles unknownParticles(const PoissonSystem& system, const LocalScene& l) {
  UnknownParticles p;
  p.row.assign(system.rowMap()->getNodeNumElements(), -1);
  p.column.assign(system.matrix()->getColMap()->getNodeNumElements(), -1);
  const std::vector<int> unknownOf = toHost(system.unknownOfParticle());
  for (int i = 0; i < static_cast<int>(unknownOf.size()) && i < l.particles.size(); ++i) {
    const int u = unknownOf[i];
    if (u < 0) continue;
    if (i < l.numOwned && u < static_cast<int>(p.row.size())) p.row[u] = l.ids[i];
    if (u < static_cast<int>(p.column.size())) p.column[u] = l.ids[i];
  }
  return p;
}

}  // namespace trimps::testing
