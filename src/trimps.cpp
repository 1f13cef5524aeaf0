//! \file trimps.cpp
//! The `trimps` program: parses the command line, reads and validates the case, runs it.
//! Exit codes: 0 success, 2 bad input (nothing written) or output that failed before the first step, 3 failed
//! run (summary.json says why; also when the set-up ran out of memory, once the output directory is known),
//! 4 interrupted by SIGINT or SIGTERM (a checkpoint written: trimps --restart continues the run).
#include <Kokkos_Core.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <mpi.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "trimps/case/CaseError.hpp"
#include "trimps/case/CaseSchema.hpp"
#include "trimps/driver/RunDirectory.hpp"
#include "trimps/driver/Simulation.hpp"

namespace {

constexpr int exitSuccess = 0;
constexpr int exitUsage = 2;
constexpr int exitRunFailed = 3;
constexpr int exitInterrupted = 4;

const char* usage =
    "usage: trimps CASE.yaml [--output DIR] [--set key=value ...] [--quiet] [--preview] [--overwrite]\n"
    "       trimps --restart RUN_DIR [--set key=value ...] [--quiet]   continue RUN_DIR's run\n"
    "       trimps --describe-case     print the case-file reference (Markdown)\n"
    "       trimps --help\n"
    "\n"
    "Runs a 2D MPS / CMPS / CMPS-HS free-surface flow case. CASE.yaml has one top-level key,\n"
    "'trimps'; --set overrides a key by its path below it, e.g. --set method=MPS\n"
    "--set time/end=0.5 --set solver/Belos/Maximum\\ Iterations=200.\n"
    "Writes DIR (default: the case's output/directory): particles.xdmf + snapshots/*.h5\n"
    "(open the .xdmf in ParaView), probes.csv and summary.json.\n"
    "A run into a directory holding another run's files is refused: --overwrite removes those\n"
    "files first (only the files TriMPS writes; the directory and any other file stay).\n"
    "--preview writes only the initial particles (preview.h5 + preview.xdmf, and preview.png,\n"
    "coloured by kind) and exits: check a case before running it. It touches no run's files.\n"
    "--restart continues the run in RUN_DIR from its newest checkpoint (output/checkpoint interval,\n"
    "checkpoint wall minutes, or SIGINT/SIGTERM write them), e.g. with --set time/end=2.0.\n"
    "SIGINT or SIGTERM: the run writes a checkpoint and summary.json, then exits 4; a second\n"
    "signal ends it at once.\n"
    "Exit codes: 0 success, 2 bad input (nothing written), 3 failed run, 4 interrupted.\n"
    "In parallel: mpirun -np N trimps CASE.yaml\n";

struct CommandLine {
  std::string casePath;
  std::string outputDirectory;
  std::string restartDirectory;
  std::vector<std::string> overrides;
  bool quiet = false;
  bool help = false;
  bool describe = false;
  bool preview = false;
  bool overwrite = false;  //!< replace another run's files in the output directory
};

// The first SIGINT or SIGTERM asks the run to stop at a checkpoint; a second one ends it at once.
volatile std::sig_atomic_t stopSignal = 0;

extern "C" void onStopSignal(int signal) {
  if (stopSignal != 0) _exit(128 + signal);
  stopSignal = signal;
}

void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

CommandLine parse(int argc, char** argv) {
  CommandLine c;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    auto value = [&](const std::string& option) {
      if (k + 1 >= argc) throw trimps::CaseError(option + " needs a value");
      return std::string(argv[++k]);
    };
    if (arg == "--help" || arg == "-h") c.help = true;
    else if (arg == "--describe-case") c.describe = true;
    else if (arg == "--quiet") c.quiet = true;
    else if (arg == "--preview") c.preview = true;
    else if (arg == "--overwrite") c.overwrite = true;
    else if (arg == "--output" || arg == "-o") c.outputDirectory = value(arg);
    else if (arg == "--set") c.overrides.push_back(value(arg));
    else if (arg == "--restart") c.restartDirectory = value(arg);
    else if (arg.rfind("--", 0) == 0) throw trimps::CaseError("unknown option " + arg);
    else if (c.casePath.empty()) c.casePath = arg;
    else throw trimps::CaseError("more than one case file given (" + c.casePath + ", " + arg + ")");
  }
  if (!c.restartDirectory.empty() && !c.casePath.empty())
    throw trimps::CaseError("--restart takes the run directory, not a case file (" + c.casePath + ")");
  if (!c.restartDirectory.empty() && !c.outputDirectory.empty())
    throw trimps::CaseError("--restart continues the run in its own directory: --output is not allowed");
  if (!c.help && !c.describe && c.casePath.empty() && c.restartDirectory.empty())
    throw trimps::CaseError("no case file given");
  return c;
}

