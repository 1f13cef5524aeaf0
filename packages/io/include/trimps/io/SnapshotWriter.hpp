//! \file SnapshotWriter.hpp
//! Particle snapshots for post-processing: one HDF5 file per output time plus an XDMF index, so that
//! ParaView opens the whole run as one time series while the bulk data stays in compact binary files.
#pragma once

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>

#include <functional>
#include <string>

#include "trimps/particles/ParticleSet.hpp"

namespace trimps {

//! Writes <directory>/snapshots/snapshot_NNNNNN.h5 (one per call to write) and keeps
//! <directory>/particles.xdmf listing every snapshot written so far (other names: SnapshotNames).
//! Each snapshot file holds, one row per particle in increasing global id: /coordinates (N x 2
//! double), /velocity (N x 2 double), /pressure and /number_density (N double), /kind and
//! /free_surface (N int32), /id (N int64), /connectivity (N int32, 0..N-1 = the global row: one
//! vertex cell per particle for the XDMF topology), and the file attribute "time" (double).
//! Nothing in a file records when it was written or how many ranks wrote it: the same particles give
//! the same datasets whatever the rank count.
//!
//! Collective over the communicator given to the constructor: every rank of it constructs the writer
//! and calls write together, each with its own block of particles, and the snapshot file is written
//! with parallel HDF5 (MPI-IO). Rank 0 alone creates the directories and writes the index. Every
//! error, whether found in the input or reported by HDF5 or the file system on any rank, is thrown
//! on every rank alike, so that no rank is left waiting in a collective call.
//! Where a SnapshotWriter puts its files, relative to its directory. The defaults are a run's
//! names; the preview picks others, so that it never touches a run's files in the same directory.
struct SnapshotNames {
  std::string index = "particles.xdmf";  //!< the XDMF index
  //! The relative path of snapshot number k (0-based); empty: snapshots/snapshot_NNNNNN.h5 (six digits).
  std::function<std::string(int)> snapshot;
};

//! The snapshots a writer has written: what a run restarted from a checkpoint continues.
struct SnapshotSeries {
  int count = 0;             //!< snapshots written
  std::string gridElements;  //!< their XDMF <Grid> elements (rank 0's; empty on the other ranks)
};

class SnapshotWriter {
 public:
  //! Collective over comm: rank 0 creates directory/snapshots (the folder of names.snapshot(0)) with
  //! its parents if absent, then all
  //! ranks wait for it (std::runtime_error naming the directory on every rank if it cannot). comm
  //! is a Teuchos::MpiComm (its raw communicator is used) or a Teuchos::SerialComm (MPI_COMM_SELF),
  //! else std::invalid_argument; MPI must be initialised either way, else std::logic_error.
  //! directory must name the same directory on every rank.
  //! Snapshot numbering starts at 0; files left in it by an earlier run are overwritten as the
  //! numbers are reached, and the index lists only the snapshots of this writer.
  SnapshotWriter(const std::string& directory, Teuchos::RCP<const Teuchos::Comm<int>> comm, SnapshotNames names = {});
  //! Collective: continues the series of an earlier writer into the same directory (a restarted
  //! run): the next snapshot is number resume.count, snapshot files numbered from resume.count on
  //! are removed, and the index is rewritten to list the series' snapshots. resume is read on rank 0.
  SnapshotWriter(const std::string& directory, Teuchos::RCP<const Teuchos::Comm<int>> comm,
                 const SnapshotSeries& resume);

  //! Collective: writes one snapshot at the given time (the same on every rank). block holds this
  //! rank's particles, which are consecutive rows of the snapshot: every global id on rank r is
  //! smaller than every global id on rank r + 1 (empty blocks are skipped in that comparison), and
  //! a block may be empty. Within a block the input need not be sorted: the writer sorts it by
  //! global id. Then rank 0 rewrites the index (through a temporary file and a rename, so the index
  //! on disk always names only complete snapshots).
  //! Throws, on every rank: std::invalid_argument if time is not finite or differs between ranks,
  //! if the blocks are not ordered by global id across ranks, or if the snapshot would have more
  //! rows than its int32 connectivity can number; std::runtime_error naming the file, the failing
  //! call and (on more than one rank) the lowest rank it failed on. Nothing is written after an
  //! invalid_argument.
  //! A 2D block makes an XY geometry in the index, a 3D one XYZ.
  template <int Dim>
  void write(const HostParticles<Dim>& block, double time);

  //! Number of snapshots written by this writer (the same on every rank).
  int snapshotCount() const;
  //! What a resumed writer needs (the grid elements on rank 0 only).
  SnapshotSeries series() const;

  //! Path of the XDMF index, <directory>/particles.xdmf (or names.index).
  const std::string& xdmfPath() const;

  //! Path of snapshot number index (0-based), whether or not it has been written yet.
  std::string snapshotPath(int index) const;

 private:
  void writeIndex() const;

  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  std::string directory_;
  SnapshotNames names_;
  std::string xdmfPath_;
  int snapshotCount_ = 0;
  //! The XDMF <Grid> elements of the snapshots written so far, kept so that each index rewrite
  //! only formats the new one. Rank 0 only: the other ranks never write the index.
  std::string gridElements_;
};

}  // namespace trimps
