//! \file SummaryWriterTest.cpp
//! JsonValue and writeJsonFile: exact output text, escaping, numbers and the atomic file write.
//! Python's json module reads the same kind of document in the io_json_python test.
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

#include "trimps/io/SummaryWriter.hpp"

namespace {

namespace fs = std::filesystem;
using trimps::JsonValue;

std::uint64_t bitsOf(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

TEST(JsonValue, WritesScalars) {
  EXPECT_EQ(JsonValue().dump(), "null");
  EXPECT_EQ(JsonValue(true).dump(), "true");
  EXPECT_EQ(JsonValue(false).dump(), "false");
  EXPECT_EQ(JsonValue(-42).dump(), "-42");
  EXPECT_EQ(JsonValue(std::numeric_limits<long long>::min()).dump(), "-9223372036854775808");
  EXPECT_EQ(JsonValue(std::size_t{7}).dump(), "7");
  EXPECT_EQ(JsonValue(std::uint64_t{1} << 62).dump(), "4611686018427387904");
  EXPECT_THROW(JsonValue(std::numeric_limits<unsigned long long>::max()), std::out_of_range);
  EXPECT_EQ(JsonValue("text").dump(), "\"text\"");
  EXPECT_EQ(JsonValue(std::string("text")).dump(), "\"text\"");
}

TEST(JsonValue, WritesDoublesCompactlyAndRoundTripExact) {
  EXPECT_EQ(JsonValue(0.5).dump(), "0.5");
  EXPECT_EQ(JsonValue(2.0).dump(), "2.0");
  EXPECT_EQ(JsonValue(-0.0).dump(), "-0.0");
  EXPECT_EQ(JsonValue(0.1).dump(), "0.10000000000000001");
  EXPECT_EQ(JsonValue(1e300).dump(), "1.0000000000000001e+300");
  EXPECT_EQ(JsonValue(1e20).dump(), "1e+20");
  for (const double value : {1.0 / 3.0, 101325.0 / 7.0, 1e-310, std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::min(), -std::nextafter(1.0, 0.0)}) {
    const std::string text = JsonValue(value).dump();
    EXPECT_EQ(bitsOf(std::strtod(text.c_str(), nullptr)), bitsOf(value)) << text;
  }
}

TEST(JsonValue, WritesNonFiniteDoublesAsNull) {
  EXPECT_EQ(JsonValue(std::numeric_limits<double>::infinity()).dump(), "null");
  EXPECT_EQ(JsonValue(-std::numeric_limits<double>::infinity()).dump(), "null");
  EXPECT_EQ(JsonValue(std::numeric_limits<double>::quiet_NaN()).dump(), "null");
}

TEST(JsonValue, EscapesStrings) {
  EXPECT_EQ(JsonValue("quote \" backslash \\ slash /").dump(), R"("quote \" backslash \\ slash /")");
  EXPECT_EQ(JsonValue("\b\f\n\r\t").dump(), R"("\b\f\n\r\t")");
  EXPECT_EQ(JsonValue(std::string("nul\0unit\x1f", 9)).dump(), R"("nul\u0000unit\u001f")");
  EXPECT_EQ(JsonValue("caf\xc3\xa9").dump(), "\"caf\xc3\xa9\"");
  EXPECT_EQ(JsonValue::object().set("a\"b", 1).dump(0), R"({"a\"b":1})");
}

TEST(JsonValue, NestsWithIndentationOrCompactly) {
  JsonValue value =
      JsonValue::object()
          .set("name", "dam break")
          .set("steps", 120)
          .set("series", JsonValue::array().push(1.5).push(JsonValue()).push(JsonValue::object().set("ok", true)))
          .set("empty_object", JsonValue::object())
          .set("empty_array", JsonValue::array());
  EXPECT_EQ(value.dump(0),
            R"({"name":"dam break","steps":120,"series":[1.5,null,{"ok":true}],"empty_object":{},"empty_array":[]})");
  EXPECT_EQ(value.dump(), R"({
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
})");
  EXPECT_EQ(JsonValue::array().push(1).push(2).dump(4), "[\n    1,\n    2\n]");
}

TEST(JsonValue, KeepsInsertionOrderAndReplacesInPlace) {
  JsonValue value = JsonValue::object();
  value.set("z", 1).set("a", 2).set("m", 3).set("a", "replaced");
  EXPECT_EQ(value.dump(0), R"({"z":1,"a":"replaced","m":3})");
}

TEST(JsonValue, RefusesSetOnANonObjectAndPushOnANonArray) {
  JsonValue array = JsonValue::array(), object = JsonValue::object(), number(1.0);
  EXPECT_THROW(array.set("k", 1), std::logic_error);
  EXPECT_THROW(number.set("k", 1), std::logic_error);
  EXPECT_THROW(object.push(1), std::logic_error);
  EXPECT_THROW(JsonValue().push(1), std::logic_error);
}

class WriteJsonFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::temp_directory_path() / ("trimps_test_io_" + std::to_string(getpid())) / info->name();
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(directory_.parent_path());
  }
  fs::path directory_;
};

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_F(WriteJsonFileTest, WritesTheDumpAndANewlineReplacingAnOldFile) {
  const fs::path path = directory_ / "summary.json";
  std::ofstream(path) << "old contents that are longer than the new ones";
  const JsonValue value = JsonValue::object().set("steps", 3).set("time", 0.25);
  trimps::writeJsonFile(path.string(), value);
  EXPECT_EQ(readText(path), value.dump() + "\n");
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST_F(WriteJsonFileTest, ReportsAnUnwritablePath) {
  const std::string path = (directory_ / "missing-directory" / "summary.json").string();
  try {
    trimps::writeJsonFile(path, JsonValue::object());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

}  // namespace
