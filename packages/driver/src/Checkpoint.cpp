//! \file Checkpoint.cpp
//! The checkpoint file: particles through writeParticleFile, the run's state as JSON text.
#include "trimps/driver/Checkpoint.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "trimps/distribution/Collective.hpp"
#include "trimps/io/ParticleFile.hpp"
#include "trimps/io/SummaryWriter.hpp"

namespace trimps {

namespace {

namespace fs = std::filesystem;

// Raised when the state's layout changes, so that an old checkpoint is refused, not misread.
constexpr int stateFormat = 1;

// JSON numbers cannot be NaN or infinite (an outer box of the decomposition reaches infinity, a
// residual may be NaN): those are written as strings. Finite doubles round-trip exactly.
Json number(double value) {
  if (std::isfinite(value)) return value;
  if (std::isnan(value)) return "nan";
  return value > 0.0 ? "inf" : "-inf";
}

double numberOf(const Json& value) {
  if (value.is_number()) return value.get<double>();
  const std::string text = value.get<std::string>();
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  throw std::runtime_error("not a number: " + text);
}

Json statisticsJson(const RunStatistics& s) {
  return Json{{"steps", s.steps},
              {"simulated time", number(s.simulatedTime)},
              {"wall seconds", number(s.wallSeconds)},
              {"ppe iterations total", s.ppeIterationsTotal},
              {"ppe iterations max", s.ppeIterationsMax},
              {"preconditioner setups", s.preconditionerSetups},
              {"ppe nonzeros total", s.ppeNonzerosTotal},
              {"ppe failures", s.ppeFailures},
              {"worst relative residual", number(s.worstRelativeResidual)},
              {"isolated particle steps", s.isolatedParticleSteps},
              {"max courant number", number(s.maxCourantNumber)},
              {"migrated particles", s.migratedParticles},
              {"rebalances", s.rebalances},
              {"ghost particles total", number(s.ghostParticlesTotal)},
              {"initial imbalance", number(s.initialImbalance)},
              {"max imbalance", number(s.maxImbalance)},
              {"final imbalance", number(s.finalImbalance)},
              {"failure", s.failure}};
}

RunStatistics statisticsOf(const Json& j) {
  RunStatistics s;
  s.steps = j.at("steps").get<long long>();
  s.simulatedTime = numberOf(j.at("simulated time"));
  s.wallSeconds = numberOf(j.at("wall seconds"));
  s.ppeIterationsTotal = j.at("ppe iterations total").get<long long>();
  s.ppeIterationsMax = j.at("ppe iterations max").get<int>();
  s.preconditionerSetups = j.at("preconditioner setups").get<long long>();
  s.ppeNonzerosTotal = j.at("ppe nonzeros total").get<long long>();
  s.ppeFailures = j.at("ppe failures").get<long long>();
  s.worstRelativeResidual = numberOf(j.at("worst relative residual"));
  s.isolatedParticleSteps = j.at("isolated particle steps").get<long long>();
  s.maxCourantNumber = numberOf(j.at("max courant number"));
  s.migratedParticles = j.at("migrated particles").get<long long>();
  s.rebalances = j.at("rebalances").get<long long>();
  s.ghostParticlesTotal = numberOf(j.at("ghost particles total"));
  s.initialImbalance = numberOf(j.at("initial imbalance"));
  s.maxImbalance = numberOf(j.at("max imbalance"));
  s.finalImbalance = numberOf(j.at("final imbalance"));
  s.failure = j.at("failure").get<std::string>();
  return s;
}

Json phaseTimesJson(const PhaseTimes& t) {
  return Json{{"distribution", number(t.distribution)},
              {"neighbor search", number(t.neighborSearch)},
              {"operators", number(t.operators)},
              {"assembly", number(t.assembly)},
              {"preconditioner setup", number(t.preconditionerSetup)},
              {"solve", number(t.solve)},
              {"output", number(t.output)}};
}

PhaseTimes phaseTimesOf(const Json& j) {
  PhaseTimes t;
  t.distribution = numberOf(j.at("distribution"));
  t.neighborSearch = numberOf(j.at("neighbor search"));
  t.operators = numberOf(j.at("operators"));
  t.assembly = numberOf(j.at("assembly"));
  t.preconditionerSetup = numberOf(j.at("preconditioner setup"));
  t.solve = numberOf(j.at("solve"));
  t.output = numberOf(j.at("output"));
  return t;
}

std::string stateText(const RunState& s) {
  Json boxes = Json::array();
  // A box as its lower then upper bounds on the run's axes (2D boxes span the whole z axis).
  for (const Box& b : s.boxes) {
    Json bounds = Json::array();
    for (int d = 0; d < s.dimension; ++d) bounds.push_back(number(b.lower[d]));
    for (int d = 0; d < s.dimension; ++d) bounds.push_back(number(b.upper[d]));
    boxes.push_back(bounds);
  }
  Json volumes = Json::array();
  for (const CommunicationVolume& v : s.volumes)
    volumes.push_back(Json::array({v.migration, v.ghostBuild, v.haloRefresh}));
  Json restarts = Json::array();
  for (const RestartRecord& r : s.restarts) {
    restarts.push_back(Json{{"step", r.step}, {"time", number(r.time)}, {"ranks", r.ranks}});
  }
  const Json state{{"format", stateFormat},
                   {"time", number(s.time)},
                   {"statistics", statisticsJson(s.statistics)},
                   {"phase times", phaseTimesJson(s.phaseTimes)},
                   {"schedule", Json{{"next snapshot", number(s.schedule.nextSnapshot)},
                                     {"next probe", number(s.schedule.nextProbe)},
                                     {"next checkpoint", number(s.schedule.nextCheckpoint)},
                                     {"fine window entered", s.schedule.fineWindowEntered},
                                     {"checkpoints written", s.schedule.checkpointsWritten}}},
                   {"snapshots", Json{{"count", s.snapshots.count}, {"grid elements", s.snapshots.gridElements}}},
                   {"csv bytes", s.csvBytes},
                   {"ranks", s.ranks},
                   {"boxes", boxes},
                   {"communication volumes", volumes},
                   {"case source", s.caseSource},
                   {"overrides", s.overrides},
                   {"restarts", restarts}};
  return state.dump(1, ' ', false, Json::error_handler_t::replace);
}

RunState stateOf(const std::string& text) {
  const Json j = Json::parse(text);
  if (j.at("format").get<int>() != stateFormat) {
    throw std::runtime_error("checkpoint format " + std::to_string(j.at("format").get<int>()) +
                             ", this trimps reads format " + std::to_string(stateFormat));
  }
  RunState s;
  s.time = numberOf(j.at("time"));
  s.statistics = statisticsOf(j.at("statistics"));
  s.phaseTimes = phaseTimesOf(j.at("phase times"));
  const Json& schedule = j.at("schedule");
  s.schedule.nextSnapshot = numberOf(schedule.at("next snapshot"));
  s.schedule.nextProbe = numberOf(schedule.at("next probe"));
  s.schedule.nextCheckpoint = numberOf(schedule.at("next checkpoint"));
  s.schedule.fineWindowEntered = schedule.at("fine window entered").get<bool>();
  s.schedule.checkpointsWritten = schedule.at("checkpoints written").get<int>();
  s.snapshots.count = j.at("snapshots").at("count").get<int>();
  s.snapshots.gridElements = j.at("snapshots").at("grid elements").get<std::string>();
  s.csvBytes = j.at("csv bytes").get<std::map<std::string, std::uint64_t>>();
  s.ranks = j.at("ranks").get<int>();
  for (const Json& b : j.at("boxes")) {
    const int axes = static_cast<int>(b.size()) / 2;
    if (axes != 2 && axes != 3)
      throw std::runtime_error("a decomposition box has " + std::to_string(b.size()) + " bounds");
    s.dimension = axes;
    Box box;
    for (int d = 0; d < Box::axes; ++d) {
      box.lower[d] = d < axes ? numberOf(b.at(d)) : -std::numeric_limits<double>::infinity();
      box.upper[d] = d < axes ? numberOf(b.at(axes + d)) : std::numeric_limits<double>::infinity();
    }
    s.boxes.push_back(box);
  }
  for (const Json& v : j.at("communication volumes")) {
    s.volumes.push_back(
        CommunicationVolume{v.at(0).get<long long>(), v.at(1).get<long long>(), v.at(2).get<long long>()});
  }
  s.caseSource = j.at("case source").get<std::string>();
  s.overrides = j.at("overrides").get<std::vector<std::string>>();
  for (const Json& r : j.at("restarts")) {
    s.restarts.push_back(
        RestartRecord{r.at("step").get<long long>(), numberOf(r.at("time")), r.at("ranks").get<int>()});
  }
  return s;
}

// checkpoint_<step, 12 digits>.h5: the names sort by step.
std::string checkpointFileName(long long step) {
  char name[64];
  std::snprintf(name, sizeof(name), "checkpoint_%012lld.h5", step);
  return name;
}

//! The complete checkpoints in directory, oldest first (temporary files left by a failed write are
//! not among them).
std::vector<fs::path> listCheckpoints(const fs::path& directory) {
  std::vector<fs::path> found;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    long long step = -1;
    if (std::sscanf(name.c_str(), "checkpoint_%lld.h5", &step) == 1 && name == checkpointFileName(step)) {
      found.push_back(entry.path());
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

//! Rank 0's text on every rank.
std::string broadcastText(const Comm& comm, std::string text) {
  long long size = static_cast<long long>(text.size());
  Teuchos::broadcast(comm, 0, &size);
  text.resize(static_cast<std::size_t>(size));
  if (size > 0) Teuchos::broadcast(comm, 0, static_cast<int>(size), text.data());
  return text;
}

}  // namespace

std::string checkpointDirectory(const std::string& runDirectory) {
  return (fs::path(runDirectory) / "checkpoints").string();
}

template <int Dim>
std::string writeCheckpoint(const std::string& runDirectory, const DistributedParticles<Dim>& particles, RunState state,
                            const std::string& caseText, const Teuchos::RCP<const Comm>& comm) {
  const int ranks = comm->getSize();
  state.dimension = Dim;
  state.ranks = ranks;
  state.boxes = particles.decomposition().boxes();
  const CommunicationVolume mine = particles.communicationVolume();
  const long long local[3] = {mine.migration, mine.ghostBuild, mine.haloRefresh};
  std::vector<long long> all(3 * static_cast<std::size_t>(ranks));
  Teuchos::gatherAll(*comm, 3, local, 3 * ranks, all.data());
  state.volumes.clear();
  for (int r = 0; r < ranks; ++r)
    state.volumes.push_back(CommunicationVolume{all[3 * r], all[3 * r + 1], all[3 * r + 2]});
  // The file's metadata must be the same on every rank: rank 0's state goes into it.
  const std::string text = broadcastText(*comm, stateText(state));

  const fs::path directory = checkpointDirectory(runDirectory);
  agreeOnFailure(*comm, [&] {
    if (comm->getRank() == 0) fs::create_directories(directory);
  });
  std::vector<int> owners;
  const HostParticles<Dim> block = particles.ownedInGlobalIdOrder(&owners);
  const fs::path path = directory / checkpointFileName(state.statistics.steps);
  const std::string temporary = path.string() + ".tmp";
  ParticleFileExtras extras;
  extras.owner = &owners;
  extras.texts = {{"state", text}, {"case", caseText}};
  try {
    writeParticleFile(temporary, block, state.time, comm, extras);
  } catch (...) {
    if (comm->getRank() == 0) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
    }
    throw;
  }
  agreeOnFailure(*comm, [&] {
    if (comm->getRank() != 0) return;
    fs::rename(temporary, path);
    // The newest two stay: should the newest be damaged later, the one before it still restarts.
    const std::vector<fs::path> kept = listCheckpoints(directory);
    for (std::size_t k = 0; k + 2 < kept.size(); ++k) fs::remove(kept[k]);
  });
  return path.string();
}

int newestCheckpointDimension(const std::string& runDirectory) {
  const fs::path directory = checkpointDirectory(runDirectory);
  const std::vector<fs::path> found = listCheckpoints(directory);
  if (found.empty()) return 2;  // readNewestCheckpoint says what is missing
  try {
    return particleFileDimension(found.back().string());
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read the checkpoint '" + found.back().string() + "': " + e.what());
  }
}

template <int Dim>
Checkpoint<Dim> readNewestCheckpoint(const std::string& runDirectory) {
  const fs::path directory = checkpointDirectory(runDirectory);
  const std::vector<fs::path> found = listCheckpoints(directory);
  if (found.empty()) {
    throw std::runtime_error("no checkpoint in '" + directory.string() +
                             "' (a run writes them with output/checkpoint interval or checkpoint wall minutes, and "
                             "when it is interrupted)");
  }
  Checkpoint<Dim> checkpoint;
  checkpoint.path = found.back().string();
  try {
    ParticleFileContents<Dim> contents = readParticleFile<Dim>(checkpoint.path, {"state", "case"});
    if (!contents.texts.count("state") || !contents.texts.count("case") || contents.owner.empty()) {
      throw std::runtime_error("not a checkpoint (no /state, /case or /owner)");
    }
    checkpoint.state = stateOf(contents.texts["state"]);
    checkpoint.caseText = contents.texts["case"];
    checkpoint.particles = contents.particles;
    checkpoint.owner = std::move(contents.owner);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read the checkpoint '" + checkpoint.path + "': " + e.what());
  }
  return checkpoint;
}

template std::string writeCheckpoint(const std::string&, const DistributedParticles<2>&, RunState, const std::string&,
                                     const Teuchos::RCP<const Comm>&);
template std::string writeCheckpoint(const std::string&, const DistributedParticles<3>&, RunState, const std::string&,
                                     const Teuchos::RCP<const Comm>&);
template Checkpoint<2> readNewestCheckpoint(const std::string&);
template Checkpoint<3> readNewestCheckpoint(const std::string&);

}  // namespace trimps
