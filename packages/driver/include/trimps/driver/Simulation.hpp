//! \file Simulation.hpp
//! The library's entry point: a case (a Teuchos::ParameterList as read from a file, or its typed
//! CaseDescription) and a communicator in, a run directory out. The `trimps` program is a thin client of this class,
//! and so can be any other Trilinos-based code.
#pragma once

#include <exception>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "trimps/case/CaseDescription.hpp"
#include "trimps/driver/Checkpoint.hpp"
#include "trimps/driver/RunStatistics.hpp"
#include "trimps/driver/TimeStepper.hpp"
#include "trimps/io/SummaryWriter.hpp"
#include "trimps/measurement/Probes.hpp"
#include "trimps/measurement/Sensors.hpp"

namespace trimps {

struct SimulationOptions {
  std::string outputDirectory;                 //!< overrides output/directory when not empty
  std::string caseSource = "<ParameterList>";  //!< named in messages and in summary.json
  std::ostream* progress = nullptr;            //!< progress lines (rank 0 only); nullptr: std::cout
  bool quiet = false;                          //!< no progress lines at all
  //! Polled after every step on every rank (may be empty): when it returns true on any rank, the run
  //! writes a checkpoint (at the first step from then on after which the pressure solver builds a
  //! new preconditioner) and ends with RunStatus::Interrupted. The program sets it from SIGINT and
  //! SIGTERM.
  std::function<bool()> stopRequested;
  //! The case file's text and the --set overrides applied to it, kept in every checkpoint so that
  //! a restart rebuilds the same case. Without a text checkpoints are written but cannot restart.
  std::string caseText;
  std::vector<std::string> overrides;
  //! Continue the run of this checkpoint (readNewestCheckpoint of the output directory) instead of
  //! starting at t = 0: its particles, time, totals and output schedule replace the case's initial
  //! ones; the CSV files, snapshots and index in the output directory continue where it was written.
  //! Of the run's dimension: a Simulation<Dim> reads restartDimension's Checkpoint<Dim>.
  std::shared_ptr<const Checkpoint<2>> restart;
  std::shared_ptr<const Checkpoint<3>> restart3D;
};

//! The checkpoint a Simulation<Dim> restarts from (options.restart or options.restart3D).
template <int Dim>
const Checkpoint<Dim>* restartCheckpoint(const SimulationOptions& options);

//! Whether e reports a failed allocation: std::bad_alloc, Kokkos' allocation failure (a
//! std::runtime_error "Kokkos failed to allocate memory ..." as Kokkos raises it here), or either
//! passed on by agreeOnFailure (a std::runtime_error with its message).
bool isOutOfMemory(const std::exception& e);

//! The first line of e.what() (Kokkos appends a traceback note to its messages).
std::string firstLine(const std::exception& e);

//! summary.json's name of a status: "completed", "solver failed", "blew up", "out of memory".
const char* runStatusName(RunStatus status);

//! Collective: the summary.json of a run that failed before it started (its set-up ran out of
//! memory, say): the case, the status, the failure and the rank count, in directory (created if
//! absent; rank 0 writes). Throws std::runtime_error, on every rank, if it cannot be written.
void writeSetupFailureSummary(const std::string& directory, const std::string& caseSource, RunStatus status,
                              const std::string& failure, const Comm& comm);

//! A run of a case of dimension Dim (2 or 3, compiled for both): the case's `dimension` picks the
//! instantiation (describeCase(...).dimension), and a case of the other dimension is refused.
template <int Dim>
class Simulation {
 public:
  //! caseList is a case as read from a file (readCaseFile), checked and described here
  //! (describeCase, with options.caseSource naming it); throws CaseError on bad input before
  //! anything is written, also when its dimension is not Dim. Collective over comm.
  Simulation(const Teuchos::ParameterList& caseList, Teuchos::RCP<const Comm> comm, SimulationOptions options = {});
  //! A case already described (describeCase). Collective over comm.
  Simulation(CaseDescription description, Teuchos::RCP<const Comm> comm, SimulationOptions options = {});
  ~Simulation();

