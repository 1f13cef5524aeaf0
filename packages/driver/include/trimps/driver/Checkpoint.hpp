//! \file Checkpoint.hpp
//! A checkpoint: everything a run's next step and the rest of its output depend on, in one HDF5
//! file of the run directory, checkpoints/checkpoint_<step>.h5. It holds the particles with every
//! field and their owning ranks (the datasets of a snapshot plus /owner), the case text the run was
//! made from (/case) and the run's state as JSON (/state): time, step count, totals, phase times,
//! the output schedule, the snapshot series, the CSV files' lengths, the decomposition's boxes and
//! the communication volumes. The time-step controller and the wavemaker are functions of the time
//! and the particles, so they need nothing more; the pressure solver's preconditioner is not saved:
//! a checkpoint is written only where the next solve builds a new one anyway.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "trimps/distribution/DistributedParticles.hpp"
#include "trimps/driver/RunStatistics.hpp"
#include "trimps/driver/TimeStepper.hpp"
#include "trimps/io/SnapshotWriter.hpp"

namespace trimps {

//! When the next snapshot, probe row and checkpoint are due.
struct OutputSchedule {
  double nextSnapshot = 0.0;
  double nextProbe = 0.0;
  double nextCheckpoint = 0.0;     //!< by simulated time (checkpoint interval > 0)
  bool fineWindowEntered = false;  //!< the fine window's first rows and snapshot have been scheduled
  int checkpointsWritten = 0;
};

//! One earlier start of the run from a checkpoint, for summary.json.
struct RestartRecord {
  long long step = 0;
  double time = 0.0;
  int ranks = 0;
};

//! The run's state in a checkpoint, beside the particles.
struct RunState {
  double time = 0.0;
  RunStatistics statistics;
  PhaseTimes phaseTimes;
  OutputSchedule schedule;
  SnapshotSeries snapshots;
  std::map<std::string, std::uint64_t> csvBytes;  //!< file name in the run directory -> its length
  int ranks = 0;
  int dimension = 2;                         //!< of the run (and of its boxes)
  std::vector<Box> boxes;                    //!< the decomposition, box r rank r's
  std::vector<CommunicationVolume> volumes;  //!< per rank
  std::string caseSource;                    //!< the case file's path as given
  std::vector<std::string> overrides;        //!< the --set assignments, oldest first
  std::vector<RestartRecord> restarts;
};

//! A checkpoint read back.
template <int Dim>
struct Checkpoint {
  std::string path;
  RunState state;
  std::string caseText;          //!< the case file's text
  HostParticles<Dim> particles;  //!< every particle, by global id
  std::vector<int> owner;        //!< the rank owning each of them
};

//! The directory of a run's checkpoints.
std::string checkpointDirectory(const std::string& runDirectory);

//! Collective: writes the checkpoint of the run into runDirectory/checkpoints (created if absent),
//! through a temporary file renamed into place once complete, then removes all but the newest two
//! checkpoints. state is taken from rank 0 (except the boxes and volumes, gathered here). Returns
//! the checkpoint's path. Throws std::runtime_error on every rank when it cannot be written;
//! the checkpoints already there are kept then.
template <int Dim>
std::string writeCheckpoint(const std::string& runDirectory, const DistributedParticles<Dim>& particles, RunState state,
                            const std::string& caseText, const Teuchos::RCP<const Comm>& comm);

//! The dimension of the newest complete checkpoint's particles in runDirectory (2 or 3), to choose the
//! readNewestCheckpoint to call. Throws std::runtime_error as readNewestCheckpoint does.
int newestCheckpointDimension(const std::string& runDirectory);

//! The newest complete checkpoint of the run in runDirectory (read on the calling rank alone).
//! Throws std::runtime_error naming the directory when there is none or it cannot be read (a
//! checkpoint of the other dimension among them).
template <int Dim>
Checkpoint<Dim> readNewestCheckpoint(const std::string& runDirectory);

}  // namespace trimps
