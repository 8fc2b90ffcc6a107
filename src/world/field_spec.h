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

// A number of a generated obstacle: fixed, or drawn anew for each obstacle (uniform, normal
// with bounds, or a choice of numbers).
struct Parameter {
  bool drawn = false;
  double value = 0;           // when fixed
  Distribution distribution;  // when drawn: kUniform, kNormal or kChoice (values are numbers)
  double min() const;         // the least value it can take
  double max() const;         // the greatest
};

// Obstacles placed at random for each run (docs/batch.md, "Generators"): `count` of them (or
// `density` per m² of the region's floor), each inside `region`, at least `spacing` apart
// (surface to surface, by bounding spheres, or by discs for the vertical cylinders) and
// `start_zone` away from the start position. Walls are placed by incidence and distance along
// the start heading instead.
struct Generator {
  enum class Kind { kCylinders, kSpheres, kBoxes, kMeshes, kWalls };
  enum class Turn { kNone, kYaw, kRandom };  // each obstacle's rotation: none, about z, any
  Kind kind = Kind::kCylinders;
  std::string key;           // "generate[0]", for messages
  int line = 0, column = 0;  // of its entry in the spec
  std::string name;          // obstacles are named name_0, name_1, ...
  long count = 0;
  double region_min[3] = {0, 0, 0}, region_max[3] = {0, 0, 0};  // [m]
  double spacing = 0;                                           // [m]
  Turn turn = Turn::kNone;
  Parameter radius;               // cylinders, spheres [m]
  Parameter length;               // cylinders [m] (default: the region's height)
  Parameter size[3];              // boxes: edges along x, y, z [m]
  Parameter scale;                // meshes [-]
  std::string file, units = "m";  // meshes: the file (absolute) and its unit
  double mesh_radius = 0;   // meshes: the farthest vertex from the file's origin at scale 1 [m]
  Parameter incidence_deg;  // walls: between the start heading and the wall normal [deg]
  Parameter distance;       // walls: from the start along the heading to the plane [m]
};

struct FieldSpec {
  std::string file;                      // the spec's name in messages
  std::string text;                      // the spec as written
  std::string base_world;                // the base world's YAML text
  std::string base_name;                 // its name in messages
  std::filesystem::path base_dir;        // where its relative paths start
  std::uint64_t seed = 0;                // of every draw
  long runs_per_point = 1;               // runs at each grid point
  std::vector<VariedValue> vary;         // in the order written
  std::vector<Generator> generate;       // in the order written
  double start_zone = 0.5;               // generated obstacles keep this far from the start [m]
  double start_position[3] = {0, 0, 0};  // the base world's start [m]
  double start_heading = 0;              // and heading [rad]
};

// Reads a spec file; a base world named by `base` is relative to the spec's folder. Every
// varied value is tried once over the base world, so that a key or value the world cannot take
// fails here, located at its `vary` entry. Throws snookie::Error.
FieldSpec load_field_spec(const std::filesystem::path& file);
// The same from text; `name` stands for the file, `base_dir` resolves paths.
FieldSpec parse_field_spec(const std::string& text, const std::string& name,
                           const std::filesystem::path& base_dir);

}  // namespace snookie::world
