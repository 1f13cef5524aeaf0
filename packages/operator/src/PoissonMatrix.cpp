//! \file PoissonMatrix.cpp
//! Count, scan, fill: row lengths from the neighbour list, a scan to row pointers, a fill of sorted
//! rows, handed to Tpetra as a local matrix with its maps and importer (no row-by-row inserts and
//! no directory lookup: the halo knows who owns each ghost).
#include "trimps/operator/PoissonMatrix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <Teuchos_CommHelpers.hpp>

#include "trimps/distribution/Collective.hpp"
#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

// Numbering and the isolated-cluster search walk the particles on the host.
static_assert(Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemorySpace>::accessible,
              "PoissonSystem needs host-accessible particle views");

template <int Dim>
void PoissonSystem::updateParticlesWithoutUnknown(const ParticleSet<Dim>& particles) {
  // The set changes only when particles are added or change kind, which a run never does: check it
  // (one reduction) and gather it anew only then.
  std::vector<long long> mine;
  for (int i = 0; i < particles.numOwned; ++i)
    if (!carriesPressure(particles.kind(i))) mine.push_back(particles.globalId(i));
  const long long total = globalSum(*comm_, static_cast<long long>(mine.size()));
  bool known = total == static_cast<long long>(withoutUnknown_.size());
  for (size_t k = 0; known && k < mine.size(); ++k)
    known = std::binary_search(withoutUnknown_.begin(), withoutUnknown_.end(), mine[k]);
  if (!anyRank(*comm_, !known)) return;
  const int ranks = comm_->getSize();
  const int count = static_cast<int>(mine.size());
  std::vector<int> counts(ranks);
  Teuchos::gatherAll(*comm_, 1, &count, ranks, counts.data());
  const int largest = *std::max_element(counts.begin(), counts.end());
  std::vector<long long> padded(largest, -1), all(static_cast<size_t>(largest) * ranks);
  std::copy(mine.begin(), mine.end(), padded.begin());
  Teuchos::gatherAll(*comm_, largest, padded.data(), largest * ranks, all.data());
  withoutUnknown_.clear();
  for (long long id : all)
    if (id >= 0) withoutUnknown_.push_back(id);
  std::sort(withoutUnknown_.begin(), withoutUnknown_.end());
}

template <int Dim>
void PoissonSystem::numberUnknowns(const ParticleSet<Dim>& particles, const Halo& halo) {
  const int n = particles.size();
  const int numOwned = particles.numOwned;
  if (halo.numOwned() != numOwned || halo.numGhosts() != particles.numGhosts())
    throw std::invalid_argument("PoissonSystem::assemble: the halo does not describe these particles");
  updateParticlesWithoutUnknown(particles);
  // Last step's matrix and vectors go first: nobody needs them now (a hierarchy built on the matrix
  // keeps its own reference), and the new ones need not sit next to them.
  matrix_ = Teuchos::null;
  importer_ = Teuchos::null;
  columnMap_ = Teuchos::null;
  rightHandSide_ = solution_ = Teuchos::null;
  coordinates_ = Teuchos::null;
  // A particle's global index is its global id minus the particles without an unknown below it:
  // 0..N-1 over all ranks with no gaps (Amesos2's direct solves go wrong on gaps, see
  // PressureSolverTest), and the same for the whole run wherever the particle is owned, so that a
  // preconditioner built for an earlier step's rows still fits after particles change owner.
  const std::vector<long long>& without = withoutUnknown_;
  auto globalIndexOf = [&without](long long id) {
    return static_cast<GlobalOrdinal>(id - (std::lower_bound(without.begin(), without.end(), id) - without.begin()));
  };
  unknownOfParticle_ =
      IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "trimps::PoissonSystem::unknownOfParticle"), n);
  dirichlet_ = IntView("trimps::PoissonSystem::dirichlet", n);
  Teuchos::Array<int> ghostOwners;
  std::vector<int> particleOf;
  std::vector<GlobalOrdinal> ids;
  numRows_ = 0;
  for (int i = 0; i < n; ++i) {
    if (!carriesPressure(particles.kind(i))) {
      unknownOfParticle_(i) = -1;
      continue;
    }
    unknownOfParticle_(i) = static_cast<int>(particleOf.size());
    particleOf.push_back(i);
    ids.push_back(globalIndexOf(particles.globalId(i)));
    if (i < numOwned) numRows_ = static_cast<int>(particleOf.size());  // owned unknowns come first
    else ghostOwners.push_back(halo.ghostOwner(i - numOwned));
  }
  numColumns_ = static_cast<int>(particleOf.size());
  particleOfUnknown_ =
      IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "trimps::PoissonSystem::particleOfUnknown"), numColumns_);
  for (int u = 0; u < numColumns_; ++u) particleOfUnknown_(u) = particleOf[u];

  const long long numUnknowns = globalSum(*comm_, static_cast<long long>(numRows_));
  bool valid = true;
  for (int u = 0; u < numColumns_; ++u) valid = valid && ids[u] >= 0 && ids[u] < numUnknowns;
  if (anyRank(*comm_, !valid))
    throw std::invalid_argument("PoissonSystem::assemble: particle global ids must be 0..n-1, each once");

  // The rows stay the same object while no particle changes owner: the solver recognises its
  // preconditioner's rows without comparing them.
  const std::vector<GlobalOrdinal> rowIds(ids.begin(), ids.begin() + numRows_);
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  if (anyRank(*comm_, rowMap_.is_null() || rowIds != rowIds_)) {
    rowMap_ =
        Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const GlobalOrdinal>(rowIds.data(), numRows_), 0, comm_));
    rowIds_ = rowIds;
  }
  columnMap_ =
      Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const GlobalOrdinal>(ids.data(), numColumns_), 0, comm_));
  importer_ = Teuchos::rcp(new Import(rowMap_, columnMap_, ghostOwners));
  numUnknowns_ = numUnknowns;
  rightHandSide_ = Teuchos::rcp(new Vector(rowMap_));
  solution_ = Teuchos::rcp(new Vector(rowMap_));
  coordinates_ = Teuchos::rcp(new MultiVector(rowMap_, Dim));
}

