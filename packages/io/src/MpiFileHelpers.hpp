//! \file MpiFileHelpers.hpp
//! The communicator under a Teuchos one and rank 0's verdict on every rank: what the parallel file
//! writers of io share (internal to the io layer).
#pragma once

#include <Teuchos_Comm.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_DefaultSerialComm.hpp>
#include <mpi.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace trimps {
namespace detail {

//! The raw communicator under a Teuchos one, for MPI-IO and for the writer's own collectives.
inline MPI_Comm rawCommunicator(const Teuchos::RCP<const Teuchos::Comm<int>>& comm) {
  if (comm.is_null()) throw std::invalid_argument("trimps: null communicator");
  if (const auto* mpi = dynamic_cast<const Teuchos::MpiComm<int>*>(comm.get())) return (*mpi->getRawMpiComm())();
  // A serial comm is one rank on its own: MPI-IO then writes through MPI_COMM_SELF.
  if (dynamic_cast<const Teuchos::SerialComm<int>*>(comm.get()) != nullptr) return MPI_COMM_SELF;
  throw std::invalid_argument("trimps: the communicator is neither a Teuchos::MpiComm nor a Teuchos::SerialComm");
}

//! The root rank's message on every rank.
inline std::string broadcastFrom(MPI_Comm comm, int root, std::string message) {
  unsigned long long length = message.size();
  MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, root, comm);
  message.resize(static_cast<std::size_t>(length));
  if (length > 0) MPI_Bcast(message.data(), static_cast<int>(length), MPI_CHAR, root, comm);
  return message;
}

//! Rank 0's failure message (empty: it succeeded) on every rank, so that all throw the same error
//! or none, and none goes on alone into the next collective call.
inline std::string broadcastFromRoot(MPI_Comm comm, std::string message) {
  return broadcastFrom(comm, 0, std::move(message));
}

}  // namespace detail
}  // namespace trimps
