#include "world/field_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>

#include "math/rotation.h"
#include "mesh/mesh_loader.h"
#include "world/world_file.h"
#include "world/yaml_reader.h"

namespace snookie::world {
namespace {

namespace fs = std::filesystem;
using math::Vec3;

// A YAML value as the text an override sets.
std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// A whole number in [min, 2^53] under `key`.
double whole(MapReader& m, const std::string& key, double fallback, double min) {
  double x = fallback;
  m.read(key, x, Range::kAny, false);
  if (!(x >= min) || x > 9007199254740992.0 || std::floor(x) != x) {
    m.fail(key, "expected a whole number >= " + std::to_string(static_cast<long>(min)));
  }
  return x;
}

Distribution read_distribution(MapReader& vary, const std::string& key) {
  MapReader d = vary.map(key);
  Distribution out;
  int given = 0;
  for (const char* k : {"uniform", "latin_hypercube", "normal", "choice", "grid"}) {
    given += d.has(k) ? 1 : 0;
  }
  if (given != 1) {
    vary.fail(key, "expected exactly one of uniform, latin_hypercube, normal, choice, grid");
  }
  if (d.has("uniform") || d.has("latin_hypercube")) {
    const bool lhs = d.has("latin_hypercube");
    const char* name = lhs ? "latin_hypercube" : "uniform";
    out.kind = lhs ? Distribution::Kind::kLatinHypercube : Distribution::Kind::kUniform;
    const std::vector<double> range = d.numbers(name);
    if (range.size() != 2 || !(range[0] < range[1])) {
      d.fail(name, "expected [low, high] with low < high");
    }
    out.low = range[0];
    out.high = range[1];
  } else if (d.has("normal")) {
    out.kind = Distribution::Kind::kNormal;
    MapReader n = d.map("normal");
    n.read("mean", out.mean);
    n.read("stddev", out.stddev, Range::kPositive);
    n.read("min", out.low);
    n.read("max", out.high);
    if (!(out.low < out.high)) n.fail("max", "expected max > min");
    // Draws are made by rejection (batch/sampling.cc): the range must hold a fair share.
    const double s = out.stddev * std::sqrt(2.0);
    const double mass =
        0.5 * (std::erfc((out.low - out.mean) / s) - std::erfc((out.high - out.mean) / s));
    if (!(mass >= 0.01)) {
      n.fail("mean", "expected [min, max] to hold at least 1% of the normal's probability");
    }
    n.finish();
  } else {
    const bool grid = d.has("grid");
    out.kind = grid ? Distribution::Kind::kGrid : Distribution::Kind::kChoice;
    const char* list = grid ? "grid" : "choice";
    for (const YAML::Node& v : d.sequence(list)) out.values.push_back(yaml_text(v));
    if (out.values.empty()) d.fail(list, "expected a list of at least one value");
  }
  d.finish();
  return out;
}

// A generated obstacle's number: a number, or a distribution (uniform, normal, choice of
// numbers) drawn anew for each obstacle, every value it can take within `range`.
Parameter read_parameter(MapReader& m, const std::string& key, Range range,
                         std::optional<double> fallback = std::nullopt) {
  Parameter p;
  if (!m.has(key)) {
    if (!fallback)
      m.fail(
          key,
          "missing; expected a number or {uniform: [low, high]}, {normal: ...}, {choice: [...]}");
    p.value = *fallback;
    return p;
  }
  if (!m.node()[key].IsMap()) {
    m.read(key, p.value, range);
    return p;
  }
  p.drawn = true;
  p.distribution = read_distribution(m, key);
  using Kind = Distribution::Kind;
  const Kind kind = p.distribution.kind;
  if (kind == Kind::kGrid || kind == Kind::kLatinHypercube) {
    m.fail(key, "expected uniform, normal or choice for a generated obstacle's value");
  }
  if (kind == Kind::kChoice) {
    for (const std::string& v : p.distribution.values) {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !std::isfinite(x)) {
        m.fail(key, "expected a choice of numbers; got '" + v + "'");
      }
    }
  }
  if ((range == Range::kPositive && !(p.min() > 0)) ||
      (range == Range::kNonNegative && !(p.min() >= 0))) {
    m.fail(key, range == Range::kPositive ? "expected every value it can take > 0"
                                          : "expected every value it can take >= 0");
  }
  return p;
}

Generator read_generator(const YAML::Node& node, const std::string& file, const std::string& path,
                         const fs::path& base_dir, size_t index) {
  using Kind = Generator::Kind;
  MapReader m(node, file, path);
  Generator g;
  g.key = path;
  g.line = line_of(node);
  g.column = column_of(node);
  std::string type;
  if (!m.has("type"))
    m.fail("type", "missing; expected one of cylinders, spheres, boxes, meshes, walls");
  m.read("type", type);
  const std::vector<std::pair<const char*, Kind>> kinds = {{"cylinders", Kind::kCylinders},
                                                           {"spheres", Kind::kSpheres},
                                                           {"boxes", Kind::kBoxes},
                                                           {"meshes", Kind::kMeshes},
                                                           {"walls", Kind::kWalls}};
  bool known = false;
  for (const auto& [n, k] : kinds) {
    if (type == n) {
      g.kind = k;
      known = true;
    }
  }
  if (!known)
    m.fail("type", "expected one of cylinders, spheres, boxes, meshes, walls; got '" + type + "'");
  g.name = type + std::to_string(index);
  m.read("name", g.name, false);
  if (g.name.empty()) m.fail("name", "expected a name");

  // How many: a count, or a density per m² of the region's floor (not for walls: count only).
  const bool has_count = m.has("count"), has_density = m.has("density");
  if (has_count && has_density) m.fail("density", "give either `count` or `density`, not both");
  if (g.kind == Kind::kWalls) {
    if (has_density) m.fail("density", "walls take a `count`, not a density");
    g.count = static_cast<long>(whole(m, "count", 1, 1));
  } else {
    Vec3 lo, hi;
    MapReader region = m.map("region");
    region.read("min", lo);
    region.read("max", hi);
    for (int i = 0; i < 3; ++i) {
      if (!(lo[i] < hi[i])) region.fail("max", "expected max > min along x, y and z");
      g.region_min[i] = lo[i];
      g.region_max[i] = hi[i];
    }
    region.finish();
    if (has_density) {
      double density = 0;
      m.read("density", density, Range::kPositive);
      const double area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
      g.count = std::lround(density * area);
      if (g.count < 1) m.fail("density", "expected at least one obstacle over the region's floor");
      if (g.count > 1000000) m.fail("density", "expected at most 1000000 obstacles");
    } else {
      if (!has_count)
        m.fail("count", "missing; expected `count` (or `density` per m² of the region's floor)");
      g.count = static_cast<long>(whole(m, "count", 1, 1));
      if (g.count > 1000000) m.fail("count", "expected at most 1000000 obstacles");
    }
    m.read("spacing", g.spacing, Range::kNonNegative, false);
  }

  // The rotation of each: boxes turn about z and meshes any way unless told otherwise.
  g.turn = g.kind == Kind::kBoxes    ? Generator::Turn::kYaw
           : g.kind == Kind::kMeshes ? Generator::Turn::kRandom
                                     : Generator::Turn::kNone;
  if (g.kind == Kind::kBoxes || g.kind == Kind::kMeshes) {
    std::string turn = g.turn == Generator::Turn::kYaw ? "yaw" : "random";
    m.read("rotation", turn, false);
    if (turn == "none") {
      g.turn = Generator::Turn::kNone;
    } else if (turn == "yaw") {
      g.turn = Generator::Turn::kYaw;
    } else if (turn == "random") {
      g.turn = Generator::Turn::kRandom;
    } else {
      m.fail("rotation",
             "expected none, yaw (about the vertical) or random (any); got '" + turn + "'");
    }
  }

  switch (g.kind) {
    case Kind::kCylinders:
      g.radius = read_parameter(m, "radius", Range::kPositive);
      g.length = read_parameter(m, "length", Range::kPositive, g.region_max[2] - g.region_min[2]);
      if (g.length.max() > g.region_max[2] - g.region_min[2]) {
        m.fail("length", "expected at most the region's height");
      }
      break;
    case Kind::kSpheres:
      g.radius = read_parameter(m, "radius", Range::kPositive);
      break;
    case Kind::kBoxes: {
      if (!m.has("size"))
        m.fail("size",
               "missing; expected an edge, or [x, y, z] edges, each a number or a distribution");
      if (m.node()["size"].IsSequence()) {
        const YAML::Node list = m.node()["size"];
        if (list.size() != 3) m.fail("size", "expected [x, y, z] edges");
        YAML::Node edges(YAML::NodeType::Map);
        for (size_t i = 0; i < 3; ++i) edges[std::string(1, "xyz"[i])] = list[i];
        MapReader e(edges, file, m.child_path("size"));
        for (size_t i = 0; i < 3; ++i) {
          g.size[i] = read_parameter(e, std::string(1, "xyz"[i]), Range::kPositive);
        }
        m.has("size");
      } else {
        g.size[0] = read_parameter(m, "size", Range::kPositive);
        g.size[1] = g.size[2] = g.size[0];
      }
      break;
    }
    case Kind::kMeshes: {
      std::string name;
      m.read("file", name);
      const fs::path mesh_file = fs::path(name).is_absolute() ? fs::path(name) : base_dir / name;
      g.file = fs::absolute(mesh_file).lexically_normal().string();
      m.read("units", g.units, false);
      const std::optional<double> unit = mesh::unit_length(g.units);
      if (!unit) m.fail("units", "expected m, cm or mm; got '" + g.units + "'");
      g.scale = read_parameter(m, "scale", Range::kPositive, 1.0);
      mesh::MeshPlacement placement;
      placement.unit = *unit;
      try {
        const mesh::TriangleMesh mesh = mesh::load_mesh(mesh_file, placement);
        for (const Vec3& v : mesh.vertices) g.mesh_radius = std::max(g.mesh_radius, v.norm());
      } catch (const Error& e) {
        m.fail("file", e.what());
      }
      break;
    }
    case Kind::kWalls:
      g.incidence_deg = read_parameter(m, "incidence_deg", Range::kAny);
      if (!(g.incidence_deg.min() > -90 && g.incidence_deg.max() < 90)) {
        m.fail("incidence_deg", "expected every value it can take within (-90, 90)");
      }
      g.distance = read_parameter(m, "distance", Range::kPositive);
      break;
  }
  m.finish();
  return g;
}

// A value of the distribution the world can be tried with.
std::string sample_value(const Distribution& d) {
  switch (d.kind) {
    case Distribution::Kind::kUniform:
    case Distribution::Kind::kLatinHypercube:
      return yaml_number(0.5 * (d.low + d.high));
    case Distribution::Kind::kNormal:
      return yaml_number(std::min(std::max(d.mean, d.low), d.high));
    case Distribution::Kind::kChoice:
    case Distribution::Kind::kGrid:
      return d.values.front();
  }
  return "";
}

FieldSpec read_spec(const YAML::Node& root, const std::string& name, const fs::path& base_dir,
                    const std::string& text) {
  MapReader top(root, name, "");
  FieldSpec spec;
  spec.file = name;
  spec.text = text;
  const bool has_base = top.has("base"), has_world = top.has("world");
  if (has_base == has_world) {
    top.fail(has_base ? "world" : "base",
             has_base ? "give either `base` (a world file) or `world` (inline), not both"
                      : "missing; expected `base` (a world file) or `world` (a world inline)");
  }
  if (has_base) {
    std::string file;
    top.read("base", file);
    const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : base_dir / file;
    std::ifstream in(path);
    if (!in) top.fail("base", "cannot read the world file '" + path.string() + "'");
    spec.base_world.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    spec.base_name = path.string();
    spec.base_dir = path.parent_path();
  } else {
    MapReader world = top.map("world");  // checked as a world when it is loaded below
    spec.base_world = YAML::Dump(world.node());
    spec.base_name = name + " (world)";
    spec.base_dir = base_dir;
  }
  spec.seed = static_cast<std::uint64_t>(whole(top, "seed", 0, 0));
  spec.runs_per_point = static_cast<long>(whole(top, "runs_per_point", 1, 1));
  top.read("start_zone", spec.start_zone, Range::kNonNegative, false);
  std::vector<YAML::Node> value_nodes;
  if (top.has("vary")) {
    MapReader vary = top.map("vary");
    for (const auto& kv : vary.node()) {
      const std::string key = kv.first.Scalar();
      spec.vary.push_back({key, read_distribution(vary, key)});
      value_nodes.push_back(kv.first);
    }
    vary.finish();
  }
  if (top.has("generate")) {
    const std::vector<YAML::Node> entries = top.sequence("generate");
    for (size_t i = 0; i < entries.size(); ++i) {
      spec.generate.push_back(
          read_generator(entries[i], name,
                         top.child_path("generate") + "[" + std::to_string(i) + "]", base_dir, i));
    }
  }
  top.finish();
  if (!spec.generate.empty()) {
    for (size_t i = 0; i < spec.vary.size(); ++i) {
      const std::string& k = spec.vary[i].key;
      if (k == "start" || k.compare(0, 6, "start.") == 0) {
        throw Error(name, line_of(value_nodes[i]), column_of(value_nodes[i]), "vary." + k,
                    "generated obstacles are placed around the base world's start: vary the "
                    "generators' region instead of the start");
      }
    }
  }

  // The base world as it is, then with its varied values set: each at a middle value, then
  // each in turn at its bounds (uniform, normal) or at every value it lists (choice, grid). A
  // key path or value the world cannot take is an error at its `vary` entry.
  std::vector<Override> overrides;
  for (const VariedValue& v : spec.vary) overrides.push_back({v.key, sample_value(v.distribution)});
  auto attempt = [&](const std::vector<Override>& o) {
    try {
      return load_world_string(spec.base_world, spec.base_name, spec.base_dir, o);
    } catch (const Error& e) {
      for (size_t i = 0; i < o.size(); ++i) {
        if (e.file() == override_source(o[i])) {
          throw Error(name, line_of(value_nodes[i]), column_of(value_nodes[i]),
                      "vary." + spec.vary[i].key, e.message());
        }
      }
      throw;
    }
  };
  const model::Model base = attempt({});
  for (int i = 0; i < 3; ++i) spec.start_position[i] = base.start.p_WB[i];
  spec.start_heading = math::rpy_from_quat(base.start.q_WB)[2];
  (void)attempt(overrides);
  for (size_t i = 0; i < spec.vary.size(); ++i) {
    const Distribution& d = spec.vary[i].distribution;
    std::vector<std::string> trials = d.values;
    if (d.kind != Distribution::Kind::kChoice && d.kind != Distribution::Kind::kGrid) {
      for (double x : {d.low, d.high}) trials.push_back(yaml_number(x));
    }
    for (const std::string& t : trials) {
      std::vector<Override> o = overrides;
      o[i].value = t;
      (void)attempt(o);
    }
  }
  return spec;
}

}  // namespace

double Parameter::min() const {
  if (!drawn) return value;
  if (distribution.kind != Distribution::Kind::kChoice) return distribution.low;
  double x = INFINITY;
  for (const std::string& v : distribution.values) x = std::min(x, std::strtod(v.c_str(), nullptr));
  return x;
}

double Parameter::max() const {
  if (!drawn) return value;
  if (distribution.kind != Distribution::Kind::kChoice) return distribution.high;
  double x = -INFINITY;
  for (const std::string& v : distribution.values) x = std::max(x, std::strtod(v.c_str(), nullptr));
  return x;
}

FieldSpec load_field_spec(const fs::path& file) {
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const YAML::Node root = load_yaml_file(file.string());
  return read_spec(root, file.string(), file.parent_path(), text);
}

FieldSpec parse_field_spec(const std::string& text, const std::string& name,
                           const fs::path& base_dir) {
  return read_spec(load_yaml_string(text, name), name, base_dir, text);
}

}  // namespace snookie::world
