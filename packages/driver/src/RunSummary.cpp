//! \file RunSummary.cpp
//! summary.json: the machine-readable record of a run (what ran, how it went, where the sensors sat).
#include <algorithm>

#include "trimps/distribution/Collective.hpp"
#include "trimps/driver/Simulation.hpp"
#include "trimps/io/SummaryWriter.hpp"

namespace trimps {

namespace {

const char* statusName(RunStatus s) {
  switch (s) {
    case RunStatus::Completed: return "completed";
    case RunStatus::SolverFailed: return "solver failed";
    default: return "blew up";
  }
}

}  // namespace

void Simulation::writeSummary() const {
  // Collective first: the largest communication volume of any rank.
  const CommunicationVolume volume = distributed_->communicationVolume();
  const long long migrationBytes = globalMaximum(*comm_, volume.migration);
  const long long ghostBuildBytes = globalMaximum(*comm_, volume.ghostBuild);
  const long long haloRefreshBytes = globalMaximum(*comm_, volume.haloRefresh);
  if (comm_->getRank() != 0) return;
  const PhaseTimes& phases = stepper_->phaseTimes();
  Json particles = Json::object();
  particles["fluid"] = counts_.fluid;
  particles["wall"] = counts_.wall;
  particles["dummy"] = counts_.dummy;
  particles["total"] = counts_.total();
  const double steps = static_cast<double>(std::max<long long>(statistics_.steps, 1));
  Json ppe = Json::object();
  ppe["unknowns"] = counts_.fluid + counts_.wall;
  ppe["iterations mean"] = static_cast<double>(statistics_.ppeIterationsTotal) / steps;
  ppe["iterations max"] = statistics_.ppeIterationsMax;
  ppe["preconditioner setups"] = statistics_.preconditionerSetups;
  ppe["failures"] = statistics_.ppeFailures;
  ppe["tolerance"] = solver_->tolerance();
  ppe["worst relative residual"] = statistics_.worstRelativeResidual;
  ppe["failure policy"] = case_.solver.failurePolicy;
  Json phaseSeconds = Json::object();
  phaseSeconds["distribution"] = phases.distribution;
  phaseSeconds["neighbor search"] = phases.neighborSearch;
  phaseSeconds["operators"] = phases.operators;
  phaseSeconds["matrix assembly"] = phases.assembly;
  phaseSeconds["preconditioner setup"] = phases.preconditionerSetup;
  phaseSeconds["solve"] = phases.solve;
  phaseSeconds["output"] = phases.output;
  Json options = Json::object();
  options["spacing"] = case_.parameters.spacing;
  options["density"] = case_.parameters.density;
  options["number density radius"] = case_.parameters.numberDensityKernel.radius;
  options["gradient radius"] = case_.parameters.gradientKernel.radius;
  options["laplacian radius"] = case_.parameters.laplacianKernel.radius;
  options["n0 (number density)"] = case_.parameters.numberDensityKernel.numberDensity;
  options["n0 (laplacian)"] = case_.parameters.laplacianKernel.numberDensity;
  options["lambda (laplacian)"] = case_.parameters.laplacianKernel.lambda;
  options["clamp negative pressure"] = case_.parameters.clampNegativePressure;
  options["mixed source coefficient"] = case_.parameters.mixedSourceCoefficient;
  options["artificial compressibility"] = case_.parameters.artificialCompressibility;
  options["collision"] = case_.method.stabilizer == ParticleStabilizer::Collision;
  options["step control"] = (case_.time.courantControl ? "courant" : "fixed");
  const auto& d = distributed_->options();
  Json distribution = Json::object();
  distribution["ranks"] = comm_->getSize();
  distribution["halo width"] = d.haloWidth;
  distribution["imbalance threshold"] = d.imbalanceThreshold;
  distribution["load imbalance initial"] = statistics_.initialImbalance;
  distribution["load imbalance max"] = statistics_.maxImbalance;
  distribution["load imbalance final"] = statistics_.finalImbalance;
  distribution["rebalances"] = statistics_.rebalances;
  distribution["migrated particles"] = statistics_.migratedParticles;
  distribution["ghost particles mean"] = statistics_.ghostParticlesTotal / steps;
  Json bytesSent = Json::object();
  bytesSent["migration"] = static_cast<double>(migrationBytes) / steps;
  bytesSent["ghost build"] = static_cast<double>(ghostBuildBytes) / steps;
  bytesSent["ghost refresh"] = static_cast<double>(haloRefreshBytes) / steps;
  distribution["bytes sent per step, largest rank"] = bytesSent;
  Json probes = Json::array();
  for (const auto& p : case_.probes) {
    Json probe = Json::object();
    probe["name"] = p.name;
    probe["x"] = p.x;
    probe["y"] = p.y;
    probe["particle id"] = p.globalId;
    probe["distance"] = p.distance;
    probe["particle x"] = p.particleX;
    probe["particle y"] = p.particleY;
    probes.push_back(probe);
  }
  Json sensors = Json::array();
  for (const auto& p : sensors_.pressureSensors()) {
    Json sensor = Json::object();
    sensor["name"] = p.name;
    sensor["type"] = "pressure";
    sensor["x"] = p.x;
    sensor["y"] = p.y;
    sensor["radius"] = p.radius;
    sensor["face"] = p.face;
    sensor["raw particle id"] = p.wallParticle;
    sensors.push_back(sensor);
  }
  for (const auto& f : sensors_.forceSensors()) {
    Json sensor = Json::object();
    sensor["name"] = f.name;
    sensor["type"] = "force";
    sensor["face"] = f.face;
    sensor["wall particles"] = static_cast<long long>(f.wallParticles.size());
    sensors.push_back(sensor);
  }
  for (const auto& g : sensors_.waveGauges()) {
    Json gauge = Json::object();
    gauge["name"] = g.name;
    gauge["type"] = "wave gauge";
    gauge["x"] = g.x;
    gauge["measure"] = g.volume ? "volume" : "top";
    if (g.volume) gauge["floor"] = g.floor;
    sensors.push_back(gauge);
  }
  if (sensors_.tracksSurgeFront()) {
    Json surgeFront = Json::object();
    surgeFront["name"] = "surge front";
    surgeFront["type"] = "surge front";
    sensors.push_back(surgeFront);
  }
  Json wavemaker = Json::object();
  if (case_.wavemaker.enabled) {
    const auto& d = case_.wavemaker.design;
    wavemaker["motion"] = case_.wavemaker.motion;
    wavemaker["paddle particles"] = static_cast<long long>(case_.wavemaker.paddleIds.size());
    if (d.period > 0.0) {
      wavemaker["height"] = d.height;
      wavemaker["period"] = d.period;
      wavemaker["depth"] = d.depth;
      wavemaker["wavelength"] = d.wavelength;
      wavemaker["kh"] = d.kh;
      wavemaker["height over stroke"] = d.heightOverStroke;
      wavemaker["first-order stroke"] = d.stroke;
      wavemaker["stroke"] = case_.wavemaker.stroke;
      wavemaker["steepness"] = d.steepness;
      wavemaker["steepness limit"] = d.steepnessLimit;
      wavemaker["ursell number"] = d.ursell;
      wavemaker["breaks"] = d.breaks();
    }
  }
  Json scheme = Json::object();
  scheme["source"] = case_.method.source == SourceModel::MPS ? "MPS" : "HS";
  scheme["error compensation"] = case_.method.errorCompensation ? "ECS" : "none";
  scheme["laplacian"] = case_.method.laplacian == LaplacianModel::HigherOrder ? "HL" : "standard";
  scheme["gradient"] = case_.method.gradient == GradientModel::MPS    ? "MPS"
                       : case_.method.gradient == GradientModel::CMPS ? "CMPS"
                                                                 : "difference";
  scheme["gradient correction"] = case_.method.gradientCorrection ? "GC" : "none";
  scheme["stabilizer"] = case_.method.stabilizer == ParticleStabilizer::Collision ? "collision"
                         : case_.method.stabilizer == ParticleStabilizer::Dynamic ? "DS"
                                                                             : "none";
  scheme["surface detection"] =
      case_.method.surfaceDetection == SurfaceDetection::Asymmetry ? "asymmetry" : "number density";
  scheme["space potential"] = case_.method.spacePotential ? "SPP" : "none";
  scheme["shifting"] = case_.method.shifting ? "optimized" : "none";
  scheme["wall source"] = case_.method.wallDivergenceSource ? "divergence" : "full";
  Json summary = Json::object();
  summary["case"] = case_.source;
  summary["method"] = case_.method.name;
  summary["scheme"] = scheme;
  summary["status"] = statusName(statistics_.status);
  summary["failure"] = statistics_.failure;
  summary["ranks"] = comm_->getSize();
  summary["distribution"] = distribution;
  summary["particles"] = particles;
  summary["steps"] = statistics_.steps;
  summary["simulated time"] = statistics_.simulatedTime;
  summary["wall time"] = statistics_.wallSeconds;
  summary["max courant number"] = statistics_.maxCourantNumber;
  summary["isolated particle steps"] = statistics_.isolatedParticleSteps;
  summary["ppe"] = ppe;
  summary["phase seconds"] = phaseSeconds;
  summary["options"] = options;
  summary["probes"] = probes;
  summary["sensors"] = sensors;
  summary["wavemaker"] = wavemaker;
  writeJsonFile(outputDirectory_ + "/summary.json", summary);
}

}  // namespace trimps
