//! \file SummaryWriter.hpp
//! summary.json, the machine-readable record of a run: JSON values are nlohmann::ordered_json,
//! written through a temporary file so that a reader never sees half a document.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace trimps {

//! A JSON value whose object keys keep their insertion order, so that the output is deterministic
//! and reads like the code that built it (j["key"] = value; assigning an existing key replaces it
//! in place). Integers are written exactly; doubles in a short form (Grisu2) that reads back to the
//! same double, always with a '.' or an exponent so that they read back as floating point;
//! non-finite doubles as null (JSON has no inf or nan).
using Json = nlohmann::ordered_json;

//! Writes value.dump(2) (indented by 2 spaces) and a final newline to path through a temporary file
//! in the same directory and a rename, so that path holds either the previous or the new complete
//! document. Strings must be UTF-8: an invalid byte sequence is written as U+FFFD rather than
//! failing the write. Throws std::runtime_error naming the path on failure.
void writeJsonFile(const std::string& path, const Json& value);

}  // namespace trimps
