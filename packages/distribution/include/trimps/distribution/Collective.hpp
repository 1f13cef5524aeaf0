//! \file Collective.hpp
//! Collective helpers: global reductions, and agreement on failure, so that an exception thrown
//! on one rank is raised on every rank instead of leaving the others waiting in a collective call.
#pragma once

#include <string>
#include <utility>

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>

namespace trimps {

using Comm = Teuchos::Comm<int>;

double globalMaximum(const Comm& comm, double local);
double globalMinimum(const Comm& comm, double local);
double globalSum(const Comm& comm, double local);
long long globalSum(const Comm& comm, long long local);
long long globalMaximum(const Comm& comm, long long local);

//! Collective: true on every rank when flag is true on any rank.
bool anyRank(const Comm& comm, bool flag);

//! Collective: every rank passes its own message, empty where nothing went wrong. When any rank
//! has a message, every rank throws std::runtime_error with the message of the lowest such rank
//! (prefixed "rank r: " on more than one rank).
void raiseIfAnyFailed(const Comm& comm, const std::string& localFailure);

//! Collective: runs f() on every rank; an exception on any rank is raised on every rank (see
//! raiseIfAnyFailed). f must itself be free of collective calls that could be left unmatched.
template <class Function>
void agreeOnFailure(const Comm& comm, Function&& f) {
  std::string failure;
  try {
    std::forward<Function>(f)();
  } catch (const std::exception& e) {
    failure = e.what();
    if (failure.empty()) failure = "unknown error";
  }
  raiseIfAnyFailed(comm, failure);
}

}  // namespace trimps
