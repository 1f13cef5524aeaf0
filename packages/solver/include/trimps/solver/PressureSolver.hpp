//! \file PressureSolver.hpp
//! Solves the assembled pressure Poisson system with Belos CG preconditioned by MueLu AMG.
//! The only layer that includes Belos and MueLu (they compile slowly); callers see Tpetra types.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <Teuchos_ParameterList.hpp>

#include "trimps/operator/TpetraTypes.hpp"

namespace trimps {

//! The record of one solve: what the driver reports and what the failure policy looks at.
struct SolveReport {
  bool converged = false;
  int iterations = 0;
  double relativeResidual = 0.0;     //!< ||b - A x|| / ||b||, recomputed after the solve (0 when b = 0)
  double setupSeconds = 0.0;         //!< MueLu hierarchy construction (0 when the hierarchy was reused)
  bool preconditionerBuilt = false;  //!< the hierarchy was set up for this matrix (else an earlier one was reused)
  int setups = 0;             //!< hierarchies built in this call: 2 when a reused one failed and the solve was redone
  double solveSeconds = 0.0;  //!< Belos iterations
  std::string breakdown;      //!< Belos's message when CG broke down (then converged is false)
};

//! The defaults for the "Belos" sublist: CG to a relative residual of 1e-8, scaled by ||b|| so
//! that warm starts from the last pressure are measured against the same yardstick.
Teuchos::ParameterList defaultBelosParameters();

//! The defaults for the "MueLu" sublist: smoothed aggregation with symmetric Gauss-Seidel. On more
//! than one rank the coarse levels are repartitioned with coordinates so that the coarse problem
//! sits on one rank before KLU2 (MueLu's default coarse solve spread over ranks breaks CG here).
Teuchos::ParameterList defaultMueLuParameters();

//! A Belos or MueLu parameter that the solver cannot take: which list, which key, what is wrong.
class SolverParameterError : public std::invalid_argument {
 public:
  //! what() names the list and the key: "Belos parameter 'key': problem".
  SolverParameterError(std::string list, std::string key, std::string problem)
      : std::invalid_argument(list + " parameter '" + key + "': " + problem),
        list_(std::move(list)),
        key_(std::move(key)),
        problem_(std::move(problem)) {}
  const std::string& list() const { return list_; }  //!< "Belos" or "MueLu"
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }  //!< what is wrong, without list and key

 private:
  std::string list_, key_, problem_;
};

//! Throws SolverParameterError for the first key of belos or muelu that Belos CG or MueLu does not
//! know (with the valid names) or that has the wrong type (an integer where a real is expected is
//! fine), so that a typo stops the run before it starts.
void validateSolverParameters(const Teuchos::ParameterList& belos, const Teuchos::ParameterList& muelu);

//! validateSolverParameters, then converts integers given for real-valued keys to reals (YAML reads
//! "1" as an integer), so the lists can be handed to Belos and MueLu as they are.
void normalizeSolverParameters(Teuchos::ParameterList& belos, Teuchos::ParameterList& muelu);

//! When the MueLu hierarchy is built anew. Between set-ups CG is preconditioned by the hierarchy of
//! an earlier step's matrix: still symmetric positive definite, so CG converges to the same
//! tolerance, only in more iterations as the particles move away from where it was built.
struct PreconditionerReuse {
  //! Build anew when the hierarchy has served this many solves (1: a set-up for every solve, the
  //! default for a solver made directly; a case file's default is 10, see CaseSchema).
  int rebuildInterval = 1;
  //! Build anew (for the next solve) when a solve needed more than this factor times the
  //! iterations of the solve right after the last set-up (plus one, so that 2 -> 3 is no reason).
  double iterationGrowth = 1.5;
};

class PressureSolver {
 public:
  //! belos and muelu are complete parameter lists (defaults already merged in).
  PressureSolver(const Teuchos::ParameterList& belos, const Teuchos::ParameterList& muelu,
                 const PreconditionerReuse& reuse = PreconditionerReuse());
  ~PressureSolver();

  //! Solves matrix x = rhs with CG from the x given, preconditioned by a MueLu hierarchy that is
  //! built for this matrix (coordinates, on its row map, help repartitioning) or reused from an
  //! earlier call as PreconditionerReuse says. Collective over the matrix's communicator.
  //! A reused hierarchy needs the same global row indices (the same number of rows; their owners
  //! may differ, then vectors are moved to the hierarchy's rows and back around each application).
  //! When CG does not converge with a reused hierarchy, a new one is built and the solve repeated
  //! from the same x, so reuse never turns a solvable system into a failure. The Belos solver and
  //! the parameter interpretation persist across calls. coordinates is read at set-up only. After
  //! the call the solver refers to none of the arguments, except to the matrix its hierarchy was
  //! built for (the hierarchy smooths with it).
  SolveReport solve(const Teuchos::RCP<const CrsMatrix>& matrix, const Teuchos::RCP<const Vector>& rhs,
                    const Teuchos::RCP<Vector>& x, const Teuchos::RCP<MultiVector>& coordinates);

  double tolerance() const;

  //! True when the next solve builds a new hierarchy whatever its matrix: none was built yet, the
  //! last one has served rebuildInterval solves, or the last solve needed too many iterations. A
  //! solver made afresh then behaves exactly like this one, which is what lets a run restarted from
  //! a checkpoint written at such a step repeat the uninterrupted run bit for bit.
  bool nextSolveBuildsPreconditioner() const;

 private:
  struct Persistent;  // Belos and MueLu objects, kept out of this header (they compile slowly)
  Teuchos::ParameterList belos_;
  Teuchos::ParameterList muelu_;
  PreconditionerReuse reuse_;
  std::unique_ptr<Persistent> persistent_;

  void buildPreconditioner(const Teuchos::RCP<const CrsMatrix>& matrix, const Teuchos::RCP<MultiVector>& coordinates);
  SolveReport runConjugateGradient(const Teuchos::RCP<const CrsMatrix>& matrix, const Teuchos::RCP<const Vector>& rhs,
                                   const Teuchos::RCP<Vector>& x);
};

}  // namespace trimps