template <int Dim>
void PoissonSystem::markIsolatedClusters(const CellList<Dim>& neighbors, const ParticleSet<Dim>& particles,
                                         double radius, AssemblyReport& report) {
  // Union-find over the local graph of non-Dirichlet unknowns (edges seen from the owned rows), then
  // label propagation across ranks: a cluster's label is the smallest global id in it, and it is
  // grounded when a member has a Dirichlet neighbour. Ghost columns import the label and flag of
  // their owner's local cluster until nothing changes on any rank.
  const int numColumns = numColumns_;
  std::vector<int> parent(numColumns);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&parent](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  const IntView& kind = particles.kind;
  std::vector<char> touchesDirichlet(numColumns, 0);
  for (int u = 0; u < numRows_; ++u) {
    const int i = particleOfUnknown_(u);
    if (dirichlet_(i)) continue;
    if (particles.freeSurface(i) == surfaceSpacePotential) touchesDirichlet[u] = 1;  // its empty side is at p = 0
    neighbors.forEachNeighbor(i, radius, [&](int j, const auto&, double) {
      if (!carriesPressure(kind(j))) return;
      if (dirichlet_(j)) {
        touchesDirichlet[u] = 1;
      } else {
        const int a = root(u), b = root(unknownOfParticle_(j));
        if (a != b) parent[a < b ? b : a] = a < b ? a : b;
      }
    });
  }
  std::vector<long long> label(numColumns, std::numeric_limits<long long>::max());
  std::vector<char> grounded(numColumns, 0);
  for (int u = 0; u < numColumns; ++u) {
    const int i = particleOfUnknown_(u);
    if (dirichlet_(i)) continue;
    const int r = root(u);
    label[r] = std::min(label[r], static_cast<long long>(particles.globalId(i)));
    if (touchesDirichlet[u]) grounded[r] = 1;
  }
  MultiVector rowValues(rowMap_, 2, false), columnValues(columnMap_, 2, false);
  for (;;) {
    ++report.clusterRounds;
    {
      auto v = rowValues.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (int u = 0; u < numRows_; ++u) {
        const int i = particleOfUnknown_(u);
        const bool fixed = dirichlet_(i);
        v(u, 0) = fixed ? static_cast<double>(particles.globalId(i)) : static_cast<double>(label[root(u)]);
        v(u, 1) = fixed ? 1.0 : grounded[root(u)];
      }
    }
    columnValues.doImport(rowValues, *importer_, Tpetra::INSERT);
    bool changed = false;
    auto v = columnValues.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (int u = numRows_; u < numColumns; ++u) {
      if (dirichlet_(particleOfUnknown_(u))) continue;
      const int r = root(u);
      const auto theirs = static_cast<long long>(v(u, 0));
      if (theirs < label[r]) {
        label[r] = theirs;
        changed = true;
      }
      if (v(u, 1) != 0.0 && !grounded[r]) {
        grounded[r] = 1;
        changed = true;
      }
    }
    if (!anyRank(*comm_, changed)) break;
  }
  long long isolated = 0, clusters = 0;
  for (int u = 0; u < numColumns; ++u) {
    const int i = particleOfUnknown_(u);
    if (dirichlet_(i) || grounded[root(u)]) continue;
    if (u < numRows_) {
      ++isolated;
      if (particles.globalId(i) == label[root(u)]) ++clusters;
    }
    dirichlet_(i) = 1;  // ghosts too: their owner reaches the same verdict
  }
  report.isolatedParticles = globalSum(*comm_, isolated);
  report.isolatedClusters = globalSum(*comm_, clusters);
}

