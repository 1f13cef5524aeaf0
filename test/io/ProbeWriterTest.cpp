//! \file ProbeWriterTest.cpp
//! ProbeWriter: the CSV reads back exactly, flushing happens when promised, and misuse is reported.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ScratchDirectory.hpp"
#include "trimps/io/ProbeWriter.hpp"

namespace {

namespace fs = std::filesystem;

class ProbeWriterTest : public trimps_test::ScratchDirectoryTest {
 protected:
  std::string csvPath() const { return (directory_ / "probes.csv").string(); }
};

std::uint64_t bitsOf(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
  return fields;
}

template <class Action>
std::string errorMessageOf(Action action) {
  try {
    action();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "(no std::runtime_error thrown)";
}

TEST_F(ProbeWriterTest, HeaderAndRowsReadBackExactly) {
  const std::vector<std::vector<double>> rows = {
      {0.0, 1.0 / 3.0, -0.0, 1e-310},
      {0.1, 101325.0 / 7.0, -2.5e300, 6.02214076e23},
      {2.0 / 3.0, std::nextafter(1.0, 2.0), -1e-5, 42.0},
  };
  {
    trimps::ProbeWriter writer(csvPath(), {"p_gauge", "water_level", "u"});
    EXPECT_EQ(writer.columnCount(), 3);
    EXPECT_EQ(writer.path(), csvPath());
    for (const auto& row : rows) writer.record(row[0], {row.begin() + 1, row.end()});
  }
  const std::vector<std::string> lines = readLines(csvPath());
  ASSERT_EQ(lines.size(), rows.size() + 1);
  EXPECT_EQ(lines[0], "time,p_gauge,water_level,u");
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::vector<std::string> fields = splitFields(lines[r + 1]);
    ASSERT_EQ(fields.size(), rows[r].size()) << lines[r + 1];
    for (std::size_t c = 0; c < fields.size(); ++c) {
      EXPECT_EQ(bitsOf(std::strtod(fields[c].c_str(), nullptr)), bitsOf(rows[r][c])) << fields[c];
    }
  }
  EXPECT_EQ(splitFields(lines[1])[0], "0");
  EXPECT_EQ(splitFields(lines[1])[1], "0.33333333333333331");
}

TEST_F(ProbeWriterTest, WritesNonFiniteValuesAsCReadersParseThem) {
  {
    trimps::ProbeWriter writer(csvPath(), {"a", "b", "c"});
    writer.record(1.0, {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::quiet_NaN()});
  }
  const std::vector<std::string> lines = readLines(csvPath());
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "1,inf,-inf,nan");
}

TEST_F(ProbeWriterTest, NoColumnsGivesATimeOnlyFile) {
  {
    trimps::ProbeWriter writer(csvPath(), {});
    writer.record(0.5, {});
  }
  EXPECT_EQ(readLines(csvPath()), (std::vector<std::string>{"time", "0.5"}));
}

TEST_F(ProbeWriterTest, RefusesBadColumnNamesNamingThePath) {
  const std::vector<std::vector<std::string>> badNames = {
      {""}, {"a,b"}, {"say \"p\""}, {"line\nbreak"}, {"carriage\rreturn"}, {"time"}, {"p", "q", "p"}};
  for (const auto& names : badNames) {
    const std::string message = errorMessageOf([&] { trimps::ProbeWriter writer(csvPath(), names); });
    EXPECT_NE(message.find(csvPath()), std::string::npos) << message;
    EXPECT_FALSE(fs::exists(csvPath())) << "a refused header must not create the file";
  }
}

TEST_F(ProbeWriterTest, RefusesAWrongValueCountAndKeepsTheFileValid) {
  {
    trimps::ProbeWriter writer(csvPath(), {"a", "b"});
    writer.record(0.0, {1.0, 2.0});
    for (const std::vector<double>& values : {std::vector<double>{1.0}, std::vector<double>{1.0, 2.0, 3.0}}) {
      const std::string message = errorMessageOf([&] { writer.record(0.1, values); });
      EXPECT_NE(message.find(csvPath()), std::string::npos) << message;
    }
    writer.record(0.2, {3.0, 4.0});
  }
  EXPECT_EQ(readLines(csvPath()), (std::vector<std::string>{"time,a,b", "0,1,2", "0.20000000000000001,3,4"}));
}

