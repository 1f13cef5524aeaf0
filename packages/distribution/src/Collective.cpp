//! \file Collective.cpp
#include "trimps/distribution/Collective.hpp"

#include <stdexcept>
#include <vector>

#include <Teuchos_CommHelpers.hpp>

namespace trimps {

double globalMaximum(const Comm& comm, double local) {
  double global = local;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, local, Teuchos::outArg(global));
  return global;
}

double globalMinimum(const Comm& comm, double local) {
  double global = local;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, local, Teuchos::outArg(global));
  return global;
}

double globalSum(const Comm& comm, double local) {
  double global = local;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, local, Teuchos::outArg(global));
  return global;
}

long long globalSum(const Comm& comm, long long local) {
  long long global = local;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, local, Teuchos::outArg(global));
  return global;
}

long long globalMaximum(const Comm& comm, long long local) {
  long long global = local;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, local, Teuchos::outArg(global));
  return global;
}

bool anyRank(const Comm& comm, bool flag) {
  int local = flag ? 1 : 0, global = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, local, Teuchos::outArg(global));
  return global != 0;
}

void raiseIfAnyFailed(const Comm& comm, const std::string& localFailure) {
  const int size = comm.getSize();
  const int rank = comm.getRank();
  int failing = localFailure.empty() ? size : rank, first = size;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, failing, Teuchos::outArg(first));
  if (first == size) return;
  int length = rank == first ? static_cast<int>(localFailure.size()) : 0;
  Teuchos::broadcast(comm, first, Teuchos::outArg(length));
  std::vector<char> text(static_cast<size_t>(length));
  if (rank == first) text.assign(localFailure.begin(), localFailure.end());
  if (length > 0) Teuchos::broadcast(comm, first, length, text.data());
  std::string message(text.begin(), text.end());
  if (size > 1) message = "rank " + std::to_string(first) + ": " + message;
  throw std::runtime_error(message);
}

}  // namespace trimps
