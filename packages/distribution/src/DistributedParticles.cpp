//! \file DistributedParticles.cpp
//! Migration and ghost construction send whole particles as packed records through a
//! Tpetra::Distributor; ghost refreshes go through the Halo's Tpetra::Import.
#include "trimps/distribution/DistributedParticles.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <Tpetra_Distributor.hpp>
#include <Tpetra_Export.hpp>

namespace trimps {

static_assert(Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemorySpace>::accessible,
              "DistributedParticles packs particle fields on the host");

namespace {

//! One particle as it travels between ranks: every field, plus the rank that sent it. Integers are
//! exact in a double up to 2^53.
template <int Dim>
struct Record {
  double position[Dim], velocity[Dim], pressure, numberDensity;
  int kind, freeSurface;
  long long id;
  int sender;
  //! Packed as position, velocity, pressure, number density, kind, free surface, id, sender.
  static constexpr size_t values = 2 * Dim + 6;
};

template <int Dim>
Record<Dim> recordOf(const ParticleSet<Dim>& p, int i, int sender) {
  Record<Dim> r;
  for (int d = 0; d < Dim; ++d) {
    r.position[d] = p.position(i, d);
    r.velocity[d] = p.velocity(i, d);
  }
  r.pressure = p.pressure(i);
  r.numberDensity = p.numberDensity(i);
  r.kind = p.kind(i);
  r.freeSurface = p.freeSurface(i);
  r.id = p.globalId(i);
  r.sender = sender;
  return r;
}

template <int Dim>
void pack(const Record<Dim>& r, double* out) {
  for (int d = 0; d < Dim; ++d) {
    out[d] = r.position[d];
    out[Dim + d] = r.velocity[d];
  }
  double* rest = out + 2 * Dim;
  rest[0] = r.pressure;
  rest[1] = r.numberDensity;
  rest[2] = r.kind;
  rest[3] = r.freeSurface;
  rest[4] = static_cast<double>(r.id);
  rest[5] = r.sender;
}

template <int Dim>
Record<Dim> unpack(const double* in) {
  Record<Dim> r;
  for (int d = 0; d < Dim; ++d) {
    r.position[d] = in[d];
    r.velocity[d] = in[Dim + d];
  }
  const double* rest = in + 2 * Dim;
  r.pressure = rest[0];
  r.numberDensity = rest[1];
  r.kind = static_cast<int>(rest[2]);
  r.freeSurface = static_cast<int>(rest[3]);
  r.id = static_cast<long long>(rest[4]);
  r.sender = static_cast<int>(rest[5]);
  return r;
}

template <int Dim>
void store(const Record<Dim>& r, ParticleSet<Dim>& p, int i) {
  for (int d = 0; d < Dim; ++d) {
    p.position(i, d) = r.position[d];
    p.velocity(i, d) = r.velocity[d];
  }
  p.pressure(i) = r.pressure;
  p.numberDensity(i) = r.numberDensity;
  p.kind(i) = r.kind;
  p.freeSurface(i) = r.freeSurface;
  p.globalId(i) = r.id;
}

//! Sends each record to its destination rank; returns the records received (in no particular
//! order) and adds the bytes sent to volume.
template <int Dim>
std::vector<Record<Dim>> sendRecords(const Comm& comm, const std::vector<std::pair<int, Record<Dim>>>& outgoing,
                                     long long& volume) {
  constexpr size_t valuesPerRecord = Record<Dim>::values;
  std::vector<int> destinations;
  std::vector<double> exports;
  destinations.reserve(outgoing.size());
  exports.reserve(outgoing.size() * valuesPerRecord);
  for (const auto& [rank, record] : outgoing) {
    destinations.push_back(rank);
    exports.resize(exports.size() + valuesPerRecord);
    pack(record, exports.data() + exports.size() - valuesPerRecord);
  }
  Tpetra::Distributor distributor(Teuchos::rcpFromRef(comm));
  const size_t numImports = distributor.createFromSends(Teuchos::ArrayView<const int>(destinations));
  std::vector<double> imports(numImports * valuesPerRecord);
  distributor.doPostsAndWaits(Teuchos::ArrayView<const double>(exports), valuesPerRecord,
                              Teuchos::ArrayView<double>(imports));
  volume += static_cast<long long>(exports.size() * sizeof(double));
  std::vector<Record<Dim>> received(numImports);
  for (size_t k = 0; k < numImports; ++k) received[k] = unpack<Dim>(imports.data() + k * valuesPerRecord);
  return received;
}

}  // namespace

template <int Dim>
void DistributedParticles<Dim>::checkInitialIds(const ParticleSet<Dim>& all) const {
  // Every rank holds the same set, so this check fails on all of them together.
  const int n = all.size();
  std::vector<char> seen(n, 0);
  for (int i = 0; i < n; ++i) {
    const long long id = all.globalId(i);
    if (id < 0 || id >= n || seen[id]) {
      std::ostringstream msg;
      msg << "DistributedParticles: global ids must be 0.." << n - 1 << ", each once; particle " << i << " has " << id;
      throw std::invalid_argument(msg.str());
    }
    seen[id] = 1;
  }
}

template <int Dim>
DistributedParticles<Dim>::DistributedParticles(const ParticleSet<Dim>& all, Teuchos::RCP<const Comm> comm,
                                                const DistributionOptions& options)
    : comm_(comm), options_(options) {
  const int n = all.size();
  globalCount_ = n;
  if (!(options_.haloWidth > 0.0)) throw std::invalid_argument("DistributedParticles: halo width must be positive");
  checkInitialIds(all);
  // Start from an even block of ids per rank, then partition that by coordinates.
  const int ranks = comm_->getSize(), rank = comm_->getRank();
  const long long first = static_cast<long long>(n) * rank / ranks;
  const long long last = static_cast<long long>(n) * (rank + 1) / ranks;
  std::vector<int> mine;
  for (int i = 0; i < n; ++i)
    if (all.globalId(i) >= first && all.globalId(i) < last) mine.push_back(i);
  std::sort(mine.begin(), mine.end(), [&](int a, int b) { return all.globalId(a) < all.globalId(b); });
  particles_ = ParticleSet<Dim>(static_cast<int>(mine.size()));
  for (size_t k = 0; k < mine.size(); ++k) store(recordOf(all, mine[k], rank), particles_, static_cast<int>(k));

  RedistributionReport report;
  decomposition_ = Decomposition::partition(particles_, options_.weights, *comm_);
  migrate(report);
  buildGhosts(report);
}

template <int Dim>
DistributedParticles<Dim>::DistributedParticles(const ParticleSet<Dim>& all, const std::vector<int>& owner,
                                                Decomposition decomposition, Teuchos::RCP<const Comm> comm,
                                                const DistributionOptions& options)
    : comm_(comm), options_(options), decomposition_(std::move(decomposition)) {
  const int n = all.size(), ranks = comm_->getSize(), rank = comm_->getRank();
  globalCount_ = n;
  if (!(options_.haloWidth > 0.0)) throw std::invalid_argument("DistributedParticles: halo width must be positive");
  if (decomposition_.numRanks() != ranks || static_cast<int>(owner.size()) != n) {
    throw std::invalid_argument("DistributedParticles: a saved distribution of " +
                                std::to_string(decomposition_.numRanks()) + " ranks and " +
                                std::to_string(owner.size()) + " owners cannot be restored on " +
                                std::to_string(ranks) + " ranks for " + std::to_string(n) + " particles");
  }
  checkInitialIds(all);
  std::vector<int> mine;
  for (int i = 0; i < n; ++i) {
    if (owner[i] < 0 || owner[i] >= ranks) {
      throw std::invalid_argument("DistributedParticles: particle " + std::to_string(all.globalId(i)) + " has owner " +
                                  std::to_string(owner[i]));
    }
    if (owner[i] == rank) mine.push_back(i);
  }
  std::sort(mine.begin(), mine.end(), [&](int a, int b) { return all.globalId(a) < all.globalId(b); });
  particles_ = ParticleSet<Dim>(static_cast<int>(mine.size()));
  for (size_t k = 0; k < mine.size(); ++k) store(recordOf(all, mine[k], rank), particles_, static_cast<int>(k));
  RedistributionReport report;
  buildGhosts(report);
}

template <int Dim>
RedistributionReport DistributedParticles<Dim>::redistribute() {
  RedistributionReport report;
  migrate(report);
  report.imbalance = loadImbalance(particles_, options_.weights, *comm_);
  if (report.imbalance > options_.imbalanceThreshold) {
    decomposition_ = Decomposition::partition(particles_, options_.weights, *comm_);
    migrate(report);
    report.rebalanced = true;
    report.imbalance = loadImbalance(particles_, options_.weights, *comm_);
  }
  buildGhosts(report);
#ifndef NDEBUG
  checkGlobalIds();
#endif
  return report;
}

template <int Dim>
void DistributedParticles<Dim>::migrate(RedistributionReport& report) {
  const int rank = comm_->getRank();
  const int numOwned = particles_.numOwned;
  std::vector<Record<Dim>> kept;
  std::vector<std::pair<int, Record<Dim>>> leaving;
  kept.reserve(numOwned);
  for (int i = 0; i < numOwned; ++i) {
    const int owner = decomposition_.ownerOf(vectorAt(particles_.position, i), rank);
    if (owner == rank) kept.push_back(recordOf(particles_, i, rank));
    else leaving.emplace_back(owner, recordOf(particles_, i, rank));
  }
  report.migrated += globalSum(*comm_, static_cast<long long>(leaving.size()));
  if (comm_->getSize() > 1) {
    std::stable_sort(leaving.begin(), leaving.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    const auto arrived = sendRecords(*comm_, leaving, volume_.migration);
    kept.insert(kept.end(), arrived.begin(), arrived.end());
  }
  std::sort(kept.begin(), kept.end(), [](const Record<Dim>& a, const Record<Dim>& b) { return a.id < b.id; });
  ParticleSet<Dim> owned(static_cast<int>(kept.size()));
  for (size_t k = 0; k < kept.size(); ++k) store(kept[k], owned, static_cast<int>(k));
  particles_ = owned;
}

template <int Dim>
void DistributedParticles<Dim>::buildGhosts(RedistributionReport& report) {
  const int rank = comm_->getRank(), ranks = comm_->getSize();
  const int numOwned = particles_.numOwned;
  std::vector<Record<Dim>> ghosts;
  if (ranks > 1) {
    std::vector<std::pair<int, Record<Dim>>> copies;
    const Box& mine = decomposition_.boxes()[rank];
    for (int q = 0; q < ranks; ++q) {
      const Box& box = decomposition_.boxes()[q];
      // Owned particles lie in this rank's box: only ranks whose box comes within the halo width
      // of it can need any of them (on many ranks, the few neighbouring boxes).
      if (q == rank || !(box.distance(mine) < options_.haloWidth)) continue;
      for (int i = 0; i < numOwned; ++i) {
        double point[Box::axes] = {0.0, 0.0, 0.0};
        for (int d = 0; d < Dim; ++d) point[d] = particles_.position(i, d);
        if (box.distance(point) < options_.haloWidth) copies.emplace_back(q, recordOf(particles_, i, rank));
      }
    }
    ghosts = sendRecords(*comm_, copies, volume_.ghostBuild);
    std::sort(ghosts.begin(), ghosts.end(), [](const Record<Dim>& a, const Record<Dim>& b) {
      return a.sender != b.sender ? a.sender < b.sender : a.id < b.id;
    });
  }
  report.ghosts += globalSum(*comm_, static_cast<long long>(ghosts.size()));

  ParticleSet<Dim> local(numOwned + static_cast<int>(ghosts.size()));
  local.numOwned = numOwned;
  std::vector<long long> ownedIds(numOwned), ghostIds(ghosts.size());
  std::vector<int> ghostOwners(ghosts.size());
  for (int i = 0; i < numOwned; ++i) {
    store(recordOf(particles_, i, rank), local, i);
    ownedIds[i] = particles_.globalId(i);
  }
  for (size_t g = 0; g < ghosts.size(); ++g) {
    store(ghosts[g], local, numOwned + static_cast<int>(g));
    ghostIds[g] = ghosts[g].id;
    ghostOwners[g] = ghosts[g].sender;
  }
  particles_ = local;
  volume_.haloRefresh += halo_.bytesSent();
  halo_ = Halo(comm_, ownedIds, ghostIds, ghostOwners);
}

template <int Dim>
void DistributedParticles<Dim>::addCommunicationVolume(const CommunicationVolume& volume) {
  volume_.migration += volume.migration;
  volume_.ghostBuild += volume.ghostBuild;
  volume_.haloRefresh += volume.haloRefresh;
}

template <int Dim>
CommunicationVolume DistributedParticles<Dim>::communicationVolume() const {
  CommunicationVolume v = volume_;
  v.haloRefresh += halo_.bytesSent();
  return v;
}

template <int Dim>
HostParticles<Dim> DistributedParticles<Dim>::ownedInGlobalIdOrder(std::vector<int>* owners) const {
  using MultiVector = Tpetra::MultiVector<double>;
  const auto blocks = Teuchos::rcp(new Tpetra::Map<>(static_cast<Tpetra::global_size_t>(globalCount_), 0, comm_));
  const auto& owned = halo_.ownedMap();
  // Every field of a record, its sender (the owner) included only when asked for.
  constexpr size_t valuesPerRecord = Record<Dim>::values;
  const int columns = owners ? static_cast<int>(valuesPerRecord) : static_cast<int>(valuesPerRecord) - 1;
  const int rank = comm_->getRank();
  MultiVector source(owned, columns, false), target(blocks, columns, false);
  {
    auto s = source.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (int i = 0; i < particles_.numOwned; ++i) {
      double values[valuesPerRecord];
      pack(recordOf(particles_, i, rank), values);
      for (int c = 0; c < columns; ++c) s(i, c) = values[c];
    }
  }
  Tpetra::Export<> exporter(owned, blocks);
  target.doExport(source, exporter, Tpetra::INSERT);
  const int n = static_cast<int>(blocks->getNodeNumElements());
  ParticleSet<Dim> block(n);
  if (owners) owners->assign(n, 0);
  auto t = target.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (int i = 0; i < n; ++i) {
    double values[valuesPerRecord] = {};
    for (int c = 0; c < columns; ++c) values[c] = t(i, c);
    const Record<Dim> record = unpack<Dim>(values);
    store(record, block, i);
    if (owners) (*owners)[i] = record.sender;
  }
  return copyToHost(block);
}

template <int Dim>
void DistributedParticles<Dim>::checkGlobalIds() const {
  std::ostringstream problem;
  const long long total = globalSum(*comm_, static_cast<long long>(particles_.numOwned));
  long long lowest = globalCount_, highest = -1;
  bool sorted = true;  // owned particles are kept in increasing id order, so a local duplicate is adjacent
  for (int i = 0; i < particles_.numOwned; ++i) {
    if (i > 0 && particles_.globalId(i) <= particles_.globalId(i - 1)) sorted = false;
    lowest = std::min(lowest, particles_.globalId(i));
    highest = std::max(highest, particles_.globalId(i));
  }
  lowest = -globalMaximum(*comm_, -lowest);
  highest = globalMaximum(*comm_, highest);
  // Unique ids in [0, N) with N of them in total: none lost, none duplicated.
  const bool unique = !anyRank(*comm_, !sorted) && halo_.ownedMap()->isOneToOne();
  if (total != globalCount_ || lowest < 0 || highest >= globalCount_ || !unique) {
    problem << "DistributedParticles: particle ids corrupted: " << total << " owned particles for " << globalCount_
            << " ids, ids in [" << lowest << ", " << highest << "]" << (unique ? "" : ", some id owned twice");
    throw std::runtime_error(problem.str());
  }
}

template class DistributedParticles<2>;
template class DistributedParticles<3>;

}  // namespace trimps
