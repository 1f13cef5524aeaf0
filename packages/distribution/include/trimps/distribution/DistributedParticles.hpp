//! \file DistributedParticles.hpp
//! The particle set of one rank in a distributed run: the particles inside the rank's box of the
//! decomposition (owned, sorted by global id), then ghost copies of the other ranks' particles
//! within the halo width of the box (sorted by owner, then global id).
//!
//! Life cycle per step: redistribute() at the start (rebalance when needed, migrate particles that
//! left their box, rebuild the ghosts and the Halo); then the stepper refreshes ghost fields through
//! halo() as kernels need them. Between two redistributions a particle may move at most half the
//! skin (halo width minus the largest radius) for the ghosts to cover every neighbour: the stepper
//! checks this.
#pragma once

#include <vector>

#include "trimps/distribution/Decomposition.hpp"
#include "trimps/distribution/Halo.hpp"
#include "trimps/particles/ParticleSet.hpp"

namespace trimps {

struct DistributionOptions {
  double haloWidth = 0.0;           //!< [m]: the largest radius of influence plus the skin
  double imbalanceThreshold = 1.1;  //!< repartition when loadImbalance exceeds this
  ParticleWeights weights;
};

//! What one redistribution did (global counts).
struct RedistributionReport {
  bool rebalanced = false;
  long long migrated = 0;  //!< particles that changed owner
  long long ghosts = 0;    //!< ghost copies over all ranks
  double imbalance = 1.0;  //!< after the redistribution
};

//! Bytes this rank has sent, by purpose.
struct CommunicationVolume {
  long long migration = 0;    //!< particles moving to a new owner
  long long ghostBuild = 0;   //!< ghost copies sent when the halo is rebuilt
  long long haloRefresh = 0;  //!< ghost field refreshes
};

//! Compiled for Dim = 2 and 3.
template <int Dim>
class DistributedParticles {
 public:
  //! Collective. all: every particle of the case, the same on every rank, with global ids 0..N-1.
  //! Each rank keeps an even block of ids, the ranks partition them, migrate and build ghosts.
  DistributedParticles(const ParticleSet<Dim>& all, Teuchos::RCP<const Comm> comm, const DistributionOptions& options);
  //! Collective: restores a distribution saved on as many ranks (a checkpoint): all as above, owner
  //! the rank that owned each particle of all, decomposition the boxes then in force. Each rank keeps
  //! its particles, sorted by global id as redistribute() leaves them, and builds its ghosts; no
  //! particle moves, so the next redistribute() does what it would have done in the saved run.
  //! Throws std::invalid_argument on every rank if the decomposition's rank count or an owner does
  //! not fit comm.
  DistributedParticles(const ParticleSet<Dim>& all, const std::vector<int>& owner, Decomposition decomposition,
                       Teuchos::RCP<const Comm> comm, const DistributionOptions& options);

  //! Collective: repartitions when the imbalance exceeds the threshold, migrates particles that
  //! left their rank's box, rebuilds ghosts and halo. Invalidates earlier ghost indices.
  RedistributionReport redistribute();

  ParticleSet<Dim>& particles() { return particles_; }
  const ParticleSet<Dim>& particles() const { return particles_; }
  const Halo& halo() const { return halo_; }
  const Decomposition& decomposition() const { return decomposition_; }
  const DistributionOptions& options() const { return options_; }
  Teuchos::RCP<const Comm> comm() const { return comm_; }
  long long globalCount() const { return globalCount_; }
  CommunicationVolume communicationVolume() const;
  //! Counts volume as already sent by this rank (a restarted run's share of the run before it).
  void addCommunicationVolume(const CommunicationVolume& volume);

  //! Collective: this rank's share of the particles in global-id order, as contiguous blocks of
  //! ids (rank 0 the lowest), for output whose layout must not depend on the rank count.
  //! With owners given, (*owners)[k] is the rank that owns row k of the block.
  HostParticles<Dim> ownedInGlobalIdOrder(std::vector<int>* owners = nullptr) const;

  //! Collective: throws std::runtime_error on every rank unless the owned particles hold every
  //! global id 0..N-1 exactly once (no particle lost or duplicated).
  void checkGlobalIds() const;

 private:
  //! Checks that all's global ids are 0..N-1, each once (the same on every rank).
  void checkInitialIds(const ParticleSet<Dim>& all) const;
  void migrate(RedistributionReport& report);
  void buildGhosts(RedistributionReport& report);

  Teuchos::RCP<const Comm> comm_;
  DistributionOptions options_;
  Decomposition decomposition_;
  ParticleSet<Dim> particles_;
  Halo halo_;
  long long globalCount_ = 0;
  CommunicationVolume volume_;
};

}  // namespace trimps
