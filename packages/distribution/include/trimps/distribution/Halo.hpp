//! \file Halo.hpp
//! Ghost refresh: the owned particles of a rank as a Tpetra Map of global ids, the owned-then-ghost
//! particles as an overlapping Map, and the Tpetra Import between them. A refresh copies the
//! owners' values of some fields into the ghost slots (local indices numOwned..size()-1).
#pragma once

#include <map>
#include <vector>

#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include "trimps/distribution/Collective.hpp"
#include "trimps/particles/Types.hpp"

namespace trimps {

class Halo {
 public:
  using Map = Tpetra::Map<>;
  using Import = Tpetra::Import<>;
  using MultiVector = Tpetra::MultiVector<double>;

  Halo() = default;

  //! Collective. ownedIds: global ids of the owned particles in local order; ghostIds and
  //! ghostOwners: global id and owning rank of each ghost, in local order after the owned ones.
  //! The owners are known, so the Import is built without a directory lookup.
  Halo(Teuchos::RCP<const Comm> comm, const std::vector<long long>& ownedIds, const std::vector<long long>& ghostIds,
       const std::vector<int>& ghostOwners);

  int numOwned() const { return numOwned_; }
  int numGhosts() const { return static_cast<int>(ghostOwner_.size()); }
  //! Owning rank of ghost g (local index numOwned() + g).
  int ghostOwner(int g) const { return ghostOwner_[g]; }
  const std::vector<int>& ghostOwners() const { return ghostOwner_; }

  //! Collective: ghosts get their owners' values (owned entries are left as they are).
  void refresh(const ScalarView& field) const;
  void refresh(const IntView& field) const;
  template <int Dim>
  void refresh(const VectorView<Dim>& field) const;
  //! Two vector fields in one message (position and velocity after a move).
  template <int Dim>
  void refresh(const VectorView<Dim>& first, const VectorView<Dim>& second) const;

  Teuchos::RCP<const Comm> comm() const { return comm_; }
  Teuchos::RCP<const Map> ownedMap() const { return ownedMap_; }
  Teuchos::RCP<const Map> overlapMap() const { return overlapMap_; }
  Teuchos::RCP<const Import> importer() const { return importer_; }

  //! Bytes this rank has sent in refreshes so far.
  long long bytesSent() const { return bytesSent_; }

 private:
  template <class Pack, class Unpack>
  void exchange(int columns, Pack&& pack, Unpack&& unpack) const;

  Teuchos::RCP<const Comm> comm_;
  int numOwned_ = 0;
  std::vector<int> ghostOwner_;
  Teuchos::RCP<const Map> ownedMap_, overlapMap_;
  Teuchos::RCP<const Import> importer_;
  // Source and target vectors per column count, kept between refreshes.
  mutable std::map<int, std::pair<Teuchos::RCP<MultiVector>, Teuchos::RCP<MultiVector>>> buffers_;
  mutable long long bytesSent_ = 0;
};

}  // namespace trimps
