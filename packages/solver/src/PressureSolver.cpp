//! \file PressureSolver.cpp
#include "trimps/solver/PressureSolver.hpp"

#include <BelosLinearProblem.hpp>
#include <BelosPseudoBlockCGSolMgr.hpp>
#include <BelosTpetraAdapter.hpp>
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <MueLu_MasterList.hpp>
#include <Teuchos_Time.hpp>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace trimps {

namespace {

using LinearProblem = Belos::LinearProblem<Scalar, MultiVector, Operator>;
using ConjugateGradient = Belos::PseudoBlockCGSolMgr<Scalar, MultiVector, Operator>;

std::string namesOf(const Teuchos::ParameterList& list) {
  std::ostringstream names;
  bool first = true;
  for (auto it = list.begin(); it != list.end(); ++it) {
    names << (first ? "" : ", ") << "'" << list.name(it) << "'";
    first = false;
  }
  return names.str();
}

// MueLu accepts sublists such as "smoother: params", "level 1" or "repartition: params".
bool isMueLuSublistName(const std::string& name) {
  const std::string suffix = "params";
  const bool endsWithParams = name.size() >= suffix.size() &&
                              name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  return endsWithParams || name.rfind("level ", 0) == 0 || name == "user data";
}

}  // namespace

Teuchos::ParameterList defaultBelosParameters() {
  Teuchos::ParameterList p("Belos");
  p.set("Convergence Tolerance", 1.0e-8);
  p.set("Maximum Iterations", 500);
  p.set("Implicit Residual Scaling", "Norm of RHS");
  p.set("Verbosity", static_cast<int>(Belos::Errors));
  return p;
}

Teuchos::ParameterList defaultMueLuParameters() {
  Teuchos::ParameterList p("MueLu");
  p.set("verbosity", "none");
  p.set("multigrid algorithm", "sa");
  // Symmetric Gauss-Seidel keeps the preconditioner symmetric positive definite, as CG needs.
  // Chebyshev needed twice the iterations here and, with an underestimated largest eigenvalue,
  // once made the preconditioner indefinite (Belos: non-positive p^T A p) in a hydrostatic run.
  p.set("smoother: type", "RELAXATION");
  Teuchos::ParameterList smoother;
  smoother.set("relaxation: type", "Symmetric Gauss-Seidel");
  smoother.set("relaxation: sweeps", 1);
  p.set("smoother: params", smoother);
  p.set("coarse: type", "KLU2");
  p.set("coarse: max size", 500);
  p.set("repartition: enable", true);
  p.set("repartition: partitioner", "zoltan2");
  p.set("repartition: start level", 1);
  p.set("repartition: min rows per proc", 4000);
  p.set("repartition: max imbalance", 1.2);
  return p;
}

namespace {

// Compares a given value's type with the type of the library's own default for that key.
// Returns "" when they fit (an int for a double fits), else the problem.
std::string typeProblem(const Teuchos::ParameterEntry& given, const Teuchos::ParameterEntry& valid) {
  const auto& g = given.getAny(false);
  const auto& v = valid.getAny(false);
  if (g.type() == v.type()) return "";
  if (v.type() == typeid(double) && g.type() == typeid(int)) return "";
  return std::string("expected a value of type ") + v.typeName() + ", got " + g.typeName();
}

void checkList(const Teuchos::ParameterList& given, const Teuchos::ParameterList& valid, const std::string& listName,
               bool (*isAllowedSublist)(const std::string&)) {
  for (auto it = given.begin(); it != given.end(); ++it) {
    const std::string& key = given.name(it);
    if (given.isSublist(key) && isAllowedSublist(key)) continue;
    if (!valid.isParameter(key)) {
      const std::string hint = listName == "Belos" ? "valid: " + namesOf(valid)
                                                   : "see MueLu's user guide for the valid names, e.g. 'smoother: type', "
                                                     "'coarse: type', 'aggregation: drop tol', 'repartition: enable'";
      throw SolverParameterError(listName, key, "unknown " + listName + " parameter (" + hint + ")");
    }
    const std::string problem = typeProblem(given.getEntry(key), valid.getEntry(key));
    if (!problem.empty()) throw SolverParameterError(listName, key, problem);
  }
}

bool noSublists(const std::string&) { return false; }

void convertIntegersToReals(Teuchos::ParameterList& given, const Teuchos::ParameterList& valid) {
  for (auto it = given.begin(); it != given.end(); ++it) {
    const std::string& key = given.name(it);
    if (given.isSublist(key) || !valid.isParameter(key)) continue;
    if (valid.getEntry(key).getAny(false).type() == typeid(double) && given.getEntry(key).getAny(false).type() == typeid(int)) {
      given.set(key, static_cast<double>(given.get<int>(key)));
    }
  }
}

}  // namespace

void validateSolverParameters(const Teuchos::ParameterList& belos, const Teuchos::ParameterList& muelu) {
  checkList(belos, *ConjugateGradient().getValidParameters(), "Belos", noSublists);
  checkList(muelu, *MueLu::MasterList::List(), "MueLu", isMueLuSublistName);
}

void normalizeSolverParameters(Teuchos::ParameterList& belos, Teuchos::ParameterList& muelu) {
  validateSolverParameters(belos, muelu);
  convertIntegersToReals(belos, *ConjugateGradient().getValidParameters());
  convertIntegersToReals(muelu, *MueLu::MasterList::List());
}

struct PressureSolver::Persistent {
  Teuchos::RCP<LinearProblem> problem;
  Teuchos::RCP<ConjugateGradient> conjugateGradient;
  Teuchos::RCP<MueLu::TpetraOperator<Scalar, LocalOrdinal, GlobalOrdinal, Node>> preconditioner;
  Teuchos::RCP<const Map> rowMap;  // of the matrix the preconditioner was built for
};

