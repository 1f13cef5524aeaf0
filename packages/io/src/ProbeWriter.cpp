//! \file ProbeWriter.cpp
//! The CSV probe file: header validation, round-trip exact numbers and flushing.
#include "trimps/io/ProbeWriter.hpp"

#include "RoundTripNumber.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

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

//! The header line of the file, its newline included.
std::string headerLine(const std::vector<std::string>& columnNames) {
  std::string header = "time";
  for (const std::string& name : columnNames) header.append(",").append(name);
  header.push_back('\n');
  return header;
}

// Rows reach the file at least this often, whatever flushEvery says.
constexpr std::chrono::seconds flushPeriod{2};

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
  const std::string header = headerLine(columnNames);
  stream_ << header;
  size_ = header.size();
  flush();
}

ProbeWriter::ProbeWriter(const std::string& path, const std::vector<std::string>& columnNames, int flushEvery,
                         std::uint64_t resumeAt)
    : path_(path), columnCount_(static_cast<int>(columnNames.size())), flushEvery_(flushEvery) {
  if (flushEvery < 1) throwProbeError(path, "flushEvery must be at least 1, got " + std::to_string(flushEvery));
  checkColumnNames(path, columnNames);
  const std::string header = headerLine(columnNames);
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throwProbeError(path, "cannot open the file to continue it");
    std::string start(header.size(), '\0');
    in.read(start.data(), static_cast<std::streamsize>(start.size()));
    if (!in || start != header) throwProbeError(path, "the file does not start with the header '" + header + "'");
  }
  std::error_code error;
  const std::uintmax_t existing = std::filesystem::file_size(path, error);
  if (error || existing < resumeAt || resumeAt < header.size()) {
    throwProbeError(path, "the file holds " + std::to_string(error ? 0 : existing) + " bytes, cannot continue at " +
                              std::to_string(resumeAt));
  }
  std::filesystem::resize_file(path, resumeAt, error);
  if (error)
    throwProbeError(path, "cannot cut the file back to " + std::to_string(resumeAt) + " bytes: " + error.message());
  stream_.open(path, std::ios::out | std::ios::app | std::ios::binary);
  if (!stream_.is_open()) throwProbeError(path, "cannot open the file for writing");
  size_ = resumeAt;
  lastFlush_ = std::chrono::steady_clock::now();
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
  size_ += row.size();
  if (++rowsSinceFlush_ >= flushEvery_ || std::chrono::steady_clock::now() - lastFlush_ >= flushPeriod) flush();
}

void ProbeWriter::flush() {
  stream_.flush();
  if (!stream_) throwProbeError(path_, "write failed");
  rowsSinceFlush_ = 0;
  lastFlush_ = std::chrono::steady_clock::now();
}

std::uint64_t ProbeWriter::size() const { return size_; }

int ProbeWriter::columnCount() const { return columnCount_; }

const std::string& ProbeWriter::path() const { return path_; }

}  // namespace trimps
