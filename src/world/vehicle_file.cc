#include "world/vehicle_file.h"

namespace snookie::world {

void read_vehicle(MapReader& map, model::VehicleParams& p, bool require_all) {
  map.read("name", p.name, require_all);
  if (require_all || map.has("geometry")) {
    MapReader g = map.map("geometry");
    g.read("radius", p.radius, Range::kPositive, require_all);
    g.read("length", p.length, Range::kPositive, require_all);
    if (p.length < 2 * p.radius) g.fail("length", "expected length >= 2 * radius (a capsule)");
    g.finish();
  }
  map.read("mass_kg", p.mass, Range::kPositive);
  map.read("cg_offset", p.cg_offset, /*required=*/false);
  if (require_all || map.has("drag")) {
    MapReader d = map.map("drag");
    d.read("c_forward", p.c_forward, Range::kNonNegative, require_all);
    d.read("c_side", p.c_side, Range::kNonNegative, require_all);
    d.finish();
  }
  if (require_all || map.has("thrusters")) {
    const std::vector<YAML::Node> items = map.sequence("thrusters");
    if (items.empty()) map.fail("thrusters", "expected at least one thruster");
    p.thrusters.clear();
    for (size_t i = 0; i < items.size(); ++i) {
      MapReader t(items[i], map.file(), map.child_path("thrusters") + "[" + std::to_string(i) + "]");
      model::Thruster th;
      t.read("name", th.name);
      t.read("position", th.position);
      t.read("direction", th.direction, true, /*nonzero=*/true);
      th.direction.normalize();
      t.read("max_force", th.max_force, Range::kPositive);
      t.finish();
      p.thrusters.push_back(th);
    }
  }
  map.finish();
}

}  // namespace snookie::world
