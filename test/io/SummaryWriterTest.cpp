//! \file SummaryWriterTest.cpp
//! writeJsonFile with trimps::Json (nlohmann::ordered_json): the layout, key order, numbers that
//! read back exactly, non-finite values and the atomic file write. Python's json module reads the
//! same kind of document in the io_json_python test.
#include <gtest/gtest.h>
#include <sys/mount.h>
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
#include "trimps/io/SummaryWriter.hpp"

namespace {

namespace fs = std::filesystem;
using trimps::Json;

std::uint64_t bitsOf(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

class WriteJsonFileTest : public trimps_test::ScratchDirectoryTest {
 protected:
  //! Writes value to a file of this test and returns the file's text.
  std::string written(const Json& value) {
    const fs::path path = directory_ / "document.json";
    trimps::writeJsonFile(path.string(), value);
    return readText(path);
  }
  static std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
};

TEST_F(WriteJsonFileTest, WritesIndentedByTwoWithAFinalNewlineReplacingAnOldFile) {
  const fs::path path = directory_ / "summary.json";
  std::ofstream(path) << "old contents that are longer than the new ones, and longer still";
  Json value = Json::object();
  value["name"] = "dam break";
  value["steps"] = 120;
  value["series"] = Json::array();
  value["series"].push_back(1.5);
  value["series"].push_back(nullptr);
  value["series"].push_back(Json::object());
  value["series"][2]["ok"] = true;
  value["empty_object"] = Json::object();
  value["empty_array"] = Json::array();
  trimps::writeJsonFile(path.string(), value);
  EXPECT_EQ(readText(path), R"({
  "name": "dam break",
  "steps": 120,
  "series": [
    1.5,
    null,
    {
      "ok": true
    }
  ],
  "empty_object": {},
  "empty_array": []
}
)");
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST_F(WriteJsonFileTest, KeepsInsertionOrderAndReplacesInPlace) {
  Json value = Json::object();
  value["z"] = 1;
  value["a"] = 2;
  value["m"] = 3;
  value["a"] = "replaced";
  EXPECT_EQ(written(value), "{\n  \"z\": 1,\n  \"a\": \"replaced\",\n  \"m\": 3\n}\n");
  std::vector<std::string> keys;
  const Json read = Json::parse(written(value));
  for (const auto& member : read.items()) keys.push_back(member.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"z", "a", "m"}));
}

TEST_F(WriteJsonFileTest, WritesNonFiniteDoublesAsNull) {
  Json value = Json::array();
  value.push_back(std::numeric_limits<double>::infinity());
  value.push_back(-std::numeric_limits<double>::infinity());
  value.push_back(std::numeric_limits<double>::quiet_NaN());
  value.push_back(0.5);
  EXPECT_EQ(written(value), "[\n  null,\n  null,\n  null,\n  0.5\n]\n");
}

TEST_F(WriteJsonFileTest, WritesIntegersExactly) {
  Json value = Json::array();
  value.push_back(-42);
  value.push_back(std::numeric_limits<long long>::min());
  value.push_back(std::numeric_limits<long long>::max());
  value.push_back(std::size_t{7});
  value.push_back(std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(written(value),
            "[\n  -42,\n  -9223372036854775808,\n  9223372036854775807,\n  7,\n  18446744073709551615\n]\n");
}

TEST_F(WriteJsonFileTest, WritesDoublesThatReadBackExactlyAsFloatingPoint) {
  const std::vector<double> values = {0.1,
                                      0.5,
                                      2.0,
                                      -0.0,
                                      1e20,
                                      1e300,
                                      1.0 / 3.0,
                                      101325.0 / 7.0,
                                      1e-310,
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::min(),
                                      -std::nextafter(1.0, 0.0)};
  Json value = Json::array();
  for (const double x : values) value.push_back(x);
  const Json read = Json::parse(written(value));
  ASSERT_EQ(read.size(), values.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    const std::string text = read[k].dump();
    // Written with a '.' or an exponent, so that every reader takes it for floating point.
    EXPECT_TRUE(read[k].is_number_float()) << text;
    EXPECT_NE(text.find_first_of(".e"), std::string::npos) << text;
    EXPECT_EQ(bitsOf(read[k].get<double>()), bitsOf(values[k])) << text;
    EXPECT_EQ(bitsOf(std::strtod(text.c_str(), nullptr)), bitsOf(values[k])) << text;
  }
}

TEST_F(WriteJsonFileTest, EscapesStringsAndReplacesInvalidUtf8) {
  Json value = Json::object();
  value["a\"b"] = "quote \" backslash \\ slash / \b\f\n\r\t";
  value["controls"] = std::string("nul\0unit\x1f", 9);
  value["utf8"] = "caf\xc3\xa9";
  value["invalid"] = "bad \xff byte";  // a summary is still written: U+FFFD in place of the byte
  EXPECT_EQ(written(value),
            "{\n"
            "  \"a\\\"b\": \"quote \\\" backslash \\\\ slash / \\b\\f\\n\\r\\t\",\n"
            "  \"controls\": \"nul\\u0000unit\\u001f\",\n"
            "  \"utf8\": \"caf\xc3\xa9\",\n"
            "  \"invalid\": \"bad \xef\xbf\xbd byte\"\n"
            "}\n");
}

TEST_F(WriteJsonFileTest, ReportsAnUnwritablePath) {
  const std::string path = (directory_ / "missing-directory" / "summary.json").string();
  try {
    trimps::writeJsonFile(path, Json::object());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

TEST_F(WriteJsonFileTest, KeepsTheOldFileWhenTheRenameFails) {
  // A directory in the document's place: the temporary file is written, the rename fails, and
  // neither the directory nor a temporary file is left changed.
  const fs::path path = directory_ / "summary.json";
  fs::create_directories(path / "inside");
  try {
    trimps::writeJsonFile(path.string(), Json::object());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
  EXPECT_TRUE(fs::is_directory(path / "inside"));
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST_F(WriteJsonFileTest, FullDiskLeavesNoTemporaryFile) {
  // A full disk, made by a 64 kB tmpfs (mounting it needs root; elsewhere the test is skipped).
  const fs::path disk = directory_ / "disk";
  const trimps_test::TmpfsMount tmpfs(disk, "64k");
  if (!tmpfs.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here";
  const fs::path path = disk / "summary.json";
  try {
    trimps::writeJsonFile(path.string(), Json{{"text", std::string(1 << 20, 'x')}});
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
