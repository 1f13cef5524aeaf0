//! \file ProbeWriter.cpp
//! The CSV probe file: header validation, round-trip exact numbers and flushing.
#include "trimps/io/ProbeWriter.hpp"

#include "RoundTripNumber.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace trimps {

namespace {

[[noreturn]] void throwProbeError(const std::string& path, const std::string& what) {
  throw std::runtime_error("trimps::ProbeWriter: " + what + " ('" + path + "')");
}

//! Names that a CSV reader would split, quote-parse or confuse with another column are refused
//! rather than quoted, so that the header stays trivially parseable.
void checkColumnNames(const std::string& path, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    if (name.empty()) throwProbeError(path, "column " + std::to_string(i + 1) + " has an empty name");
    if (name.find_first_of(",\"\r\n") != std::string::npos) {
      throwProbeError(path, "column name '" + name + "' contains a comma, quote or line break");
    }
    if (name == "time") throwProbeError(path, "column name 'time' is reserved for the time column");
    for (std::size_t j = 0; j < i; ++j) {
      if (names[j] == name) throwProbeError(path, "column name '" + name + "' is repeated");
    }
  }
}

}  // namespace

ProbeWriter::ProbeWriter(const std::string& path, const std::vector<std::string>& columnNames, int flushEvery)
    : path_(path), columnCount_(static_cast<int>(columnNames.size())), flushEvery_(flushEvery) {
  if (flushEvery < 1) throwProbeError(path, "flushEvery must be at least 1, got " + std::to_string(flushEvery));
  checkColumnNames(path, columnNames);
  errno = 0;
  stream_.open(path, std::ios::out | std::ios::trunc | std::ios::binary);
  // The file stream keeps no reason; the failed open(2) left it in errno.
  if (!stream_.is_open()) {
    throwProbeError(path, std::string("cannot open the file for writing") +
                              (errno ? ": " + std::string(std::strerror(errno)) : ""));
  }
  std::string header = "time";
  for (const std::string& name : columnNames) header.append(",").append(name);
  header.push_back('\n');
  stream_ << header;
  flush();
}

ProbeWriter::~ProbeWriter() {
  if (stream_.is_open()) stream_.flush();
}

void ProbeWriter::record(double time, const std::vector<double>& values) {
  if (static_cast<int>(values.size()) != columnCount_) {
    throwProbeError(path_, "record() got " + std::to_string(values.size()) + " values for " +
                               std::to_string(columnCount_) + " columns");
  }
  std::string row;
  row.reserve(24 * (values.size() + 1));
  row.append(roundTripText(time));
  for (const double value : values) {
    row.push_back(',');
    row.append(roundTripText(value));
  }
  row.push_back('\n');
  stream_ << row;
  if (!stream_) throwProbeError(path_, "write failed");
  if (++rowsSinceFlush_ >= flushEvery_) flush();
}

void ProbeWriter::flush() {
  stream_.flush();
  if (!stream_) throwProbeError(path_, "write failed");
  rowsSinceFlush_ = 0;
}

int ProbeWriter::columnCount() const { return columnCount_; }

const std::string& ProbeWriter::path() const { return path_; }

}  // namespace trimps
