// A batch's field spec (docs/batch.md): a base world, the values drawn over it for each run,
// the grid points swept, and how many runs each point gets. Read and checked as world files
// are: unknown keys, wrong types and bad ranges name file, line, column and key.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace snookie::world {

// How one world value is drawn. Values are YAML text, set over the base world as `--set` does.
struct Distribution {
  // kLatinHypercube: uniform over [low, high), its runs at each grid point stratified: with R
  // runs per point, each of the R equal slices of the range holds exactly one run's value.
  enum class Kind { kUniform, kLatinHypercube, kNormal, kChoice, kGrid };
  Kind kind = Kind::kUniform;
  double low = 0, high = 0;         // uniform, latin_hypercube: the range; normal: its bounds
  double mean = 0, stddev = 0;      // normal
  std::vector<std::string> values;  // choice (one drawn per run), grid (each a grid point)
};

struct VariedValue {
  std::string key;  // a world key path, as --set and the messages spell it ("mission.speed")
  Distribution distribution;
};

struct FieldSpec {
  std::string file;                // the spec's name in messages
  std::string text;                // the spec as written
  std::string base_world;          // the base world's YAML text
  std::string base_name;           // its name in messages
  std::filesystem::path base_dir;  // where its relative paths start
  std::uint64_t seed = 0;          // of every draw
  long runs_per_point = 1;         // runs at each grid point
  std::vector<VariedValue> vary;   // in the order written
};

// Reads a spec file; a base world named by `base` is relative to the spec's folder. Every
// varied value is tried once over the base world, so that a key or value the world cannot take
// fails here, located at its `vary` entry. Throws snookie::Error.
FieldSpec load_field_spec(const std::filesystem::path& file);
// The same from text; `name` stands for the file, `base_dir` resolves paths.
FieldSpec parse_field_spec(const std::string& text, const std::string& name,
                           const std::filesystem::path& base_dir);

}  // namespace snookie::world
