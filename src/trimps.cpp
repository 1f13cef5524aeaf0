//! \file trimps.cpp
//! The `trimps` program: parses the command line, reads and validates the case, runs it.
//! Exit codes: 0 success, 2 bad input (nothing written), 3 failed run (summary.json says why).
#include <Kokkos_Core.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <mpi.h>

#include <filesystem>
#include <iostream>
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

const char* usage =
    "usage: trimps CASE.yaml [--output DIR] [--set key=value ...] [--quiet] [--preview] [--overwrite]\n"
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
    "Exit codes: 0 success, 2 bad input (nothing written), 3 failed run.\n"
    "In parallel: mpirun -np N trimps CASE.yaml\n";

struct CommandLine {
  std::string casePath;
  std::string outputDirectory;
  std::vector<std::string> overrides;
  bool quiet = false;
  bool help = false;
  bool describe = false;
  bool preview = false;
  bool overwrite = false;  //!< replace another run's files in the output directory
};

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
    else if (arg.rfind("--", 0) == 0) throw trimps::CaseError("unknown option " + arg);
    else if (c.casePath.empty()) c.casePath = arg;
    else throw trimps::CaseError("more than one case file given (" + c.casePath + ", " + arg + ")");
  }
  if (!c.help && !c.describe && c.casePath.empty()) throw trimps::CaseError("no case file given");
  return c;
}

int runProgram(int argc, char** argv, const Teuchos::RCP<const trimps::Comm>& comm) {
  const bool root = comm->getRank() == 0;
  CommandLine command;
  std::unique_ptr<trimps::Simulation> simulation;
  try {
    command = parse(argc, argv);
    if (command.help || command.describe) {
      if (root) std::cout << (command.help ? usage : trimps::describeCaseSchema());
      return exitSuccess;
    }
    Teuchos::ParameterList caseList = trimps::readCaseFile(command.casePath);
    for (const auto& assignment : command.overrides) {
      try {
        trimps::applyOverride(caseList, assignment);
      } catch (const trimps::CaseError& e) {
        throw trimps::CaseError(command.casePath + ": " + e.what());
      }
    }
    trimps::SimulationOptions options;
    options.caseSource = command.casePath;
    options.outputDirectory = command.outputDirectory;
    options.quiet = command.quiet;
    simulation = std::make_unique<trimps::Simulation>(caseList, comm, options);
    if (!command.preview) {
      const auto mode = command.overwrite ? trimps::RunDirectoryMode::Overwrite : trimps::RunDirectoryMode::Fresh;
      trimps::prepareRunDirectory(simulation->outputDirectory(), mode, *comm);
    }
  } catch (const trimps::CaseError& e) {
    if (root) std::cerr << "trimps: error: " << e.what() << "\n" << (command.casePath.empty() ? usage : "");
    return exitUsage;
  }
  if (root) {
    const auto counts = simulation->particleCounts();
    std::cout << "trimps: " << command.casePath << ": method " << simulation->validatedCase().get<std::string>("method")
              << ", " << counts.fluid << " fluid + " << counts.wall << " wall + " << counts.dummy
              << " dummy particles, " << comm->getSize() << " rank(s), output in "
              << std::filesystem::absolute(simulation->outputDirectory()).string() << std::endl;
  }
  if (command.preview) {
    const std::string png = simulation->preview();
    if (root) std::cout << "trimps: preview written: " << std::filesystem::absolute(png).string() << std::endl;
    return exitSuccess;
  }
  const trimps::RunStatus status = simulation->run();
  if (root) {
    const auto& s = simulation->statistics();
    std::cout << "trimps: " << (status == trimps::RunStatus::Completed ? "completed" : "FAILED") << " after " << s.steps
              << " steps, t = " << s.simulatedTime << " s, " << s.wallSeconds << " s wall, PPE "
              << (s.steps ? static_cast<double>(s.ppeIterationsTotal) / s.steps : 0.0) << " it/step (max "
              << s.ppeIterationsMax << ", failures " << s.ppeFailures << ")" << std::endl;
  }
  return status == trimps::RunStatus::Completed ? exitSuccess : exitRunFailed;
}

}  // namespace

int main(int argc, char** argv) {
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
      std::cerr << "trimps: error: " << e.what() << "\n";
      code = exitRunFailed;
    }
  }
  MPI_Finalize();
  return code;
}
