#include "world/vehicle_file.h"

#include <utility>

#include "sensors/thermistor.h"

namespace snookie::world {
namespace {

// Thermistor constants (§III); every key optional over `p`.
void read_thermistor(MapReader m, Thermistor& p) {
  for (auto [key, value] : {std::pair{"A", &p.A},
                            {"B", &p.B},
                            {"n", &p.n},
                            {"C", &p.C},
                            {"beta", &p.beta},
                            {"R0", &p.R0},
                            {"current", &p.current}}) {
    m.read(key, *value, Range::kAny, false);
  }
  m.read_celsius("T0_c", p.T0);
  if (const auto problem = sensors::check_thermistor(p)) {
    m.fail(problem->field == "T0" ? "T0_c" : problem->field, problem->expected);
  }
  m.finish();
}

void read_sensors(MapReader m, model::VehicleParams& p) {
  Thermistor common;
  if (!p.sensors.empty()) common = p.sensors.front().thermistor;
  if (m.has("thermistor")) read_thermistor(m.map("thermistor"), common);
  if (m.has("array")) {
    const std::vector<YAML::Node> items = m.sequence("array");
    p.sensors.clear();
    for (size_t i = 0; i < items.size(); ++i) {
      MapReader s(items[i], m.file(), m.child_path("array") + "[" + std::to_string(i) + "]");
      model::SensorSpec spec;
      spec.thermistor = common;
      s.read("name", spec.name);
      double polar_deg = 0, azimuth_deg = 0;
      s.read("polar_deg", polar_deg, Range::kNonNegative);
      if (polar_deg > 180) s.fail("polar_deg", "expected a polar angle from 0 to 180 degrees");
      s.read("azimuth_deg", azimuth_deg);
      spec.polar = math::deg_to_rad(polar_deg);
      spec.azimuth = math::deg_to_rad(azimuth_deg);
      if (s.has("direction")) {
        math::Vec3 dir;
        s.read("direction", dir, true, /*nonzero=*/true);
        spec.direction = dir;
      }
      if (s.has("thermistor")) read_thermistor(s.map("thermistor"), spec.thermistor);
      s.finish();
      p.sensors.push_back(spec);
    }
  } else {
    for (model::SensorSpec& spec : p.sensors) spec.thermistor = common;
  }
  m.finish();
}

void read_gains(MapReader m, control::PdGains& g) {
  m.read("kp", g.kp, Range::kNonNegative, false);
  m.read("kd", g.kd, Range::kNonNegative, false);
  m.read("limit", g.limit, Range::kPositive, false);
  m.finish();
}

// §V-D PD gains, each loop optional over the defaults of control::AutopilotGains.
void read_autopilot(MapReader m, control::AutopilotGains& a) {
  for (auto [key, gains] : {std::pair{"roll", &a.roll},
                            {"pitch", &a.pitch},
                            {"yaw", &a.yaw},
                            {"depth", &a.depth},
                            {"speed", &a.speed}}) {
    if (m.has(key)) read_gains(m.map(key), *gains);
  }
  m.finish();
}

}  // namespace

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
    d.read("skin_friction", p.skin_friction, false);
    d.read("strip_theory", p.strip_theory, false);
    d.finish();
  }
  if (require_all || map.has("thrusters")) {
    const std::vector<YAML::Node> items = map.sequence("thrusters");
    if (items.empty()) map.fail("thrusters", "expected at least one thruster");
    p.thrusters.clear();
    for (size_t i = 0; i < items.size(); ++i) {
      MapReader t(items[i], map.file(),
                  map.child_path("thrusters") + "[" + std::to_string(i) + "]");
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
  if (map.has("sensors")) read_sensors(map.map("sensors"), p);
  if (map.has("autopilot")) read_autopilot(map.map("autopilot"), p.autopilot);
  map.finish();
}

}  // namespace snookie::world
