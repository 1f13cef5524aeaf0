//! \file Simulation.cpp
#include "trimps/driver/Simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <Teuchos_CommHelpers.hpp>

#include "trimps/distribution/Collective.hpp"
#include "trimps/io/PreviewImage.hpp"
#include "trimps/io/ProbeWriter.hpp"
#include "trimps/io/SnapshotWriter.hpp"
#include "trimps/operator/ExplicitUpdate.hpp"

namespace trimps {

namespace {

std::string clock(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--:--:--";
  const long long s = std::llround(seconds);
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%02lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  return buffer;
}

// Time stamps compare with a tolerance of a millionth of a step, so that t = k * interval is hit
// despite the rounding of the accumulated time.
bool reached(double time, double target, double dt) { return time >= target - 1.0e-6 * dt; }

// The step towards a target `remaining` away, at most dt.
double landingStep(double remaining, double dt) {
  // Within two steps of the target the rest is split into two even steps, so no step is shorter
  // than half the regular one. Cutting the last step to what was left (once 7e-5 s after 0.74 ms
  // steps, the Buchner dam break at H/40) multiplies the MPS source (n0 - n*) / (n0 dt^2), and so
  // the pressure, by (0.74 / 0.073)^2 = 100: MPS read -2 MPa at the wall in its last row.
  if (remaining <= dt * (1.0 + 1.0e-9)) return remaining;
  if (remaining < 2.0 * dt * (1.0 + 1.0e-9)) return 0.5 * remaining;
  return dt;
}

// The next output time after `time` on the grid of multiples of interval (interval 0: the next step).
double nextOutputTime(double time, double interval, double dt) {
  if (!(interval > 0.0)) return time;
  double next = interval * (std::floor(time / interval) + 1.0);
  while (reached(time, next, dt)) next += interval;  // time sits on (or within round-off of) a grid point
  return next;
}

// The run's CSV files (probes.csv, sensors.csv, steps.csv), all rank 0's: elsewhere they stay empty.
struct RunFiles {
  std::unique_ptr<ProbeWriter> probes, sensors, steps;

  void open(const std::string& directory, const std::vector<Probe>& probeList, const Sensors& sensorList,
            bool logSteps) {
    std::filesystem::create_directories(directory);
    std::vector<std::string> names;
    for (const auto& p : probeList) names.push_back(p.name);
    probes = std::make_unique<ProbeWriter>(directory + "/probes.csv", names);
    if (!sensorList.empty())
      sensors = std::make_unique<ProbeWriter>(directory + "/sensors.csv", sensorList.columnNames());
    if (logSteps) {
      steps = std::make_unique<ProbeWriter>(
          directory + "/steps.csv",
          std::vector<std::string>{"step", "dt", "ppe iterations", "ppe relative residual", "surface particles",
                                   "collisions", "isolated particles", "migrated particles", "ghost particles",
                                   "load imbalance", "rebalanced", "shifted particles", "largest shift",
                                   "kinetic energy", "potential energy"},
          100);
    }
  }

  // The step's row, and the probe and sensor rows when probeRow.
  void record(double time, long long step, const StepReport& r, bool probeRow, const std::vector<double>& probeValues,
              const std::vector<double>& sensorValues) {
    if (steps) {
      steps->record(
          time,
          {static_cast<double>(step), r.dt, static_cast<double>(r.solve.iterations), r.solve.relativeResidual,
           static_cast<double>(r.freeSurfaceParticles), static_cast<double>(r.stabilizedPairs),
           static_cast<double>(r.assembly.isolatedParticles), static_cast<double>(r.distribution.migrated),
           static_cast<double>(r.distribution.ghosts), r.distribution.imbalance, r.distribution.rebalanced ? 1.0 : 0.0,
           static_cast<double>(r.shiftedParticles), r.largestShift, r.kineticEnergy, r.potentialEnergy});
    }
    if (probes && probeRow) probes->record(time, probeValues);
    if (sensors && probeRow) sensors->record(time, sensorValues);
  }

