//! \file CaseError.hpp
//! The exception for bad input: the program maps it to exit code 2, before any output is written.
#pragma once

#include <stdexcept>
#include <string>

namespace trimps {

//! A case file (or --set override) that cannot be run. The message names the file, the key, the
//! problem and the valid choices.
class CaseError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace trimps
