//! \file ProbeWriter.hpp
//! Probe time series as CSV: a format every plotting tool reads, written row by row so that the file
//! of a run that dies is complete up to its last recorded step.
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace trimps {

//! One CSV file with the header "time,<name1>,<name2>,..." and one row per recorded time.
//! Numbers are written with 17 significant digits, so they read back bit-identical.
class ProbeWriter {
 public:
  //! Creates or truncates path and writes the header line. flushEvery: the file is flushed after
  //! this many rows, and at the first row two seconds or more after the last flush, so that a file
  //! being watched (or left by a killed run) is never far behind; (1, the default, costs one write call per row,
  //! negligible next to a time step). Throws std::runtime_error naming the path if the file cannot be opened or
  //! written, if a column name is empty, contains a comma, quote, carriage return or newline, is "time", or is
  //! repeated, or if flushEvery < 1.
  ProbeWriter(const std::string& path, const std::vector<std::string>& columnNames, int flushEvery = 1);
  //! Continues the file of an earlier writer (a restarted run): path must start with the same
  //! header and hold at least resumeAt bytes (that writer's size() when its run was checkpointed);
  //! it is cut back to resumeAt bytes, so rows written after the checkpoint go, and rows are appended.
  //! Throws std::runtime_error naming the path when the file is missing, shorter, or has another header.
  ProbeWriter(const std::string& path, const std::vector<std::string>& columnNames, int flushEvery,
              std::uint64_t resumeAt);

  //! Flushes the rows not yet flushed (errors are not reported from a destructor: call flush()).
  ~ProbeWriter();

  ProbeWriter(const ProbeWriter&) = delete;
  ProbeWriter& operator=(const ProbeWriter&) = delete;

  //! Appends one row. Throws std::runtime_error naming the path if values.size() differs from the
  //! number of columns or the write fails.
  void record(double time, const std::vector<double>& values);

  //! Pushes every recorded row to the file. Throws std::runtime_error naming the path on failure.
  void flush();

  //! Bytes in the file once flushed: the header and every row recorded so far.
  std::uint64_t size() const;
  //! Number of value columns (the time column excluded).
  int columnCount() const;

  //! The file being written.
  const std::string& path() const;

 private:
  std::string path_;
  std::ofstream stream_;
  int columnCount_;
  int flushEvery_;
  int rowsSinceFlush_ = 0;
  std::uint64_t size_ = 0;
  std::chrono::steady_clock::time_point lastFlush_;
};

}  // namespace trimps
