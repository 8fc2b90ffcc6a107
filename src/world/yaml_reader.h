// Checked reading of YAML maps: every value is type- and range-checked, every key the reader
// did not ask for is an error, and every error names file, line, column and key. The only
// header besides the loaders that sees yaml-cpp; include it from src/world/*.cc only.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "math/rotation.h"
#include "snookie/error.h"

namespace snookie::world {

enum class Range { kAny, kPositive, kNonNegative };

// A node's 1-based line and column in its file; 0 when unknown.
int line_of(const YAML::Node& n);
int column_of(const YAML::Node& n);

// Parses a whole file; a syntax error becomes an Error at its position.
YAML::Node load_yaml_file(const std::string& file);
YAML::Node load_yaml_string(const std::string& text, const std::string& name);

class MapReader {
 public:
  // Throws unless node is a map without repeated keys. path is this map's key path ("" at the
  // top).
  MapReader(const YAML::Node& node, std::string file, std::string path);

  // Whether the key is present; a key asked about counts as known to finish().
  bool has(const std::string& key);
  // Reads into out when the key is present; throws when it is absent and required.
  void read(const std::string& key, double& out, Range range = Range::kAny, bool required = true);
  void read(const std::string& key, std::optional<double>& out, Range range = Range::kAny);
  void read(const std::string& key, math::Vec3& out, bool required = true, bool nonzero = false);
  void read(const std::string& key, std::string& out, bool required = true);
  void read(const std::string& key, bool& out, bool required = true);
  // A temperature given in °C under `key`, stored in kelvin; must be above absolute zero.
  void read_celsius(const std::string& key, double& kelvin, bool required = false);
  std::vector<double> numbers(const std::string& key, Range range = Range::kAny);
  MapReader map(const std::string& key);
  // Elements of a required sequence.
  std::vector<YAML::Node> sequence(const std::string& key);
  std::string child_path(const std::string& key) const;

  // Throws for the first key that was never asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_at(const YAML::Node& node, const std::string& key,
                            const std::string& message) const;
  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node get(const std::string& key);
  double number(const YAML::Node& n, const std::string& key, Range range) const;

  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> asked_;
};

}  // namespace snookie::world
