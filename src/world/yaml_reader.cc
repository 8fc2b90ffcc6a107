#include "world/yaml_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace snookie::world {

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }
int column_of(const YAML::Node& n) { return n.Mark().column >= 0 ? n.Mark().column + 1 : 0; }

namespace {

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(n.size()) + (n.size() == 1 ? " item" : " items");
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    default:
      return "an undefined value";
  }
}

YAML::Node parse(const std::string& text, const std::string& name) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) throw Error(name, 0, 0, "", "the file is empty");
    return root;
  } catch (const YAML::ParserException& e) {
    throw Error(name, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg);
  }
}

}  // namespace

YAML::Node load_yaml_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file, 0, 0, "", "cannot open the file for reading");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw Error(file, 0, 0, "", "cannot read the file");
  return parse(s.str(), file);
}

YAML::Node load_yaml_string(const std::string& text, const std::string& name) {
  return parse(text, name);
}

MapReader::MapReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw Error(file_, line_of(node_), column_of(node_), path_,
                "expected a map of keys, got " + describe(node_));
  }
  // yaml-cpp keeps both entries of a repeated key and lookups see only the first.
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!seen.insert(kv.first.Scalar()).second) {
      throw Error(file_, line_of(kv.first), column_of(kv.first), child_path(kv.first.Scalar()),
                  "duplicate key (given more than once in this map)");
    }
  }
}

std::string MapReader::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void MapReader::fail(const std::string& key, const std::string& message) const {
  const YAML::Node& n = node_;
  const YAML::Node child = n[key];
  fail_at(child.IsDefined() ? child : n, key, message);
}

void MapReader::fail_at(const YAML::Node& where, const std::string& key,
                        const std::string& message) const {
  YAML::Mark mark = where.Mark();
  // An empty value (`key:` and nothing after it) is marked where the next token starts, often
  // on a later line; point at its key instead.
  if (where.IsNull()) {
    for (const auto& kv : node_) {
      if (kv.first.Scalar() == key) {
        mark = kv.first.Mark();
        break;
      }
    }
  }
  throw Error(file_, mark.line >= 0 ? mark.line + 1 : 0,
              mark.line >= 0 && mark.column >= 0 ? mark.column + 1 : 0, child_path(key), message);
}

bool MapReader::has(const std::string& key) {
  asked_.insert(key);
  const YAML::Node& n = node_;
  return n[key].IsDefined();
}

YAML::Node MapReader::get(const std::string& key) {
  asked_.insert(key);
  const YAML::Node& n = node_;
  return n[key];
}

double MapReader::number(const YAML::Node& n, const std::string& key, Range range) const {
  double x = 0;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) fail_at(n, key, "expected a number, got " + describe(n));
  if (!std::isfinite(x)) fail_at(n, key, "expected a finite number, got " + n.Scalar());
  if (range == Range::kPositive && !(x > 0)) {
    fail_at(n, key, "expected a positive number, got " + n.Scalar());
  }
  if (range == Range::kNonNegative && !(x >= 0)) {
    fail_at(n, key, "expected a number >= 0, got " + n.Scalar());
  }
  return x;
}

void MapReader::read(const std::string& key, double& out, Range range, bool required) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (required) fail(key, "missing; expected a number");
    return;
  }
  out = number(n, key, range);
}

void MapReader::read(const std::string& key, std::optional<double>& out, Range range) {
  const YAML::Node n = get(key);
  if (n.IsDefined()) out = number(n, key, range);
}

void MapReader::read(const std::string& key, math::Vec3& out, bool required, bool nonzero) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (required) fail(key, "missing; expected a list of 3 numbers [x, y, z]");
    return;
  }
  if (!n.IsSequence() || n.size() != 3) {
    fail_at(n, key, "expected a list of 3 numbers [x, y, z], got " + describe(n));
  }
  math::Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = number(n[static_cast<size_t>(i)], key, Range::kAny);
  if (nonzero && !(v.norm() > 0)) fail_at(n, key, "expected a non-zero vector");
  out = v;
}

void MapReader::read(const std::string& key, std::string& out, bool required) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (required) fail(key, "missing; expected a string");
    return;
  }
  if (!n.IsScalar() || n.Scalar().empty()) fail_at(n, key, "expected a string, got " + describe(n));
  out = n.Scalar();
}

void MapReader::read(const std::string& key, bool& out, bool required) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (required) fail(key, "missing; expected true or false");
    return;
  }
  bool ok = n.IsScalar();
  if (ok) {
    try {
      out = n.as<bool>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) fail_at(n, key, "expected true or false, got " + describe(n));
}

void MapReader::read_celsius(const std::string& key, double& kelvin, bool required) {
  constexpr double kZeroCelsius = 273.15;  // [K]
  double celsius = kelvin - kZeroCelsius;
  read(key, celsius, Range::kAny, required);
  if (celsius <= -kZeroCelsius)
    fail(key, "expected a temperature above absolute zero (-273.15 °C)");
  kelvin = celsius + kZeroCelsius;
}

std::vector<double> MapReader::numbers(const std::string& key, Range range) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) fail(key, "missing; expected a list of numbers");
  if (!n.IsSequence()) fail(key, "expected a list of numbers, got " + describe(n));
  std::vector<double> out;
  for (const YAML::Node& x : n) out.push_back(number(x, key, range));
  return out;
}

MapReader MapReader::map(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) fail(key, "missing; expected a map of keys");
  if (n.IsNull()) fail(key, "expected a map of keys, got nothing");
  return MapReader(n, file_, child_path(key));
}

std::vector<YAML::Node> MapReader::sequence(const std::string& key) {
  const YAML::Node n = get(key);
  // (Type queries on an absent key throw YAML::InvalidNode, so test IsDefined() first.)
  if (!n.IsDefined()) fail(key, "missing; expected a list");
  if (!n.IsSequence()) fail(key, "expected a list, got " + describe(n));
  return {n.begin(), n.end()};
}

void MapReader::finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (asked_.count(key)) continue;
    std::string expected;
    for (const std::string& k : asked_) expected += (expected.empty() ? "" : ", ") + k;
    throw Error(file_, line_of(kv.first), column_of(kv.first), child_path(key),
                "unknown key (expected one of: " + expected + ")");
  }
}

}  // namespace snookie::world
