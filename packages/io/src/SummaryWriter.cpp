//! \file SummaryWriter.cpp
//! The atomic write of a JSON document: the text comes from nlohmann::json.
#include "trimps/io/SummaryWriter.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace trimps {

void writeJsonFile(const std::string& path, const Json& value) {
  // Formatted before the temporary file is created, so that nothing is left behind if it throws.
  const std::string text = value.dump(2, ' ', false, Json::error_handler_t::replace);
  const std::string temporaryPath = path + ".tmp";
  {
    std::ofstream out(temporaryPath, std::ios::binary | std::ios::trunc);
    if (!out.is_open()) {
      throw std::runtime_error("trimps::writeJsonFile: cannot open '" + temporaryPath + "' for writing");
    }
    out << text << '\n';
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporaryPath, ignored);
      throw std::runtime_error("trimps::writeJsonFile: cannot write '" + temporaryPath + "'");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporaryPath, path, error);
  if (error) {
    const std::string reason = error.message();
    std::filesystem::remove(temporaryPath, error);
    throw std::runtime_error("trimps::writeJsonFile: cannot rename '" + temporaryPath + "' to '" + path +
                             "': " + reason);
  }
}

}  // namespace trimps