// A set-up that ran out of memory: said plainly, and in summary.json when the output directory is known.
int outOfMemory(const std::exception& e, const std::string& casePath, const std::string& directory,
                const trimps::Comm& comm) {
  const std::string failure = "out of memory while setting up the run: " + trimps::firstLine(e);
  if (comm.getRank() == 0) std::cerr << "trimps: error: " << failure << "\n";
  if (directory.empty()) return exitRunFailed;
  try {
    trimps::writeSetupFailureSummary(directory, casePath, trimps::RunStatus::OutOfMemory, failure, comm);
  } catch (const std::exception& summaryError) {
    if (comm.getRank() == 0) std::cerr << "trimps: could not write summary.json: " << summaryError.what() << "\n";
  }
  return exitRunFailed;
}

// What runProgram has worked out before a Simulation exists: the command, the described case and
// the options to run it with.
struct Prepared {
  CommandLine command;
  trimps::CaseDescription description;
  trimps::SimulationOptions options;
};

// Sets up and runs the Simulation of the case's dimension; outputDirectory is where a set-up that runs
// out of memory leaves its summary.json.
template <int Dim>
int runSimulation(Prepared prepared, const std::string& outputDirectory, const Teuchos::RCP<const trimps::Comm>& comm) {
  const bool root = comm->getRank() == 0;
  const CommandLine& command = prepared.command;
  std::unique_ptr<trimps::Simulation<Dim>> simulation;
  try {
    simulation = std::make_unique<trimps::Simulation<Dim>>(std::move(prepared.description), comm, prepared.options);
    if (!command.preview) {
      const auto mode = !command.restartDirectory.empty() ? trimps::RunDirectoryMode::Restart
                        : command.overwrite               ? trimps::RunDirectoryMode::Overwrite
                                                          : trimps::RunDirectoryMode::Fresh;
      trimps::prepareRunDirectory(simulation->outputDirectory(), mode, *comm);
    }
  } catch (const trimps::CaseError& e) {
    if (root) std::cerr << "trimps: error: " << e.what() << "\n";
    return exitUsage;
  } catch (const std::exception& e) {
    if (!trimps::isOutOfMemory(e)) throw;
    return outOfMemory(e, command.casePath, outputDirectory, *comm);
  }
  if (root) {
    const auto counts = simulation->particleCounts();
    std::cout << "trimps: " << command.casePath << ": " << (Dim == 3 ? "3D, " : "") << "method "
              << simulation->validatedCase().template get<std::string>("method") << ", " << counts.fluid << " fluid + "
              << counts.wall << " wall + " << counts.dummy << " dummy particles, " << comm->getSize()
              << " rank(s), output in " << std::filesystem::absolute(simulation->outputDirectory()).string()
              << std::endl;
  }
  trimps::RunStatus status = trimps::RunStatus::Completed;
  try {
    if (command.preview) {
      const std::string png = simulation->preview();
      if (root) std::cout << "trimps: preview written: " << std::filesystem::absolute(png).string() << std::endl;
      return exitSuccess;
    }
    installStopHandlers();
    status = simulation->run();
  } catch (const trimps::CaseError& e) {  // the output failed before the first step
    if (root) std::cerr << "trimps: error: " << e.what() << "\n";
    return exitUsage;
  } catch (const std::exception& e) {  // out of memory before the first step: the run records its own
    if (!trimps::isOutOfMemory(e)) throw;
    return outOfMemory(e, command.casePath, outputDirectory, *comm);
  }
  if (root) {
    const auto& s = simulation->statistics();
    const char* outcome = status == trimps::RunStatus::Completed     ? "completed"
                          : status == trimps::RunStatus::Interrupted ? "interrupted"
                                                                     : "FAILED";
    std::cout << "trimps: " << outcome << " after " << s.steps << " steps, t = " << s.simulatedTime << " s, "
              << s.wallSeconds << " s wall, PPE "
              << (s.steps ? static_cast<double>(s.ppeIterationsTotal) / s.steps : 0.0) << " it/step (max "
              << s.ppeIterationsMax << ", failures " << s.ppeFailures << ")" << std::endl;
  }
  if (status == trimps::RunStatus::Interrupted) {
    if (root) {
      std::cout << "trimps: checkpoint written; continue with: "
                << (comm->getSize() > 1 ? "mpirun -np " + std::to_string(comm->getSize()) + " " : std::string())
                << "trimps --restart " << std::filesystem::absolute(simulation->outputDirectory()).string()
                << std::endl;
    }
    return exitInterrupted;
  }
  return status == trimps::RunStatus::Completed ? exitSuccess : exitRunFailed;
}