PressureSolver::PressureSolver(const Teuchos::ParameterList& belos, const Teuchos::ParameterList& muelu)
    : belos_(belos), muelu_(muelu), persistent_(std::make_unique<Persistent>()) {
  normalizeSolverParameters(belos_, muelu_);
}

PressureSolver::~PressureSolver() = default;

double PressureSolver::tolerance() const { return belos_.get<double>("Convergence Tolerance"); }

SolveReport PressureSolver::solve(const Teuchos::RCP<const CrsMatrix>& matrix, const Teuchos::RCP<const Vector>& rhs,
                                  const Teuchos::RCP<Vector>& x, const Teuchos::RCP<MultiVector>& coordinates) {
  SolveReport report;
  const double rhsNorm = rhs->norm2();
  if (rhsNorm == 0.0) {  // A is SPD, so x = 0 is the solution; CG scaled by ||b|| would divide by 0
    x->putScalar(0.0);
    report.converged = true;
    return report;
  }

  Teuchos::Time setupTimer("setup"), solveTimer("solve");
  setupTimer.start();
  auto& kept = *persistent_;
  const auto nonConstMatrix = Teuchos::rcp_const_cast<CrsMatrix>(matrix);
  // Particles that change owner change the row map. The hierarchy is built anew for each matrix,
  // with this step's coordinates on level 0 (the repartitioning reads them); when the row map
  // changed, the Belos problem, which keeps vectors of the old map, is made anew as well.
  // Map::isSameAs is collective.
  //
  // Anew, not MueLu::ReuseTpetraPreconditioner: in Trilinos 13.2 the reuse path re-checks its cached
  // level vectors with Map::isSameAs, a collective call made only on ranks whose cached vector of
  // that level exists. When repartitioning moves a coarse level to other ranks between two set-ups,
  // one rank enters the all-reduce and the other never does: the run hangs (seen on 2 ranks in the
  // flip-through flume at l0 = 4 mm, step 101, right after the first particle changed owner). A
  // new hierarchy has no cached vectors, and the set-up work is the same ("reuse: type" none).
  const bool sameRows = !kept.rowMap.is_null() && matrix->getRowMap()->isSameAs(*kept.rowMap);
  kept.rowMap = matrix->getRowMap();
  {
    Teuchos::ParameterList mueluParameters = muelu_;
    // On several ranks the fine level must not be the coarse level: a direct coarse solve of a level
    // spread over ranks gives a wrong preconditioner and CG stalls (measured: residual 1.7 after 500
    // iterations on a 200-unknown tank on 2 ranks). Below "coarse: max size" the hierarchy would be
    // that single level, so the coarse size is lowered to force one aggregation level, whose
    // coarse matrix repartitioning then moves to one rank.
    const auto rows = static_cast<long long>(matrix->getGlobalNumRows());
    const int maxCoarse = mueluParameters.get<int>("coarse: max size", 2000);
    if (matrix->getComm()->getSize() > 1 && rows <= maxCoarse) {
      mueluParameters.set("coarse: max size", static_cast<int>(std::max<long long>(1, rows / 8)));
    }
    mueluParameters.sublist("user data").set("Coordinates", coordinates);
    const Teuchos::RCP<Operator> asOperator = nonConstMatrix;
    kept.preconditioner = MueLu::CreateTpetraPreconditioner(asOperator, mueluParameters);
  }
  setupTimer.stop();

  solveTimer.start();
  const Teuchos::RCP<Operator> matrixOperator = nonConstMatrix;
  // Belos::LinearProblem keeps its residual vectors across setProblem() as long as the column count
  // matches, whatever their map: a new row map needs a new problem.
  if (kept.problem.is_null() || !sameRows) {
    kept.problem = Teuchos::rcp(new LinearProblem(matrixOperator, x, rhs));
    if (kept.conjugateGradient.is_null()) {
      kept.conjugateGradient = Teuchos::rcp(new ConjugateGradient());
      kept.conjugateGradient->setParameters(Teuchos::rcp(new Teuchos::ParameterList(belos_)));
    }
  } else {
    kept.problem->setOperator(matrixOperator);
    kept.problem->setLHS(x);
    kept.problem->setRHS(rhs);
  }
  kept.problem->setRightPrec(kept.preconditioner);
  if (!kept.problem->setProblem()) throw std::runtime_error("PressureSolver: Belos rejected the linear problem");
  ConjugateGradient& solver = *kept.conjugateGradient;
  solver.setProblem(kept.problem);
  Belos::ReturnType result = Belos::Unconverged;
  try {
    result = solver.solve();
  } catch (const std::exception& e) {
    // A breakdown (e.g. a non-positive p^T A p) is a failed solve for the failure policy, not a crash.
    // Teuchos exceptions carry file and line first; the last line says what happened.
    std::string message = e.what();
    while (!message.empty() && message.back() == '\n') message.pop_back();
    const auto lastLine = message.rfind('\n');
    report.breakdown = lastLine == std::string::npos ? message : message.substr(lastLine + 1);
  }
  solveTimer.stop();

  // The true residual, not Belos's recurrence: this is the number the failure policy trusts.
  Vector residual(matrix->getRangeMap());
  matrix->apply(*x, residual);
  residual.update(1.0, *rhs, -1.0);
  report.relativeResidual = residual.norm2() / rhsNorm;
  report.iterations = solver.getNumIters();
  report.converged = (result == Belos::Converged);
  report.setupSeconds = setupTimer.totalElapsedTime();
  report.solveSeconds = solveTimer.totalElapsedTime();
  return report;
}

}  // namespace trimps