template <int Dim>
AssemblyReport PoissonSystem::assemble(const CellList<Dim>& neighbors, const ParticleSet<Dim>& particles,
                                       const Halo& halo, const ScalarView& source, const MpsParameters& parameters,
                                       double dt, const PoissonScheme& scheme) {
  if (comm_.is_null()) comm_ = halo.comm();
  AssemblyReport report;
  numberUnknowns(particles, halo);
  const auto& kernel = parameters.laplacianKernel;
  const double radius = kernel.radius;
  // The coupling of a pair is factor * K(r): standard K = w (eq. 13's kernel), HL K = r_e / r^3.
  const bool higherOrder = scheme.laplacian == LaplacianModel::HigherOrder;
  const double laplacianFactor = higherOrder ? parameters.higherOrderLaplacianCoefficient / kernel.numberDensity
                                             : 2.0 * Dim / (kernel.lambda * kernel.numberDensity);
  const double compressibilityDiagonal = parameters.density * parameters.artificialCompressibility / (dt * dt);
  // Dirichlet rows get a diagonal of the size of an interior one, so the spectrum stays compact.
  const double latticeKernelSum = higherOrder ? kernel.higherOrderSum : kernel.numberDensity;
  const double dirichletDiagonal = laplacianFactor * latticeKernelSum;
  // Space potential: a surface particle marked 2 keeps its unknown. The empty side of its
  // neighbourhood holds virtual particles whose pressure falls linearly from p_i to 0 at the free
  // surface, half a spacing out along the outward normal: sum over them of K (p_v - p_i) =
  // -(p_i / (l0/2)) (first moment of K over the empty side), and that moment is the opposite of the
  // first moment over the particles present, m_i = sum_j K_ij r_ij (all kinds: behind a wall there is
  // no free surface), because a full neighbourhood's vanishes. So the row gets c |m_i| / (l0/2) on
  // its diagonal.
  const double halfSpacing = 0.5 * parameters.spacing;
  const IntView surfaceMark = particles.freeSurface;

  const IntView dirichlet = dirichlet_;
  const IntView kind = particles.kind;
  Kokkos::parallel_for(
      "trimps::PoissonMatrix::Dirichlet", RangePolicy(0, dirichlet.extent(0)),
      KOKKOS_LAMBDA(const int i) { dirichlet(i) = surfaceMark(i) == surfaceDirichlet ? 1 : 0; });
  if (!(parameters.artificialCompressibility > 0.0)) markIsolatedClusters(neighbors, particles, radius, report);

  const IntView particleOf = particleOfUnknown_;
  const IntView unknownOf = unknownOfParticle_;
  const int numRows = numRows_;

  // Count: one diagonal plus one entry per non-Dirichlet pressure neighbour.
  RowPointers rowPointers("trimps::PoissonSystem::rowPointers", numRows + 1);
  Kokkos::parallel_for(
      "trimps::PoissonMatrix::Count", RangePolicy(0, numRows), KOKKOS_LAMBDA(const int row) {
        const int i = particleOf(row);
        int entries = 1;
        if (!dirichlet(i)) {
          neighbors.forEachNeighbor(i, radius, [&](int j, const auto&, double) {
            if (carriesPressure(kind(j)) && !dirichlet(j)) ++entries;
          });
        }
        rowPointers(row + 1) = entries;
      });
  size_t totalEntries = 0;
  Kokkos::parallel_scan(
      "trimps::PoissonMatrix::Scan", RangePolicy(0, numRows),
      KOKKOS_LAMBDA(const int row, size_t& running, const bool final) {
        running += rowPointers(row + 1);
        if (final) rowPointers(row + 1) = running;
      },
      totalEntries);

  // Fill, then sort each row by local column index (the local-matrix constructor requires it).
  ColumnIndices columns(Kokkos::view_alloc(Kokkos::WithoutInitializing, "trimps::PoissonSystem::columns"),
                        totalEntries);
  MatrixValues values(Kokkos::view_alloc(Kokkos::WithoutInitializing, "trimps::PoissonSystem::values"), totalEntries);
  auto rhs = rightHandSide_->getLocalViewDevice(Tpetra::Access::OverwriteAll);
  auto coordinates = coordinates_->getLocalViewDevice(Tpetra::Access::OverwriteAll);
  const VectorView<Dim> position = neighbors.position();
  Kokkos::parallel_for(
      "trimps::PoissonMatrix::Fill", RangePolicy(0, numRows), KOKKOS_LAMBDA(const int row) {
        const int i = particleOf(row);
        for (int d = 0; d < Dim; ++d) coordinates(row, d) = position(i, d);
        const size_t begin = rowPointers(row);
        size_t next = begin + 1;
        columns(begin) = row;
        if (dirichlet(i)) {
          values(begin) = dirichletDiagonal;
          rhs(row, 0) = 0.0;
          return;
        }
        double diagonal = compressibilityDiagonal;
        // The first moment of K over every neighbour (space potential).
        SpaceVector<Dim> moment = SpaceVector<Dim>::zero();
        neighbors.forEachNeighbor(i, radius, [&](int j, const SpaceVector<Dim>& rij, double r) {
          const double k = higherOrder ? radius / (r * r * r) : weight(r, radius);
          for (int d = 0; d < Dim; ++d) moment[d] += k * rij[d];
          if (!carriesPressure(kind(j))) return;
          const double coupling = laplacianFactor * k;
          diagonal += coupling;
          if (dirichlet(j)) return;
          columns(next) = unknownOf(j);
          values(next) = -coupling;
          ++next;
        });
        if (surfaceMark(i) == surfaceSpacePotential)
          diagonal += laplacianFactor * std::sqrt(squaredNorm(moment)) / halfSpacing;
        values(begin) = diagonal;
        rhs(row, 0) = -source(i);
        for (size_t a = begin + 1; a < next; ++a) {  // insertion sort: rows hold a few dozen entries
          const int column = columns(a);
          const double value = values(a);
          size_t b = a;
          while (b > begin && columns(b - 1) > column) {
            columns(b) = columns(b - 1);
            values(b) = values(b - 1);
            --b;
          }
          columns(b) = column;
          values(b) = value;
        }
      });

  LocalMatrix local("trimps::PoissonSystem::A", numRows, numColumns_, totalEntries, values, rowPointers, columns);
  matrix_ = Teuchos::rcp(new CrsMatrix(local, rowMap_, columnMap_, rowMap_, rowMap_, importer_, Teuchos::null));

  long long dirichletCount = 0;
  Kokkos::parallel_reduce(
      "trimps::PoissonMatrix::CountDirichlet", RangePolicy(0, numRows),
      KOKKOS_LAMBDA(const int u, long long& c) { c += dirichlet(particleOf(u)); }, dirichletCount);
  report.dirichletUnknowns = globalSum(*comm_, dirichletCount);
  report.globalNonzeros = static_cast<long long>(matrix_->getGlobalNumEntries());
  return report;
}