TEST_F(ProbeWriterTest, ReportsAnUnwritablePath) {
  const std::string path = (directory_ / "missing-directory" / "probes.csv").string();
  const std::string message = errorMessageOf([&] { trimps::ProbeWriter writer(path, {"a"}); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST_F(ProbeWriterTest, RefusesANonPositiveFlushInterval) {
  const std::string message = errorMessageOf([&] { trimps::ProbeWriter writer(csvPath(), {"a"}, 0); });
  EXPECT_NE(message.find(csvPath()), std::string::npos) << message;
}

TEST_F(ProbeWriterTest, FlushesEveryRowByDefault) {
  trimps::ProbeWriter writer(csvPath(), {"a"});
  EXPECT_EQ(readLines(csvPath()).size(), 1u);
  writer.record(0.0, {1.0});
  EXPECT_EQ(readLines(csvPath()).size(), 2u);
}

TEST_F(ProbeWriterTest, FlushesEveryNRowsAndOnDestruction) {
  {
    trimps::ProbeWriter writer(csvPath(), {"a"}, 3);
    writer.record(0.0, {1.0});
    writer.record(1.0, {2.0});
    EXPECT_EQ(readLines(csvPath()).size(), 1u) << "rows flushed before the interval";
    writer.record(2.0, {3.0});
    EXPECT_EQ(readLines(csvPath()).size(), 4u);
    writer.record(3.0, {4.0});
    writer.flush();
    EXPECT_EQ(readLines(csvPath()).size(), 5u);
    writer.record(4.0, {5.0});
  }
  EXPECT_EQ(readLines(csvPath()).size(), 6u);
}

}  // namespace

namespace {

// A restarted run continues a CSV file: cut back to the length it had at the checkpoint, rows after
// it gone, new rows appended, the header written once.
TEST_F(ProbeWriterTest, ResumeCutsBackToTheCheckpointedLengthAndAppends) {
  std::uint64_t atCheckpoint = 0;
  {
    trimps::ProbeWriter writer(csvPath(), {"a", "b"});
    writer.record(0.5, {1.0, 2.0});
    atCheckpoint = writer.size();
    writer.record(0.75, {3.0, 4.0});  // written after the checkpoint: must go
    writer.record(1.0, {5.0, 6.0});
    EXPECT_EQ(writer.size(), fs::file_size(csvPath()));
  }
  {
    trimps::ProbeWriter resumed(csvPath(), {"a", "b"}, 1, atCheckpoint);
    EXPECT_EQ(resumed.size(), atCheckpoint);
    resumed.record(0.75, {7.0, 8.0});
  }
  const std::vector<std::string> lines = readLines(csvPath());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "time,a,b");
  EXPECT_EQ(lines[1], "0.5,1,2");
  EXPECT_EQ(lines[2], "0.75,7,8");
}

TEST_F(ProbeWriterTest, ResumeRefusesAnotherHeaderOrAShorterFile) {
  std::uint64_t length = 0;
  {
    trimps::ProbeWriter writer(csvPath(), {"a", "b"});
    writer.record(0.1, {1.0, 2.0});
    length = writer.size();
  }
  const std::string otherHeader = errorMessageOf([&] {
    trimps::ProbeWriter resumed(csvPath(), {"a", "c"}, 1, length);
  });
  EXPECT_NE(otherHeader.find("header"), std::string::npos) << otherHeader;
  const std::string longer = errorMessageOf([&] { trimps::ProbeWriter resumed(csvPath(), {"a", "b"}, 1, length + 1); });
  EXPECT_NE(longer.find("cannot continue"), std::string::npos) << longer;
  const std::string missing = errorMessageOf([&] {
    trimps::ProbeWriter resumed(csvPath() + ".none", {"a", "b"}, 1, length);
  });
  EXPECT_NE(missing.find("cannot open"), std::string::npos) << missing;
  EXPECT_EQ(readLines(csvPath()).size(), 2u) << "a refused resume must leave the file as it was";
}

// Rows reach the file within a few seconds even when flushEvery is large (steps.csv's 100): a run
// killed at step 51 must not leave only the header.
TEST_F(ProbeWriterTest, RowsAreFlushedAfterTwoSecondsWhateverFlushEvery) {
  trimps::ProbeWriter writer(csvPath(), {"a"}, 1000);
  writer.record(0.1, {1.0});
  EXPECT_EQ(readLines(csvPath()).size(), 1u) << "the first row should wait for the flush";
  sleep(2);
  writer.record(0.2, {2.0});
  EXPECT_EQ(readLines(csvPath()).size(), 3u) << "rows older than 2 s were not flushed";
}

}  // namespace
