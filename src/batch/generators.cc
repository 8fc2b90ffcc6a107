#include "batch/generators.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "batch/sampling.h"
#include "math/rotation.h"
#include "snookie/error.h"
#include "world/world_file.h"

namespace snookie::batch {
namespace {

using math::Vec3;
using world::Generator;
using world::Parameter;

constexpr double kPi = 3.14159265358979323846;
constexpr int kTries = 1000;

// What spacing and the start zone are checked against: a bounding sphere, or for a vertical
// cylinder a disc (its horizontal section, whatever the height).
struct Bound {
  Vec3 center;
  double radius = 0;
  bool vertical = false;
};

double gap(const Bound& a, const Bound& b) {
  Vec3 d = a.center - b.center;
  if (a.vertical || b.vertical) d.z() = 0;
  return d.norm() - a.radius - b.radius;
}

double distance_from(const Vec3& p, const Bound& b) {
  Vec3 d = b.center - p;
  if (b.vertical) d.z() = 0;
  return d.norm() - b.radius;
}

// The draws of one generator: its own stream, its counter running on.
struct Draws {
  std::uint64_t seed, stream, counter = 0;
  double unit() { return unit_draw(seed, stream, counter++); }
  double between(double low, double high) { return low + (high - low) * unit(); }
  std::vector<world::Override> taken;  // this try's drawn numbers, by name
  double value(const Parameter& p, const char* name) {
    if (!p.drawn) return p.value;
    const double x = draw_number(p.distribution, seed, stream, counter);
    taken.push_back({name, world::yaml_number(x)});
    return x;
  }
};

std::string number(double x) { return world::yaml_number(x); }
std::string vec(const Vec3& v) {
  std::string out = "[";  // appended piece by piece: gcc 12 warns falsely on "[" + string
  out.append(number(v.x())).append(", ").append(number(v.y())).append(", ");
  return out.append(number(v.z())).append("]");
}

// [roll, pitch, yaw] in degrees of a rotation of the kind asked for; `random` is uniform over
// all rotations (Haar measure: yaw and roll uniform, sin(pitch) uniform in [-1, 1]).
Vec3 rotation_deg(Generator::Turn turn, Draws& draw) {
  if (turn == Generator::Turn::kNone) return Vec3::Zero();
  const double yaw = draw.between(-180, 180);
  if (turn == Generator::Turn::kYaw) return Vec3(0, 0, yaw);
  const double roll = draw.between(-180, 180);
  const double pitch = std::asin(draw.between(-1, 1)) * 180 / kPi;
  return Vec3(roll, pitch, yaw);
}

[[noreturn]] void cannot_place(const world::FieldSpec& spec, const Generator& g, long k,
                               const std::string& why) {
  throw Error(spec.file, g.line, g.column, g.key,
              "could not place obstacle " + std::to_string(k + 1) + " of " +
                  std::to_string(g.count) + " in " + std::to_string(kTries) + " tries: " + why);
}

}  // namespace

std::vector<world::Override> generate_obstacles(const world::FieldSpec& spec, std::uint64_t seed,
                                                std::vector<world::Override>* drawn) {
  std::vector<world::Override> out;
  std::vector<Bound> placed;
  const Vec3 start(spec.start_position[0], spec.start_position[1], spec.start_position[2]);
  const Vec3 ahead(std::cos(spec.start_heading), std::sin(spec.start_heading), 0);
  for (size_t gi = 0; gi < spec.generate.size(); ++gi) {
    const Generator& g = spec.generate[gi];
    Draws draw{seed, 0x47454e0000000000ULL + gi, 0, {}};  // "GEN" and the generator's index
    const Vec3 lo(g.region_min[0], g.region_min[1], g.region_min[2]);
    const Vec3 hi(g.region_max[0], g.region_max[1], g.region_max[2]);
    for (long k = 0; k < g.count; ++k) {
      const std::string name = nlohmann::json(g.name + "_" + std::to_string(k)).dump();
      std::string yaml;
      bool crowded = false;
      for (int attempt = 0; attempt < kTries && yaml.empty(); ++attempt) {
        draw.taken.clear();
        if (g.kind == Generator::Kind::kWalls) {
          // The plane crosses the start heading `distance` ahead; its normal makes the angle
          // `incidence` with the heading (0: head-on), as in worlds/fig9_wall*.yaml.
          const double incidence = draw.value(g.incidence_deg, "incidence_deg") * kPi / 180;
          const double distance = draw.value(g.distance, "distance");
          if (distance * std::cos(incidence) < spec.start_zone) continue;
          const Vec3 point = start + distance * ahead;
          const double along = spec.start_heading - incidence;
          const Vec3 normal(-std::cos(along), -std::sin(along), 0);
          yaml = "{name: " + name + ", type: wall, point: " + vec(point) +
                 ", normal: " + vec(normal) + "}";
          break;
        }
        // A size, then a place inside the region with the bound's margin.
        Bound b;
        Vec3 margin;
        std::string shape;
        switch (g.kind) {
          case Generator::Kind::kCylinders: {
            const double r = draw.value(g.radius, "radius"),
                         length = draw.value(g.length, "length");
            b.radius = r;
            b.vertical = true;
            margin = Vec3(r, r, length / 2);
            shape = ", type: cylinder, axis: [0, 0, 1], radius: " + number(r) +
                    ", length: " + number(length);
            break;
          }
          case Generator::Kind::kSpheres: {
            const double r = draw.value(g.radius, "radius");
            b.radius = r;
            margin = Vec3::Constant(r);
            shape = ", type: sphere, radius: " + number(r);
            break;
          }
          case Generator::Kind::kBoxes: {
            const double x = draw.value(g.size[0], "size_x"), y = draw.value(g.size[1], "size_y");
            const Vec3 size(x, y, draw.value(g.size[2], "size_z"));
            b.radius = 0.5 * size.norm();
            margin = Vec3::Constant(b.radius);
            shape = ", type: box, size: " + vec(size) +
                    ", rotation_deg: " + vec(rotation_deg(g.turn, draw));
            break;
          }
          case Generator::Kind::kMeshes: {
            const double scale = draw.value(g.scale, "scale");
            b.radius = g.mesh_radius * scale;
            margin = Vec3::Constant(b.radius);
            shape = ", type: mesh, file: " + nlohmann::json(g.file).dump() + ", units: " + g.units +
                    ", scale: " + number(scale) +
                    ", rotation_deg: " + vec(rotation_deg(g.turn, draw));
            break;
          }
          case Generator::Kind::kWalls:
            break;
        }
        bool fits = true;
        for (int i = 0; i < 3; ++i) {
          fits = fits && lo[i] + margin[i] <= hi[i] - margin[i];
          b.center[i] = draw.between(lo[i] + margin[i], hi[i] - margin[i]);
        }
        if (!fits || distance_from(start, b) < spec.start_zone) continue;
        bool apart = true;
        for (const Bound& other : placed) {
          if (gap(b, other) < g.spacing) {
            apart = false;
            break;
          }
        }
        if (!apart) {
          crowded = true;
          continue;
        }
        placed.push_back(b);
        const char* at = g.kind == Generator::Kind::kMeshes ? ", position: " : ", center: ";
        yaml = "{name: " + name + shape + at + vec(b.center) + "}";
      }
      if (yaml.empty()) {
        cannot_place(spec, g, k,
                     g.kind == Generator::Kind::kWalls
                         ? "every plane drawn came nearer the start than start_zone"
                     : crowded ? "the region is too full for this count and spacing"
                               : "no obstacle drawn fits the region clear of the start zone");
      }
      out.push_back({"obstacles[+]", yaml});
      if (drawn && g.count == 1) {
        for (const world::Override& t : draw.taken)
          drawn->push_back({g.key + "." + t.key, t.value});
      }
    }
  }
  return out;
}

RunValues run_values(const world::FieldSpec& spec, long point, long run) {
  RunValues v;
  v.overrides = draw_values(spec, point, run);
  v.drawn = v.overrides;
  const std::vector<world::Override> obstacles =
      generate_obstacles(spec, run_seed(spec.seed, point, run), &v.drawn);
  v.overrides.insert(v.overrides.end(), obstacles.begin(), obstacles.end());
  return v;
}

std::vector<world::Override> run_overrides(const world::FieldSpec& spec, long point, long run) {
  return run_values(spec, point, run).overrides;
}

std::vector<std::string> drawn_keys(const world::FieldSpec& spec) {
  // Every run draws the same values by the same names: the first run's are the keys.
  std::vector<std::string> keys;
  for (const world::Override& d : run_values(spec, 0, 0).drawn) keys.push_back(d.key);
  return keys;
}

void try_generators(const world::FieldSpec& spec) {
  if (spec.generate.empty()) return;
  const std::vector<world::Override> values = run_overrides(spec, 0, 0);
  try {
    (void)world::load_world_string(spec.base_world, spec.base_name, spec.base_dir, values);
  } catch (const Error& e) {
    const world::Generator& g = spec.generate.front();
    throw Error(spec.file, g.line, g.column, "generate",
                "the first run's field does not load: " + std::string(e.what()));
  }
}

}  // namespace snookie::batch
