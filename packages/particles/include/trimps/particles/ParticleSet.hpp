//! \file ParticleSet.hpp
//! The particle set: one Kokkos View per field (structure of arrays).
#pragma once

#include <string>

#include "trimps/particles/Types.hpp"

namespace trimps {

//! All particle fields, indexed by local particle index 0..size()-1: the particles this rank owns
//! first (0..numOwned-1), then ghost copies of other ranks' particles (numOwned..size()-1), whose
//! fields are refreshed by the distribution layer's halo exchange. On one rank, or before the
//! particles are distributed, every particle is owned. Dim: 2 or 3.
template <int Dim>
struct ParticleSet {
  static constexpr int dimension = Dim;
  VectorView<Dim> position;  //!< r [m]
  VectorView<Dim> velocity;  //!< u [m/s]
  ScalarView pressure;       //!< p [Pa]
  ScalarView numberDensity;  //!< n (number density radius), dimensionless
  IntView kind;              //!< ParticleKind code
  IntView freeSurface;       //!< 0 interior; 1 on the free surface with p = 0; 2 on it with the space potential
  GlobalIdView globalId;     //!< unique, stable id (the order of the case's particle generation)
  int numOwned = 0;          //!< owned particles come first; the rest are ghosts

  ParticleSet() = default;
  //! Allocates every field for n particles, zero-initialised, all owned.
  explicit ParticleSet(int n);

  int size() const { return static_cast<int>(position.extent(0)); }
  int numGhosts() const { return size() - numOwned; }
};

//! Host mirror of a particle set, for set-up, probes and output.
template <int Dim>
struct HostParticles {
  static constexpr int dimension = Dim;
  typename VectorView<Dim>::HostMirror position;
  typename VectorView<Dim>::HostMirror velocity;
  ScalarView::HostMirror pressure;
  ScalarView::HostMirror numberDensity;
  IntView::HostMirror kind;
  IntView::HostMirror freeSurface;
  GlobalIdView::HostMirror globalId;

  HostParticles() = default;
  //! Allocates every field for n particles on the host, zero-initialised (set-up, tests, output).
  explicit HostParticles(int n);

  int size() const { return static_cast<int>(position.extent(0)); }
};

//! Copies every field to the host.
template <int Dim>
HostParticles<Dim> copyToHost(const ParticleSet<Dim>& particles);

//! Counts of each kind (index by kindCode).
struct KindCounts {
  long long fluid = 0, wall = 0, dummy = 0;
  long long total() const { return fluid + wall + dummy; }
};
//! Counts of the owned particles on this rank.
template <int Dim>
KindCounts countKinds(const ParticleSet<Dim>& particles);

const char* kindName(int kind);

}  // namespace trimps
