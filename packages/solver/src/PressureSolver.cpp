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
  const bool endsWithParams =
      name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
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
  // Weak connections (the MPS weight r_e/r - 1 is small at the stencil's edge) left out of the
  // aggregation graph give better aggregates: at l0 = 1 mm in the dam break, 11.1 instead of 14.5
  // CG iterations and 11 % less set-up + solve time (README, "Smoothers and coarsening").
  p.set("aggregation: drop tol", 0.01);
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
      const std::string hint = listName == "Belos"
                                   ? "valid: " + namesOf(valid)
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
    if (valid.getEntry(key).getAny(false).type() == typeid(double) &&
        given.getEntry(key).getAny(false).type() == typeid(int)) {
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

namespace {

using Preconditioner = MueLu::TpetraOperator<Scalar, LocalOrdinal, GlobalOrdinal, Node>;

//! A preconditioner built on other rows (the same global indices, other owners) applied to vectors
//! of these rows: the input is moved to the preconditioner's rows, and the result back. Only the
//! entries of particles that changed owner since the set-up travel.
class RedistributedOperator : public Operator {
 public:
  RedistributedOperator(Teuchos::RCP<const Operator> inner, Teuchos::RCP<const Map> rows)
      : inner_(std::move(inner)),
        rows_(std::move(rows)),
        toInner_(Teuchos::rcp(new Import(rows_, inner_->getDomainMap()))) {}

  Teuchos::RCP<const Map> getDomainMap() const override { return rows_; }
  Teuchos::RCP<const Map> getRangeMap() const override { return rows_; }
  const Teuchos::RCP<const Map>& rows() const { return rows_; }

  void apply(const MultiVector& x, MultiVector& y, Teuchos::ETransp mode = Teuchos::NO_TRANS,
             Scalar alpha = Teuchos::ScalarTraits<Scalar>::one(),
             Scalar beta = Teuchos::ScalarTraits<Scalar>::zero()) const override {
    const size_t columns = x.getNumVectors();
    if (innerX_.is_null() || innerX_->getNumVectors() != columns) {
      innerX_ = Teuchos::rcp(new MultiVector(inner_->getDomainMap(), columns, false));
      innerY_ = Teuchos::rcp(new MultiVector(inner_->getRangeMap(), columns, false));
      result_ = Teuchos::rcp(new MultiVector(rows_, columns, false));
    }
    innerX_->doImport(x, *toInner_, Tpetra::INSERT);
    inner_->apply(*innerX_, *innerY_, mode);
    result_->doExport(*innerY_, *toInner_, Tpetra::INSERT);  // the import, in reverse
    y.update(alpha, *result_, beta);
  }

 private:
  Teuchos::RCP<const Operator> inner_;
  Teuchos::RCP<const Map> rows_;
  Teuchos::RCP<const Import> toInner_;
  mutable Teuchos::RCP<MultiVector> innerX_, innerY_, result_;
};

//! Collective: true when a and b are the same rows on every rank. The same object on every rank
//! needs one reduction; otherwise Map::isSameAs compares them (collective, so every rank calls it).
bool sameRows(const Teuchos::RCP<const Map>& a, const Teuchos::RCP<const Map>& b) {
  if (a.is_null() || b.is_null()) return false;
  const int mine = a.get() == b.get() ? 1 : 0;
  int all = 0;
  Teuchos::reduceAll(*a->getComm(), Teuchos::REDUCE_MIN, mine, Teuchos::outArg(all));
  return all == 1 || a->isSameAs(*b);
}

}  // namespace

struct PressureSolver::Persistent {
  Teuchos::RCP<LinearProblem> problem;  // holds no matrix or vector between solves
  Teuchos::RCP<const Map> problemRows;  // of the vectors its residuals were made for
  Teuchos::RCP<ConjugateGradient> conjugateGradient;
  Teuchos::RCP<Preconditioner> preconditioner;
  Teuchos::RCP<const Map> preconditionerRows;         // of the matrix the hierarchy was built for
  Teuchos::RCP<RedistributedOperator> redistributed;  // the hierarchy on the last other rows, if any
  int solvesSinceSetup = 0;
  int iterationsAfterSetup = 0;
  bool rebuildNext = false;  // the last solve needed too many iterations
};

PressureSolver::PressureSolver(const Teuchos::ParameterList& belos, const Teuchos::ParameterList& muelu,
                               const PreconditionerReuse& reuse)
    : belos_(belos), muelu_(muelu), reuse_(reuse), persistent_(std::make_unique<Persistent>()) {
  normalizeSolverParameters(belos_, muelu_);
  if (reuse_.rebuildInterval < 1)
    throw std::invalid_argument("PressureSolver: the rebuild interval must be at least 1");
  if (!(reuse_.iterationGrowth >= 1.0))
    throw std::invalid_argument("PressureSolver: the iteration growth that triggers a rebuild must be at least 1");
}

PressureSolver::~PressureSolver() = default;

bool PressureSolver::nextSolveBuildsPreconditioner() const {
  const auto& kept = *persistent_;
  return kept.preconditioner.is_null() || kept.rebuildNext || kept.solvesSinceSetup >= reuse_.rebuildInterval;
}

double PressureSolver::tolerance() const { return belos_.get<double>("Convergence Tolerance"); }

void PressureSolver::buildPreconditioner(const Teuchos::RCP<const CrsMatrix>& matrix,
                                         const Teuchos::RCP<MultiVector>& coordinates) {
  // Anew, not MueLu::ReuseTpetraPreconditioner: in Trilinos 13.2 the reuse path re-checks its cached
  // level vectors with Map::isSameAs, a collective call made only on ranks whose cached vector of
  // that level exists. When repartitioning moves a coarse level to other ranks between two set-ups,
  // one rank enters the all-reduce and the other never does: the run hangs (seen on 2 ranks in the
  // flip-through flume at l0 = 4 mm, step 101, right after the first particle changed owner). A
  // new hierarchy has no cached vectors. Reuse here means applying a finished hierarchy again.
  auto& kept = *persistent_;
  // The old hierarchy (and the matrix it holds) goes before the new one is built, so that the
  // set-up's peak memory holds one hierarchy.
  kept.preconditioner = Teuchos::null;
  kept.preconditionerRows = Teuchos::null;
  kept.redistributed = Teuchos::null;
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
  const Teuchos::RCP<Operator> asOperator = Teuchos::rcp_const_cast<CrsMatrix>(matrix);
  kept.preconditioner = MueLu::CreateTpetraPreconditioner(asOperator, mueluParameters);
  kept.preconditionerRows = matrix->getRowMap();
  kept.redistributed = Teuchos::null;
  kept.solvesSinceSetup = 0;
  kept.rebuildNext = false;
}

SolveReport PressureSolver::runConjugateGradient(const Teuchos::RCP<const CrsMatrix>& matrix,
                                                 const Teuchos::RCP<const Vector>& rhs, const Teuchos::RCP<Vector>& x) {
  SolveReport report;
  auto& kept = *persistent_;
  Teuchos::RCP<const Operator> preconditioner = kept.preconditioner;
  if (!sameRows(matrix->getRowMap(), kept.preconditionerRows)) {
    if (kept.redistributed.is_null() || !sameRows(matrix->getRowMap(), kept.redistributed->rows()))
      kept.redistributed = Teuchos::rcp(new RedistributedOperator(kept.preconditioner, matrix->getRowMap()));
    preconditioner = kept.redistributed;
  }
  const Teuchos::RCP<Operator> matrixOperator = Teuchos::rcp_const_cast<CrsMatrix>(matrix);
  // Belos::LinearProblem keeps its residual vectors across setProblem() as long as the column count
  // matches, whatever their map: other rows need a new problem.
  if (kept.problem.is_null() || !sameRows(matrix->getRowMap(), kept.problemRows)) {
    kept.problem = Teuchos::rcp(new LinearProblem(matrixOperator, x, rhs));
    kept.problemRows = matrix->getRowMap();
    if (kept.conjugateGradient.is_null()) {
      kept.conjugateGradient = Teuchos::rcp(new ConjugateGradient());
      kept.conjugateGradient->setParameters(Teuchos::rcp(new Teuchos::ParameterList(belos_)));
    }
  } else {
    kept.problem->setOperator(matrixOperator);
    kept.problem->setLHS(x);
    kept.problem->setRHS(rhs);
  }
  kept.problem->setRightPrec(Teuchos::rcp_const_cast<Operator>(preconditioner));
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
  report.iterations = solver.getNumIters();
  report.converged = (result == Belos::Converged);
  // The caller's matrix and vectors are let go: a matrix kept here until the next solve would sit
  // in memory next to the one the caller assembles for it (and the hierarchy's own).
  kept.problem->setOperator(Teuchos::null);
  kept.problem->setLHS(Teuchos::null);
  kept.problem->setRHS(Teuchos::null);
  kept.problem->setRightPrec(Teuchos::null);
  return report;
}

SolveReport PressureSolver::solve(const Teuchos::RCP<const CrsMatrix>& matrix, const Teuchos::RCP<const Vector>& rhs,
                                  const Teuchos::RCP<Vector>& x, const Teuchos::RCP<MultiVector>& coordinates) {
  SolveReport report;
  const double rhsNorm = rhs->norm2();
  if (rhsNorm == 0.0) {  // A is SPD, so x = 0 is the solution; CG scaled by ||b|| would divide by 0
    x->putScalar(0.0);
    report.converged = true;
    return report;
  }
  auto& kept = *persistent_;
  Teuchos::Time setupTimer("setup"), solveTimer("solve");
  auto build = [&] {
    setupTimer.start();
    buildPreconditioner(matrix, coordinates);
    setupTimer.stop();
    ++report.setups;
    report.preconditionerBuilt = true;
  };
  const bool fits = !kept.preconditioner.is_null() &&
                    kept.preconditionerRows->getGlobalNumElements() == matrix->getRowMap()->getGlobalNumElements();
  const bool reuse = fits && !kept.rebuildNext && kept.solvesSinceSetup < reuse_.rebuildInterval;
  if (!reuse) build();

  // A reused hierarchy that does not converge gets one more chance, built for this matrix, from the
  // same starting guess.
  Teuchos::RCP<Vector> start;
  if (reuse) start = Teuchos::rcp(new Vector(*x, Teuchos::Copy));
  solveTimer.start();
  SolveReport cg = runConjugateGradient(matrix, rhs, x);
  solveTimer.stop();
  if (reuse && !cg.converged) {
    x->assign(*start);
    build();
    solveTimer.start();
    report.iterations = cg.iterations;  // the failed attempt's work counts too
    cg = runConjugateGradient(matrix, rhs, x);
    solveTimer.stop();
  }
  report.iterations += cg.iterations;
  report.converged = cg.converged;
  report.breakdown = cg.breakdown;

  ++kept.solvesSinceSetup;
  if (report.preconditionerBuilt) kept.iterationsAfterSetup = cg.iterations;
  else if (cg.iterations > reuse_.iterationGrowth * kept.iterationsAfterSetup + 1.0) kept.rebuildNext = true;

  // The true residual, not Belos's recurrence: this is the number the failure policy trusts.
  Vector residual(matrix->getRangeMap());
  matrix->apply(*x, residual);
  residual.update(1.0, *rhs, -1.0);
  report.relativeResidual = residual.norm2() / rhsNorm;
  report.setupSeconds = setupTimer.totalElapsedTime();
  report.solveSeconds = solveTimer.totalElapsedTime();
  return report;
}

}  // namespace trimps
