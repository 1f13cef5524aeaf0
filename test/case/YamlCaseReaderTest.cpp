//! \file YamlCaseReaderTest.cpp
//! The yaml-cpp case reader: the same ParameterList as Teuchos' YAML reader on every case file of
//! the repository (names, nesting, value types and values), and what Teuchos' reader could not do:
//! UTF-8 and a byte-order mark, block sequences, and errors that name the line and the key path.
#include <gtest/gtest.h>

#include <Teuchos_YamlParameterListHelpers.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "YamlCaseReader.hpp"
#include "trimps/case/CaseError.hpp"
#include "trimps/case/CaseSchema.hpp"

namespace {

namespace fs = std::filesystem;

// Every difference between two lists: a missing name, a sublist against a value, another value
// type or another value (by its printed form, which for doubles has 17 digits).
void compareLists(const Teuchos::ParameterList& a, const Teuchos::ParameterList& b, const std::string& path,
                  std::vector<std::string>& differences) {
  for (auto it = a.begin(); it != a.end(); ++it) {
    const std::string& name = a.name(it);
    const std::string where = path + "/" + name;
    if (!b.isParameter(name)) {
      differences.push_back(where + ": missing");
      continue;
    }
    const auto& ea = a.entry(it);
    const auto& eb = b.getEntry(name);
    if (ea.isList() != eb.isList()) {
      differences.push_back(where + ": a section in one, a value in the other");
    } else if (ea.isList()) {
      compareLists(a.sublist(name), b.sublist(name), where, differences);
    } else if (ea.getAny(false).typeName() != eb.getAny(false).typeName()) {
      differences.push_back(where + ": " + ea.getAny(false).typeName() + " against " + eb.getAny(false).typeName());
    } else {
      std::ostringstream va, vb;
      va.precision(17);
      vb.precision(17);
      ea.getAny(false).print(va);
      eb.getAny(false).print(vb);
      if (va.str() != vb.str()) differences.push_back(where + ": " + va.str() + " against " + vb.str());
    }
  }
  for (auto it = b.begin(); it != b.end(); ++it) {
    if (!a.isParameter(b.name(it))) differences.push_back(path + "/" + b.name(it) + ": extra");
  }
}

fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / ("trimps_yaml_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string errorOf(const std::string& name, const std::string& text) {
  try {
    trimps::readYamlParameters(writeFile(name, text).string());
  } catch (const trimps::CaseError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlCaseReader, ReadsEveryCaseOfTheRepositoryAsTeuchosDoes) {
  int files = 0, broken = 0;
  for (const char* folder : {TRIMPS_SOURCE_DIR "/examples", TRIMPS_SOURCE_DIR "/test"}) {
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
      if (entry.path().extension() != ".yaml") continue;
      const std::string path = entry.path().string();
      Teuchos::RCP<Teuchos::ParameterList> teuchos;
      try {
        teuchos = Teuchos::getParametersFromYamlFile(path);
      } catch (const std::exception&) {
        // A deliberately broken case of the command-line tests: it must stay an error.
        EXPECT_THROW(trimps::readYamlParameters(path), trimps::CaseError) << path;
        ++broken;
        continue;
      }
      const auto ours = trimps::readYamlParameters(path);
      EXPECT_EQ(ours.name(), teuchos->name()) << path;
      std::vector<std::string> differences;
      compareLists(*teuchos, ours, "", differences);
      for (const auto& d : differences) ADD_FAILURE() << path << ": " << d;
      ++files;
    }
  }
  EXPECT_GE(files, 10);
  std::cout << "  " << files << " case files read alike, " << broken << " broken ones rejected by both\n";
}

TEST(YamlCaseReader, TypesScalarsAsTeuchosDoes) {
  const std::string text =
      "trimps:\n  a: 1\n  b: 1.0\n  c: 1e-3\n  d: yes\n  e: False\n  f: \"2\"\n  g: 3000000000\n  h: .inf\n"
      "  i: [1, 2]\n  j: [1.0, 2]\n  k: [a, 1]\n  l:\n  m: 007\n  n: on\n";
  const auto path = writeFile("types.yaml", text).string();
  const auto teuchos = Teuchos::getParametersFromYamlFile(path);
  const auto ours = trimps::readYamlParameters(path);
  std::vector<std::string> differences;
  compareLists(*teuchos, ours, "", differences);
  for (const auto& d : differences) ADD_FAILURE() << d;
  EXPECT_EQ(ours.get<int>("a"), 1);
  EXPECT_TRUE(ours.get<bool>("d"));
  EXPECT_EQ(ours.get<std::string>("f"), "2");
  EXPECT_EQ(ours.get<long long>("g"), 3000000000LL);
  EXPECT_TRUE(ours.isSublist("l"));
}

TEST(YamlCaseReader, AcceptsUtf8AndAByteOrderMark) {
  const std::string text =
      "\xEF\xBB\xBF# \xC3\x89tude de la plage\ntrimps:\n  method: MPS  # m\xC3\xA9thode\n"
      "  probes:\n    \xC3\xA9"
      "cluse: {x: 0.1, y: 0.2}\n";
  const auto list = trimps::readYamlParameters(writeFile("utf8.yaml", text).string());
  EXPECT_EQ(list.name(), "trimps");
  EXPECT_EQ(list.get<std::string>("method"), "MPS");
  EXPECT_TRUE(
      list.sublist("probes").isSublist("\xC3\xA9"
                                       "cluse"));
}

TEST(YamlCaseReader, ReadsBlockSequencesAsFlowSequences) {
  const auto flow = trimps::readYamlParameters(
      writeFile("flow.yaml", "trimps:\n  walls:\n    w: {points: [0.5, 0, 1, 0.25]}\n").string());
  const auto block = trimps::readYamlParameters(
      writeFile("block.yaml",
                "trimps:\n  walls:\n    w:\n      points:\n      - 0.5\n      - 0\n      - 1\n"
                "      - 0.25\n")
          .string());
  std::vector<std::string> differences;
  compareLists(flow, block, "", differences);
  for (const auto& d : differences) ADD_FAILURE() << d;
  EXPECT_EQ(block.sublist("walls").sublist("w").get<Teuchos::Array<double>>("points").size(), 4);
}

TEST(YamlCaseReader, NamesTheLineAndTheKeyOfADuplicateKey) {
  const std::string e = errorOf("duplicate.yaml", "trimps:\n  time:\n    end: 1\n    dt: 0.001\n    end: 2\n");
  EXPECT_NE(e.find("duplicate.yaml:5: trimps/time/end: appears twice"), std::string::npos) << e;
}

TEST(YamlCaseReader, NamesTheLineAndTheKeyOfANestedList) {
  const std::string e = errorOf("nested.yaml", "trimps:\n  walls:\n    w:\n      points: [[0, 0], [1, 1]]\n");
  EXPECT_NE(e.find("nested.yaml:4: trimps/walls/w/points: a list of lists"), std::string::npos) << e;
}

TEST(YamlCaseReader, ReportsASyntaxErrorWithItsLineAndNoLibraryInternals) {
  const std::string e = errorOf("syntax.yaml", "trimps:\n  time: {end: 1\n  method: MPS\n");
  EXPECT_NE(e.find("syntax.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot parse the case file"), std::string::npos) << e;
  EXPECT_EQ(e.find("Teuchos"), std::string::npos) << e;
  EXPECT_EQ(e.find(".cpp"), std::string::npos) << e;
}

TEST(YamlCaseReader, RejectsAnEmptyListNamingIt) {
  const std::string e = errorOf("empty.yaml", "trimps:\n  geometry:\n    lattice origin: []\n");
  EXPECT_NE(e.find("empty.yaml:3: trimps/geometry/lattice origin: an empty list"), std::string::npos) << e;
}

TEST(YamlCaseReader, ReadCaseFileUsesIt) {
  const auto list = trimps::readCaseFile(
      writeFile("case.yaml", "# \xC3\xA9\ntrimps:\n  method: MPS\n  particles: {spacing: 0.01}\n").string());
  EXPECT_EQ(list.get<std::string>("method"), "MPS");
  EXPECT_DOUBLE_EQ(list.sublist("particles").get<double>("spacing"), 0.01);
}

}  // namespace