  //! Runs to the end time, writing snapshots, probes, checkpoints and summary.json (always, also
  //! after a failure). Returns how the run ended. Output that fails before the first step (the
  //! directory, the CSV files, the first snapshot: an unwritable or full directory) throws CaseError
  //! on every rank instead, naming the path and the reason; no step has run and no summary.json is
  //! written.
  RunStatus run();

  //! Collective: writes the initial particles — preview.h5 with its XDMF index preview.xdmf, and
  //! preview.png, the particles coloured by kind (fluid blue, wall red, dummy grey) with probes and
  //! sensors marked in black — into the output directory, and runs no step. It writes no other file,
  //! so a run's files in that directory stay as they were. Returns the PNG's path.
  std::string preview();

  //! One step without output; returns its report. Applies the solver failure policy: with
  //! "abort" a non-converged solve sets the status to SolverFailed and throws std::runtime_error.
  StepReport step();

  double time() const { return time_; }
  //! This rank's particles: owned ones (sorted by global id) first, then ghosts.
  const ParticleSet<Dim>& particles() const { return distributed_->particles(); }
  const DistributedParticles<Dim>& distributedParticles() const { return *distributed_; }
  //! Collective: the probes' current pressures, in probe order.
  std::vector<double> probePressures() const;
  //! The case's sensors; sensorValues() (collective) evaluates them now, in columnNames() order.
  const Sensors& sensors() const { return sensors_; }
  std::vector<double> sensorValues() const;
  const MpsParameters& parameters() const { return case_.parameters; }
  const Teuchos::ParameterList& validatedCase() const { return case_.validated; }
  //! The run's typed description (its initial particles are freed once distributed).
  const CaseDescription& caseDescription() const { return case_; }
  const std::vector<Probe>& probes() const { return case_.probes; }
  const RunStatistics& statistics() const { return statistics_; }
  const PhaseTimes& phaseTimes() const { return stepper_->phaseTimes(); }
  const std::string& outputDirectory() const { return outputDirectory_; }
  KindCounts particleCounts() const { return counts_; }

 private:
  double nextTimeStep() const;
  double probeIntervalAt(double t) const;     //!< the probe interval in force at time t
  double snapshotIntervalAt(double t) const;  //!< the snapshot interval in force at time t
  double fluidSpeed() const;                  //!< collective: the fastest fluid particle
  void writeSummary() const;                  //!< summary.json (RunSummary.cpp)
  Json checkpointSummary() const;             //!< its "checkpoints" section
  void printProgress(const StepReport& report, double wallElapsed, bool force);
  //! Collective: the run's state now, for a checkpoint (files: the CSV writers).
  RunState runState(const SnapshotSeries& snapshots, const std::map<std::string, std::uint64_t>& csvBytes) const;
  //! Sets the time, totals and output schedule from the restart checkpoint.
  void restoreRunState(const RunState& state);

  Teuchos::RCP<const Comm> comm_;
  SimulationOptions options_;
  CaseDescription case_;
  std::unique_ptr<DistributedParticles<Dim>> distributed_;
  KindCounts counts_;
  Sensors sensors_;
  std::unique_ptr<PressureSolver> solver_;
  std::unique_ptr<TimeStepper<Dim>> stepper_;
  std::string outputDirectory_;
  double time_ = 0.0;  //!< the simulated time: its one owner (the stepper is told it each step)
  RunStatistics statistics_;
  OutputSchedule schedule_;
  std::vector<RestartRecord> restarts_;  //!< earlier starts from checkpoints, this one included
  std::string lastCheckpoint_;           //!< the newest checkpoint's path (empty: none yet)
  double lastProgressWall_ = -1.0e300;
  double startTime_ = 0.0;  //!< the simulated time this process started from (a restart's checkpoint)
};

}  // namespace trimps