  void flush() {
    if (probes) probes->flush();
    if (steps) steps->flush();
    if (sensors) sensors->flush();
  }
};

}  // namespace

Simulation::Simulation(const Teuchos::ParameterList& caseList, Teuchos::RCP<const Comm> comm, SimulationOptions options)
    : Simulation(describeCase(caseList, options.caseSource), std::move(comm), options) {}

Simulation::Simulation(CaseDescription description, Teuchos::RCP<const Comm> comm, SimulationOptions options)
    : comm_(std::move(comm)), options_(std::move(options)), case_(std::move(description)) {
  {
    // Every rank holds the whole generated case, then keeps its share; the generated set is freed here.
    const ParticleSet all = makeParticleSet(case_.particles);
    std::vector<SeedParticle>().swap(case_.particles);
    counts_ = countKinds(all);
    distributed_ = std::make_unique<DistributedParticles>(all, comm_, case_.distribution);
    statistics_.initialImbalance = statistics_.maxImbalance = statistics_.finalImbalance =
        loadImbalance(distributed_->particles(), case_.distribution.weights, *comm_);
  }
  sensors_ = Sensors(case_.sensors);
  outputDirectory_ = options_.outputDirectory.empty() ? case_.output.directory : options_.outputDirectory;
  solver_ = std::make_unique<PressureSolver>(case_.solver.belos, case_.solver.mueLu, case_.solver.reuse);
  StepOptions stepOptions;
  stepOptions.gravityY = case_.physics.gravity;
  stepOptions.kinematicViscosity = case_.physics.kinematicViscosity;
  stepOptions.warmStart = case_.solver.warmStart;
  stepper_ = std::make_unique<TimeStepper>(*distributed_, case_.parameters, case_.method, stepOptions, *solver_);
  if (case_.wavemaker.enabled) stepper_->setPrescribedBody({case_.wavemaker.paddleIds, case_.wavemaker.motionAt});
}

Simulation::~Simulation() = default;

double Simulation::fluidSpeed() const {
  const ParticleSet& p = distributed_->particles();
  const auto owned = std::make_pair(0, p.numOwned);
  return globalMaximum(
      *comm_, maximumFluidSpeed(Kokkos::subview(p.velocity, owned, Kokkos::ALL), Kokkos::subview(p.kind, owned)));
}

std::vector<double> Simulation::probePressures() const {
  return trimps::probePressures(case_.probes, distributed_->particles(), *comm_);
}

double Simulation::probeIntervalAt(double t) const {
  return case_.time.fineWindow.contains(t) ? case_.time.fineWindow.probeInterval : case_.output.probeInterval;
}

double Simulation::snapshotIntervalAt(double t) const {
  const FineWindow& window = case_.time.fineWindow;
  if (window.contains(t) && window.snapshotInterval > 0.0) return window.snapshotInterval;
  return case_.output.snapshotInterval;
}

double Simulation::nextTimeStep() const {
  const TimeSettings& t = case_.time;
  const FineWindow& window = t.fineWindow;
  double dt = t.dt;
  if (window.enabled) {
    // Into and out of the window the step changes by about 5 % a step, not at once: MPS's source
    // (n* - n0) / (n0 dt^2) turns a sudden ten-fold cut of dt into a hundred-fold pressure jump that
    // scatters the fluid (measured: the flip-through flume at l0 = 8 mm). With dt <= dt_w + a d, d the
    // distance in time to the window, successive steps shrink or grow by the factor (1 - a).
    constexpr double taper = 0.05;
    const double distance =
        time_ < window.start ? window.start - time_ : (window.contains(time_) ? 0.0 : time_ - window.end);
    dt = std::min(dt, window.dt + taper * distance);
  }
  if (t.courantControl) {
    const double speed = fluidSpeed();
    const double l0 = case_.parameters.spacing;
    if (speed > 0.0) dt = std::min(dt, t.courantNumber * l0 / speed);
    const double nu = case_.physics.kinematicViscosity;
    if (nu > 0.0) dt = std::min(dt, 0.25 * l0 * l0 / nu);
  }
  // Land exactly on the fine window's start, so that it is run at its own step from its first instant.
  if (window.enabled && time_ < window.start * (1.0 - 1.0e-12)) {
    const double untilWindow = window.start - time_;
    if (untilWindow < 2.0 * dt * (1.0 + 1.0e-9)) return landingStep(untilWindow, dt);
  }
  // Land exactly on the end time rather than overshooting it.
  return landingStep(t.end - time_, dt);
}

StepReport Simulation::step() {
  const double dt = nextTimeStep();
  StepReport report = stepper_->advance(time_, dt);
  time_ += dt;
  ++statistics_.steps;
  statistics_.simulatedTime = time_;
  statistics_.ppeIterationsTotal += report.solve.iterations;
  statistics_.ppeNonzerosTotal += report.assembly.globalNonzeros;
  statistics_.preconditionerSetups += report.solve.setups;
  statistics_.ppeIterationsMax = std::max(statistics_.ppeIterationsMax, report.solve.iterations);
  statistics_.worstRelativeResidual = std::max(statistics_.worstRelativeResidual, report.solve.relativeResidual);
  statistics_.isolatedParticleSteps += report.assembly.isolatedParticles;
  statistics_.migratedParticles += report.distribution.migrated;
  statistics_.rebalances += report.distribution.rebalanced ? 1 : 0;
  statistics_.ghostParticlesTotal += static_cast<double>(report.distribution.ghosts);
  statistics_.maxImbalance = std::max(statistics_.maxImbalance, report.distribution.imbalance);
  statistics_.finalImbalance = report.distribution.imbalance;
  const double speed = fluidSpeed();
  statistics_.maxCourantNumber = std::max(statistics_.maxCourantNumber, speed * dt / case_.parameters.spacing);
  if (!report.solve.converged) {
    ++statistics_.ppeFailures;
    std::ostringstream msg;
    msg << "pressure solve did not converge at step " << statistics_.steps << " (t = " << time_
        << " s): " << report.solve.iterations << " iterations, relative residual " << report.solve.relativeResidual
        << " > tolerance " << solver_->tolerance();
    if (!report.solve.breakdown.empty()) msg << "; CG broke down: " << report.solve.breakdown;
    statistics_.failure = msg.str();
    if (case_.solver.failurePolicy == "abort") {
      statistics_.status = RunStatus::SolverFailed;
      throw std::runtime_error(msg.str() + " [failure policy: abort]");
    }
    if (comm_->getRank() == 0) std::cerr << "trimps: warning: " << msg.str() << " [failure policy: continue]\n";
  }
  return report;
}

void Simulation::printProgress(const StepReport& report, double wallElapsed, bool force) {
  if (options_.quiet || comm_->getRank() != 0) return;
  if (!force && wallElapsed - lastProgressWall_ < case_.output.progressInterval) return;
  lastProgressWall_ = wallElapsed;
  const double end = case_.time.end;
  const double eta = time_ > 0.0 ? wallElapsed * (end - time_) / time_ : NAN;
  char line[256];
  std::snprintf(line, sizeof(line),
                "step %7lld  t %.4f / %.4f s  dt %.2e s  PPE %3d it (res %.1e)  surface %6d  particles %lld  "
                "elapsed %s  ETA %s",
                statistics_.steps, time_, end, report.dt, report.solve.iterations, report.solve.relativeResidual,
                report.freeSurfaceParticles, counts_.total(), clock(wallElapsed).c_str(), clock(eta).c_str());
  std::ostream& out = options_.progress ? *options_.progress : std::cout;
  out << line << std::endl;
}

RunStatus Simulation::run() {
  const bool writer = comm_->getRank() == 0;
  const double end = case_.time.end;
  const double firstSnapshotInterval = case_.output.snapshotInterval;
  const double firstProbeInterval = case_.output.probeInterval;
  const auto wallStart = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count(); };

