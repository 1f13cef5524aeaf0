//! \file Halo.cpp
#include "trimps/distribution/Halo.hpp"

namespace trimps {

static_assert(Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemorySpace>::accessible,
              "Halo packs particle fields on the host");

Halo::Halo(Teuchos::RCP<const Comm> comm, const std::vector<long long>& ownedIds,
           const std::vector<long long>& ghostIds, const std::vector<int>& ghostOwners)
    : comm_(comm), numOwned_(static_cast<int>(ownedIds.size())), ghostOwner_(ghostOwners) {
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  std::vector<long long> overlapIds(ownedIds);
  overlapIds.insert(overlapIds.end(), ghostIds.begin(), ghostIds.end());
  ownedMap_ = Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const long long>(ownedIds), 0, comm));
  overlapMap_ = Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const long long>(overlapIds), 0, comm));
  Teuchos::Array<int> remoteOwners(ghostOwners.begin(), ghostOwners.end());
  importer_ = Teuchos::rcp(new Import(ownedMap_, overlapMap_, remoteOwners));
}

template <class Pack, class Unpack>
void Halo::exchange(int columns, Pack&& pack, Unpack&& unpack) const {
  auto& buffer = buffers_[columns];
  if (buffer.first.is_null()) {
    buffer.first = Teuchos::rcp(new MultiVector(ownedMap_, columns, false));
    buffer.second = Teuchos::rcp(new MultiVector(overlapMap_, columns, false));
  }
  {
    auto source = buffer.first->getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (int i = 0; i < numOwned_; ++i) pack(source, i);
  }
  buffer.second->doImport(*buffer.first, *importer_, Tpetra::INSERT);
  auto target = buffer.second->getLocalViewHost(Tpetra::Access::ReadOnly);
  const int total = numOwned_ + numGhosts();
  for (int i = numOwned_; i < total; ++i) unpack(target, i);
  bytesSent_ += static_cast<long long>(importer_->getNumExportIDs()) * columns * static_cast<long long>(sizeof(double));
}

void Halo::refresh(const ScalarView& field) const {
  exchange(
      1, [&](auto& s, int i) { s(i, 0) = field(i); }, [&](auto& t, int i) { field(i) = t(i, 0); });
}

void Halo::refresh(const IntView& field) const {
  exchange(
      1, [&](auto& s, int i) { s(i, 0) = static_cast<double>(field(i)); },
      [&](auto& t, int i) { field(i) = static_cast<int>(t(i, 0)); });
}

template <int Dim>
void Halo::refresh(const VectorView<Dim>& field) const {
  exchange(
      Dim,
      [&](auto& s, int i) {
        for (int d = 0; d < Dim; ++d) s(i, d) = field(i, d);
      },
      [&](auto& t, int i) {
        for (int d = 0; d < Dim; ++d) field(i, d) = t(i, d);
      });
}

template <int Dim>
void Halo::refresh(const VectorView<Dim>& first, const VectorView<Dim>& second) const {
  exchange(
      2 * Dim,
      [&](auto& s, int i) {
        for (int d = 0; d < Dim; ++d) {
          s(i, d) = first(i, d);
          s(i, Dim + d) = second(i, d);
        }
      },
      [&](auto& t, int i) {
        for (int d = 0; d < Dim; ++d) {
          first(i, d) = t(i, d);
          second(i, d) = t(i, Dim + d);
        }
      });
}

template void Halo::refresh(const VectorView<2>&) const;
template void Halo::refresh(const VectorView<3>&) const;
template void Halo::refresh(const VectorView<2>&, const VectorView<2>&) const;
template void Halo::refresh(const VectorView<3>&, const VectorView<3>&) const;

}  // namespace trimps
