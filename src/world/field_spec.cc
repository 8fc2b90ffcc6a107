#include "world/field_spec.h"

#include <cmath>
#include <fstream>

#include "world/world_file.h"
#include "world/yaml_reader.h"

namespace snookie::world {
namespace {

namespace fs = std::filesystem;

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
  top.finish();

  // The base world as it is, then with its varied values set: each at a middle value, then
  // each in turn at its bounds (uniform, normal) or at every value it lists (choice, grid). A
  // key path or value the world cannot take is an error at its `vary` entry.
  std::vector<Override> overrides;
  for (const VariedValue& v : spec.vary) overrides.push_back({v.key, sample_value(v.distribution)});
  auto attempt = [&](const std::vector<Override>& o) {
    try {
      (void)load_world_string(spec.base_world, spec.base_name, spec.base_dir, o);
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
  attempt({});
  attempt(overrides);
  for (size_t i = 0; i < spec.vary.size(); ++i) {
    const Distribution& d = spec.vary[i].distribution;
    std::vector<std::string> trials = d.values;
    if (d.kind != Distribution::Kind::kChoice && d.kind != Distribution::Kind::kGrid) {
      for (double x : {d.low, d.high}) trials.push_back(yaml_number(x));
    }
    for (const std::string& t : trials) {
      std::vector<Override> o = overrides;
      o[i].value = t;
      attempt(o);
    }
  }
  return spec;
}

}  // namespace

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