// The newest checkpoint of the run directory, of its dimension, into options; returns its case text,
// case path and overrides through the references.
void readRestart(const std::string& directory, trimps::SimulationOptions& options, std::string& caseText,
                 std::string& casePath, std::vector<std::string>& overrides) {
  auto take = [&](const auto& checkpoint) {
    if (checkpoint->caseText.empty()) throw trimps::CaseError("--restart: the checkpoint holds no case text");
    casePath = checkpoint->state.caseSource;
    caseText = checkpoint->caseText;
    overrides = checkpoint->state.overrides;
  };
  try {
    if (trimps::newestCheckpointDimension(directory) == 3) {
      options.restart3D = std::make_shared<trimps::Checkpoint<3>>(trimps::readNewestCheckpoint<3>(directory));
    } else {
      options.restart = std::make_shared<trimps::Checkpoint<2>>(trimps::readNewestCheckpoint<2>(directory));
    }
  } catch (const std::runtime_error& e) {
    throw trimps::CaseError(std::string("--restart: ") + e.what());
  }
  if (options.restart3D) take(options.restart3D);
  else take(options.restart);
}

int runProgram(int argc, char** argv, const Teuchos::RCP<const trimps::Comm>& comm) {
  const bool root = comm->getRank() == 0;
  Prepared prepared;
  CommandLine& command = prepared.command;
  trimps::SimulationOptions& options = prepared.options;
  std::string outputDirectory;  // known once the case's keys are checked
  try {
    command = parse(argc, argv);
    if (command.help || command.describe) {
      if (root) std::cout << (command.help ? usage : trimps::describeCaseSchema());
      return exitSuccess;
    }
    std::string caseText;
    std::vector<std::string> overrides;
    if (!command.restartDirectory.empty()) {
      // The case as the run was made: its text and overrides from the checkpoint, then the new ones.
      readRestart(command.restartDirectory, options, caseText, command.casePath, overrides);
      options.outputDirectory = command.restartDirectory;
    } else {
      caseText = trimps::readCaseFileText(command.casePath);
      options.outputDirectory = command.outputDirectory;
    }
    overrides.insert(overrides.end(), command.overrides.begin(), command.overrides.end());
    Teuchos::ParameterList caseList = trimps::readCaseText(caseText, command.casePath);
    for (const auto& assignment : overrides) {
      try {
        trimps::applyOverride(caseList, assignment);
      } catch (const trimps::CaseError& e) {
        throw trimps::CaseError(command.casePath + ": " + e.what());
      }
    }
    // The directory as Simulation chooses it, before the particles are generated: a set-up that runs out
    // of memory leaves its summary.json there.
    outputDirectory =
        options.outputDirectory.empty()
            ? trimps::validateCaseKeys(caseList, command.casePath).sublist("output").get<std::string>("directory")
            : options.outputDirectory;
    options.caseSource = command.casePath;
    options.quiet = command.quiet;
    options.caseText = caseText;
    options.overrides = overrides;
    options.stopRequested = [] { return stopSignal != 0; };
    prepared.description = trimps::describeCase(caseList, command.casePath);
  } catch (const trimps::CaseError& e) {
    if (root) std::cerr << "trimps: error: " << e.what() << "\n" << (command.casePath.empty() ? usage : "");
    return exitUsage;
  } catch (const std::exception& e) {
    if (!trimps::isOutOfMemory(e)) throw;
    return outOfMemory(e, command.casePath, outputDirectory, *comm);
  }
  // One code path per dimension, chosen here once.
  if (prepared.description.dimension == 3) return runSimulation<3>(std::move(prepared), outputDirectory, comm);
  return runSimulation<2>(std::move(prepared), outputDirectory, comm);
}

}  // namespace

int main(int argc, char** argv) {
  // Open MPI's shared-memory shared-file-pointer component maps a file in the session directory
  // whenever MPI-IO opens a file, and prints "unable to open file for mmap" when runs started at
  // once share that directory and one removes it first. HDF5 never uses shared file pointers, so
  // the component is left out (unless the user chose the components).
  setenv("OMPI_MCA_sharedfp", "^sm", /*overwrite=*/0);
  MPI_Init(&argc, &argv);
  int code = 0;
  {
    // Kokkos gets no arguments: its own --help would print before ours, and the Serial backend
    // takes no options worth exposing.
    Kokkos::ScopeGuard kokkos;
    const auto comm = Teuchos::DefaultComm<int>::getComm();
    try {
      code = runProgram(argc, argv, comm);
    } catch (const std::exception& e) {
      std::cerr << "trimps: error: " << (trimps::isOutOfMemory(e) ? "out of memory: " + trimps::firstLine(e) : e.what())
                << "\n";
      code = exitRunFailed;
    }
  }
  MPI_Finalize();
  return code;
}
