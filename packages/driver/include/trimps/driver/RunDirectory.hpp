//! \file RunDirectory.hpp
//! The files TriMPS writes into a run directory, and the check made before a run writes anything: a
//! run never mixes its files with another run's (a glob of snapshots/*.h5 would read both), and
//! never deletes a file it did not write.
#pragma once

#include <string>
#include <vector>

#include <Teuchos_Comm.hpp>

namespace trimps {

//! How a run treats the TriMPS files already in its directory.
enum class RunDirectoryMode {
  Fresh,      //!< there must be none (the preview's files aside)
  Overwrite,  //!< they are removed first, the preview's files and everything else left alone
  Restart,    //!< they must be there: the run continues from them and they are kept
};

//! The run's files present in directory, as sorted paths relative to it: particles.xdmf (and its
//! .tmp), snapshots/snapshot_<digits>.h5, probes.csv, sensors.csv, steps.csv, summary.json (and its
//! .tmp), and every file below checkpoints/. Empty when directory does not exist.
std::vector<std::string> listRunFiles(const std::string& directory);

//! The preview's files present in directory (preview.png, preview.h5, preview.xdmf and its .tmp),
//! sorted, relative to it. A preview writes only these, so it may go into any directory.
std::vector<std::string> listPreviewFiles(const std::string& directory);

//! Collective over comm (rank 0 looks at the file system, the others follow it): makes directory
//! ready for a run in the given mode, before anything is written. Throws CaseError on every rank
//! naming the directory: in Fresh mode when it holds another run's files (the message says to use
//! --overwrite, --restart or another --output), in Restart mode when it holds none, in Overwrite
//! mode when one of them cannot be removed. Overwrite removes the run's files and the snapshots/
//! and checkpoints/ folders left empty; never the directory itself nor a file TriMPS does not write.
void prepareRunDirectory(const std::string& directory, RunDirectoryMode mode, const Teuchos::Comm<int>& comm);

}  // namespace trimps