template AssemblyReport PoissonSystem::assemble(const CellList<2>&, const ParticleSet<2>&, const Halo&,
                                                const ScalarView&, const MpsParameters&, double, const PoissonScheme&);
template AssemblyReport PoissonSystem::assemble(const CellList<3>&, const ParticleSet<3>&, const Halo&,
                                                const ScalarView&, const MpsParameters&, double, const PoissonScheme&);

void PoissonSystem::setInitialGuess(const ScalarView& pressure) {
  auto x = solution_->getLocalViewDevice(Tpetra::Access::OverwriteAll);
  const IntView particleOf = particleOfUnknown_;
  const IntView dirichlet = dirichlet_;
  Kokkos::parallel_for(
      "trimps::PoissonSystem::InitialGuess", RangePolicy(0, numRows_), KOKKOS_LAMBDA(const int row) {
        const int i = particleOf(row);
        x(row, 0) = dirichlet(i) ? 0.0 : pressure(i);
      });
}

void PoissonSystem::scatterSolution(const ScalarView& pressure) const {
  Vector columnSolution(columnMap_);
  columnSolution.doImport(*solution_, *matrix_->getGraph()->getImporter(), Tpetra::INSERT);
  auto x = columnSolution.getLocalViewDevice(Tpetra::Access::ReadOnly);
  const IntView unknownOf = unknownOfParticle_;
  const IntView dirichlet = dirichlet_;
  Kokkos::parallel_for(
      "trimps::PoissonSystem::ScatterSolution", RangePolicy(0, pressure.extent(0)), KOKKOS_LAMBDA(const int i) {
        const int u = unknownOf(i);
        pressure(i) = (u < 0 || dirichlet(i)) ? 0.0 : x(u, 0);
      });
}

}  // namespace trimps
