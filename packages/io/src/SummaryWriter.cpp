//! \file SummaryWriter.cpp
//! The atomic write of a JSON document: the text comes from nlohmann::json.
#include "trimps/io/SummaryWriter.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace trimps {

void writeJsonFile(const std::string& path, const Json& value) {
  // Formatted before the temporary file is created, so that nothing is left behind if it throws.
  const std::string text = value.dump(2, ' ', false, Json::error_handler_t::replace);
  const std::string temporaryPath = path + ".tmp";
  // Removed on every way out but the rename: a full disk leaves an empty or cut-off one otherwise.
  struct TemporaryFile {
    const std::string& path;
    bool renamed = false;
    ~TemporaryFile() {
      std::error_code ignored;
      if (!renamed) std::filesystem::remove(path, ignored);
    }
  } temporary{temporaryPath};
  {
    errno = 0;
    std::ofstream out(temporaryPath, std::ios::binary | std::ios::trunc);
    if (!out.is_open()) {
      throw std::runtime_error("trimps::writeJsonFile: cannot open '" + temporaryPath + "' for writing" +
                               (errno ? ": " + std::string(std::strerror(errno)) : std::string()));
    }
    out << text << '\n';
    out.close();
    if (!out) {
      throw std::runtime_error("trimps::writeJsonFile: cannot write '" + temporaryPath + "'" +
                               (errno ? ": " + std::string(std::strerror(errno)) : std::string()));
    }
  }
  std::error_code error;
  std::filesystem::rename(temporaryPath, path, error);
  if (error) {
    throw std::runtime_error("trimps::writeJsonFile: cannot rename '" + temporaryPath + "' to '" + path +
                             "': " + error.message());
  }
  temporary.renamed = true;
}

}  // namespace trimps
