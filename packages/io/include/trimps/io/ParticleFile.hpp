//! \file ParticleFile.hpp
//! One HDF5 file of particles, written collectively by every rank through parallel HDF5: the file
//! of a snapshot (SnapshotWriter numbers them and indexes them for ParaView) and of a checkpoint
//! (which adds the owner of each particle and the run's state).
#pragma once

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>

#include <map>
#include <string>
#include <vector>

#include "trimps/particles/ParticleSet.hpp"

namespace trimps {

//! What a checkpoint stores beyond a snapshot's datasets.
struct ParticleFileExtras {
  //! When not null: per row of this rank's block (in its order), the rank owning that particle;
  //! written as the dataset /owner (N int32, by global id).
  const std::vector<int>* owner = nullptr;
  //! Byte strings written as 1-D uint8 datasets /<name>: the same on every rank (rank 0's are written).
  std::map<std::string, std::string> texts;
};

//! Collective: writes path (created or truncated) holding, one row per particle in increasing global
//! id, /coordinates (N x Dim double), /velocity (N x Dim double), /pressure and /number_density
//! (N double), /kind and /free_surface (N int32), /id (N int64), /connectivity (N int32, 0..N-1:
//! one vertex cell per particle for an XDMF topology), the file attribute "time", and the extras.
//! Nothing records when the file was written or how many ranks wrote it.
//! block holds this rank's particles, which are consecutive rows of the file: every global id on
//! rank r is smaller than every global id on rank r + 1 (empty blocks are skipped in that
//! comparison); within a block the rows need not be sorted. comm is a Teuchos::MpiComm or a
//! Teuchos::SerialComm. Returns the number of rows written.
//! Throws, on every rank: std::invalid_argument if time is not finite or differs between ranks, if
//! the blocks are not ordered by global id across ranks, or if the file would have more rows than
//! its int32 connectivity can number (nothing is written then); std::runtime_error naming the
//! file, the failing call and (on more than one rank) the lowest rank it failed on.
template <int Dim>
long long writeParticleFile(const std::string& path, const HostParticles<Dim>& block, double time,
                            const Teuchos::RCP<const Teuchos::Comm<int>>& comm, const ParticleFileExtras& extras = {});

//! A particle file read back whole.
template <int Dim>
struct ParticleFileContents {
  HostParticles<Dim> particles;  //!< every row, in increasing global id
  double time = 0.0;
  std::vector<int> owner;                    //!< empty when the file has no /owner
  std::map<std::string, std::string> texts;  //!< the byte-string datasets asked for and present
};

//! Reads the file written by writeParticleFile, independently on each calling rank (no collective
//! call). textNames: the byte-string datasets to read (absent ones are skipped). Throws
//! std::runtime_error naming the file and the dataset on any failure or inconsistent sizes (a file
//! of the other dimension among them).
template <int Dim>
ParticleFileContents<Dim> readParticleFile(const std::string& path, const std::vector<std::string>& textNames = {});

//! The dimension of the particles in a file written by writeParticleFile: the column count of its
//! /coordinates (2 or 3). Throws std::runtime_error naming the file when it cannot be read or the
//! count is neither.
int particleFileDimension(const std::string& path);

}  // namespace trimps
