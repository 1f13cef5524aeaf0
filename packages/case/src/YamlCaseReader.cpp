//! \file YamlCaseReader.cpp
#include "YamlCaseReader.hpp"

#include <yaml-cpp/yaml.h>

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <limits>
#include <regex>
#include <set>

#include "trimps/case/CaseError.hpp"
#include "trimps/case/CaseSchema.hpp"

namespace trimps {

namespace {

// The scalar types of Teuchos' YAML reader, in widening order.
enum class ScalarType { Int, LongLong, Double, Bool, String };

struct TypedScalar {
  ScalarType type = ScalarType::String;
  long long integer = 0;
  double real = 0.0;
  bool boolean = false;
  std::string text;
};

std::string lowered(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

TypedScalar typeOf(const YAML::Node& node) {
  TypedScalar v;
  v.text = node.Scalar();
  if (node.Tag() == "!") return v;  // quoted: a string, as it reads
  static const std::regex integer("[-+]?[0-9]+");
  static const std::regex decimal("[-+]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][-+]?[0-9]+)?");
  const std::string& s = v.text;
  if (std::regex_match(s, integer)) {
    errno = 0;
    const long long n = std::strtoll(s.c_str(), nullptr, 10);
    if (errno != ERANGE) {
      v.integer = n;
      const bool fitsInt = n >= std::numeric_limits<int>::min() && n <= std::numeric_limits<int>::max();
      v.type = fitsInt ? ScalarType::Int : ScalarType::LongLong;
      return v;
    }
  }
  if (std::regex_match(s, decimal)) {
    errno = 0;
    const double x = std::strtod(s.c_str(), nullptr);
    if (errno != ERANGE) {
      v.real = x;
      v.type = ScalarType::Double;
    }
    return v;
  }
  const std::string l = lowered(s);
  if (l == "true" || l == "yes" || l == "false" || l == "no") {
    v.type = ScalarType::Bool;
    v.boolean = l == "true" || l == "yes";
  }
  return v;
}

// Far above any real case (the longest list of the examples has a few hundred numbers), far below
// what an alias bomb (an anchored list, referenced nine times a level, a dozen levels deep) expands
// to: yaml-cpp shares aliased nodes, but the list built here would hold each copy.
constexpr long long maximumEntries = 1000000;

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  void mapping(const YAML::Node& node, Teuchos::ParameterList& list, const std::string& keyPath) const {
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      count(it->first.Mark(), keyPath, 1);
      if (!it->first.IsScalar()) fail(it->first.Mark(), keyPath, "a key must be a plain name");
      const std::string key = it->first.Scalar();
      const std::string path = keyPath.empty() ? key : keyPath + "/" + key;
      if (!seen.insert(key).second) fail(it->first.Mark(), path, "appears twice in the same section");
      const YAML::Node& value = it->second;
      if (value.IsMap()) {
        mapping(value, list.sublist(key), path);
      } else if (value.IsNull() && value.Tag() != "!") {
        list.sublist(key);  // an empty section
      } else if (value.IsSequence()) {
        sequence(value, list, key, path);
      } else {
        set(list, key, typeOf(value));
      }
    }
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& keyPath, const std::string& problem) const {
    std::string where = path_;
    if (!mark.is_null()) where += ":" + std::to_string(mark.line + 1);
    throw CaseError(where + ": " + (keyPath.empty() ? "" : keyPath + ": ") + problem);
  }

 private:
  static void set(Teuchos::ParameterList& list, const std::string& key, const TypedScalar& v) {
    switch (v.type) {
      case ScalarType::Int: list.set(key, static_cast<int>(v.integer)); break;
      case ScalarType::LongLong: list.set(key, v.integer); break;
      case ScalarType::Double: list.set(key, v.real); break;
      case ScalarType::Bool: list.set(key, v.boolean); break;
      case ScalarType::String: list.set(key, v.text); break;
    }
  }

  void sequence(const YAML::Node& node, Teuchos::ParameterList& list, const std::string& key,
                const std::string& path) const {
    if (node.size() == 0) fail(node.Mark(), path, "an empty list: give its entries, or leave the key out");
    count(node.Mark(), path, static_cast<long long>(node.size()));
    std::vector<TypedScalar> items;
    ScalarType widest = ScalarType::Int;
    for (const auto& item : node) {
      if (!item.IsScalar()) {
        fail(item.Mark(), path, "a list of lists or of sections: give one flat list, e.g. [x0, y0, x1, y1]");
      }
      items.push_back(typeOf(item));
      const ScalarType t = items.back().type == ScalarType::Bool ? ScalarType::String : items.back().type;
      widest = std::max(widest, t);
    }
    if (widest == ScalarType::Int) {
      Teuchos::Array<int> values;
      for (const auto& v : items) values.push_back(static_cast<int>(v.integer));
      list.set(key, values);
    } else if (widest == ScalarType::LongLong) {
      Teuchos::Array<long long> values;
      for (const auto& v : items) values.push_back(v.integer);
      list.set(key, values);
    } else if (widest == ScalarType::Double) {
      Teuchos::Array<double> values;
      for (const auto& v : items)
        values.push_back(v.type == ScalarType::Double ? v.real : static_cast<double>(v.integer));
      list.set(key, values);
    } else {
      Teuchos::Array<std::string> values;
      for (const auto& v : items) values.push_back(v.text);
      list.set(key, values);
    }
  }

  void count(const YAML::Mark& mark, const std::string& keyPath, long long entries) const {
    entries_ += entries;
    if (entries_ > maximumEntries) {
      fail(mark, keyPath,
           "the case holds more than " + std::to_string(maximumEntries) +
               " keys and list entries (an alias counts as a copy of its anchor)");
    }
  }

  std::string path_;
  mutable long long entries_ = 0;  //!< keys and list entries read so far
};

}  // namespace

Teuchos::ParameterList readYamlParameters(const std::string& path) {
  return readYamlText(readCaseFileText(path), path);
}

Teuchos::ParameterList readYamlText(const std::string& text, const std::string& path) {
  const Reader reader(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);  // UTF-8, with or without a byte-order mark
  } catch (const YAML::ParserException& e) {
    reader.fail(e.mark, "",
                "cannot parse the case file at line " + std::to_string(e.mark.line + 1) + ", column " +
                    std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root.IsMap() || root.size() != 1 || !root.begin()->first.IsScalar()) {
    reader.fail(root.Mark(), "", "the file must hold one top-level key (trimps:) with the case below it");
  }
  // Like Teuchos' reader: the list is named by the one top-level key and holds what is below it.
  const std::string name = root.begin()->first.Scalar();
  Teuchos::ParameterList file(name);
  const YAML::Node& body = root.begin()->second;
  if (body.IsMap()) {
    reader.mapping(body, file, name);
  } else if (!body.IsNull()) {
    reader.fail(body.Mark(), name, "must be a section (keys indented below it)");
  }
  return file;
}

}  // namespace trimps
