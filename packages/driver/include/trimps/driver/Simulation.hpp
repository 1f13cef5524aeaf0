//! \file Simulation.hpp
//! The library's entry point: a case (a Teuchos::ParameterList as read from a file, or its typed
//! CaseDescription) and a communicator in, a run directory out. The `trimps` program is a thin client of this class,
//! and so can be any other Trilinos-based code.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "trimps/case/CaseDescription.hpp"
#include "trimps/driver/TimeStepper.hpp"
#include "trimps/measurement/Probes.hpp"
#include "trimps/measurement/Sensors.hpp"

namespace trimps {

struct SimulationOptions {
  std::string outputDirectory;                 //!< overrides output/directory when not empty
  std::string caseSource = "<ParameterList>";  //!< named in messages and in summary.json
  std::ostream* progress = nullptr;            //!< progress lines (rank 0 only); nullptr: std::cout
  bool quiet = false;                          //!< no progress lines at all
};

//! How a run ended. The program maps Completed to exit 0 and everything else to exit 3.
enum class RunStatus { Completed, SolverFailed, BlewUp };

//! Totals of a run, as written to summary.json.
struct RunStatistics {
  long long steps = 0;
  double simulatedTime = 0.0;
  double wallSeconds = 0.0;
  long long ppeIterationsTotal = 0;
  int ppeIterationsMax = 0;
  long long preconditionerSetups = 0;  //!< MueLu hierarchies built
  long long ppeNonzerosTotal = 0;      //!< global PPE matrix entries, summed over steps (for the mean)
  long long ppeFailures = 0;
  double worstRelativeResidual = 0.0;
  long long isolatedParticleSteps = 0;  //!< sum over steps of particles in isolated clusters
  double maxCourantNumber = 0.0;
  long long migratedParticles = 0;   //!< owner changes, summed over steps
  long long rebalances = 0;          //!< repartitions after the initial one
  double ghostParticlesTotal = 0.0;  //!< ghost copies, summed over steps (for the mean)
  double initialImbalance = 1.0;
  double maxImbalance = 1.0;  //!< load imbalance after redistribution, worst step
  double finalImbalance = 1.0;
  RunStatus status = RunStatus::Completed;
  std::string failure;  //!< what went wrong, when status != Completed
};

class Simulation {
 public:
  //! caseList is a case as read from a file (readCaseFile), checked and described here
  //! (describeCase, with options.caseSource naming it); throws CaseError on bad input before
  //! anything is written. Collective over comm.
  Simulation(const Teuchos::ParameterList& caseList, Teuchos::RCP<const Comm> comm, SimulationOptions options = {});
  //! A case already described (describeCase). Collective over comm.
  Simulation(CaseDescription description, Teuchos::RCP<const Comm> comm, SimulationOptions options = {});
  ~Simulation();

  //! Runs to the end time, writing snapshots, probes and summary.json (always, also after a
  //! failure). Returns how the run ended.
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
  const ParticleSet& particles() const { return distributed_->particles(); }
  const DistributedParticles& distributedParticles() const { return *distributed_; }
  //! Collective: the probes' current pressures, in probe order.
  std::vector<double> probePressures() const;
  //! The case's sensors; sensorValues() (collective) evaluates them now, in columnNames() order.
  const Sensors& sensors() const { return sensors_; }
  std::vector<double> sensorValues() const { return sensors_.evaluate(distributed_->particles(), *comm_); }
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
  void printProgress(const StepReport& report, double wallElapsed, bool force);

  Teuchos::RCP<const Comm> comm_;
  SimulationOptions options_;
  CaseDescription case_;
  std::unique_ptr<DistributedParticles> distributed_;
  KindCounts counts_;
  Sensors sensors_;
  std::unique_ptr<PressureSolver> solver_;
  std::unique_ptr<TimeStepper> stepper_;
  std::string outputDirectory_;
  double time_ = 0.0;  //!< the simulated time: its one owner (the stepper is told it each step)
  RunStatistics statistics_;
  double lastProgressWall_ = -1.0e300;
};

}  // namespace trimps
