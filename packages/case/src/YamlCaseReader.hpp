//! \file YamlCaseReader.hpp
//! A case file's YAML as a Teuchos::ParameterList, read with yaml-cpp (internal to the case layer).
#pragma once

#include <string>

#include <Teuchos_ParameterList.hpp>

namespace trimps {

//! Reads the YAML file at path into a ParameterList, typing each plain scalar as Teuchos' own YAML
//! reader does (so a case means the same as before): an integer is int (long long when it does not
//! fit, double beyond that), a decimal number double, true/false/yes/no (any case) bool, anything
//! else, and every quoted scalar, a string; a flow or block sequence of such scalars is an Array of
//! the widest type among them (int < long long < double < string); a mapping is a sublist, an empty
//! value an empty sublist. Unlike Teuchos' reader it accepts UTF-8 anywhere and a byte-order mark,
//! and it reports a duplicate key, a nested or empty list and a syntax error as CaseError
//! "<path>:<line>: <key path>: <problem>", never with library internals.
Teuchos::ParameterList readYamlParameters(const std::string& path);
//! The same for the text of a case file; path names it in messages.
Teuchos::ParameterList readYamlText(const std::string& text, const std::string& path);

}  // namespace trimps