  std::unique_ptr<SnapshotWriter> snapshots;
  RunFiles files;
  auto writeSnapshot = [&] {
    const double t0 = wall();
    snapshots->write(distributed_->ownedInGlobalIdOrder(), time_);
    stepper_->phaseTimes().output += wall() - t0;
  };
  // The directory and the CSV files are rank 0's; a failure there is raised on every rank.
  agreeOnFailure(*comm_, [&] {
    if (writer) files.open(outputDirectory_, case_.probes, sensors_, case_.output.stepLog);
  });
  snapshots = std::make_unique<SnapshotWriter>(outputDirectory_, comm_);
  stepper_->updateNumberDensity();
  if (writer && !options_.quiet && !case_.wavemaker.description.empty()) {
    std::ostream& out = options_.progress ? *options_.progress : std::cout;
    out << case_.wavemaker.description << std::endl;
  }
  writeSnapshot();

  double nextSnapshot = firstSnapshotInterval > 0.0 ? firstSnapshotInterval : end;
  double nextProbe = firstProbeInterval;
  bool fineWindowEntered = false;
  StepReport report;
  try {
    while (time_ < end * (1.0 - 1.0e-12)) {
      report = step();
      const double t0 = wall();
      if (!fineWindowEntered &&
          case_.time.fineWindow.contains(time_)) {  // the window's rows and snapshots start at its start
        fineWindowEntered = true;
        nextProbe = std::min(nextProbe, time_);
        if (case_.time.fineWindow.snapshotInterval > 0.0) nextSnapshot = std::min(nextSnapshot, time_);
      }
      const double probeInterval = probeIntervalAt(time_), snapshotInterval = snapshotIntervalAt(time_);
      const bool probeRow = reached(time_, nextProbe, report.dt);
      std::vector<double> probeValues, sensorValues;
      if (probeRow) {
        probeValues = probePressures();
        if (!sensors_.empty()) sensorValues = this->sensorValues();
        nextProbe = nextOutputTime(time_, probeInterval, report.dt);
      }
      // Rank 0 writes the rows (the report holds global figures); a write error stops every rank.
      agreeOnFailure(*comm_,
                     [&] { files.record(time_, statistics_.steps, report, probeRow, probeValues, sensorValues); });
      stepper_->phaseTimes().output += wall() - t0;
      const bool last = !(time_ < end * (1.0 - 1.0e-12));
      if (reached(time_, nextSnapshot, report.dt) || last) {
        writeSnapshot();
        nextSnapshot = snapshotInterval > 0.0 ? nextOutputTime(time_, snapshotInterval, report.dt) : end;
      }
      printProgress(report, wall(), statistics_.steps == 1 || last);
    }
  } catch (const std::exception& e) {
    if (statistics_.status == RunStatus::Completed) statistics_.status = RunStatus::BlewUp;
    if (statistics_.failure.empty() || statistics_.status == RunStatus::BlewUp) statistics_.failure = e.what();
    if (writer) std::cerr << "trimps: run failed: " << e.what() << "\n";
    // Keep the state the run failed in, for a look in ParaView (non-finite values included).
    try {
      writeSnapshot();
    } catch (const std::exception& snapshotError) {
      if (writer) std::cerr << "trimps: could not write the final snapshot: " << snapshotError.what() << "\n";
    }
  }
  statistics_.wallSeconds = wall();
  try {
    agreeOnFailure(*comm_, [&] { files.flush(); });
  } catch (const std::exception& e) {
    if (writer) std::cerr << "trimps: could not write the probes: " << e.what() << "\n";
    if (statistics_.failure.empty()) statistics_.failure = e.what();
  }
  writeSummary();
  return statistics_.status;
}

std::string Simulation::preview() {
  stepper_->updateNumberDensity();
  agreeOnFailure(*comm_, [&] {
    if (comm_->getRank() == 0) std::filesystem::create_directories(outputDirectory_);
  });
  // The preview's own names: a preview into a run's directory leaves the run's index and snapshots alone.
  SnapshotWriter snapshots(outputDirectory_, comm_, {"preview.xdmf", [](int) { return std::string("preview.h5"); }});
  snapshots.write(distributed_->ownedInGlobalIdOrder(), time_);

  // The probes and pressure sensors are marked on the picture of the particles.
  std::vector<PreviewMarker> markers;
  for (const auto& probe : case_.probes) markers.push_back({probe.x, probe.y});
  for (const auto& sensor : sensors_.pressureSensors()) markers.push_back({sensor.x, sensor.y});
  const std::string path = outputDirectory_ + "/preview.png";
  writePreviewImage(path, distributed_->particles(), case_.parameters.spacing, markers, *comm_);
  return path;
}

}  // namespace trimps
