//! \file RunStatistics.hpp
//! How a run ended and its totals: what summary.json reports and a checkpoint carries on.
#pragma once

#include <string>

namespace trimps {

//! How a run ended. The program maps Completed to exit 0, Interrupted (stopped on request, with a
//! checkpoint to restart from) to exit 4 and everything else to exit 3. OutOfMemory: an allocation
//! failed (std::bad_alloc, also Kokkos' allocation failure).
enum class RunStatus { Completed, SolverFailed, BlewUp, OutOfMemory, Interrupted };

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

}  // namespace trimps
