#include "world/world_file.h"

#include <fmt/format.h>

#include <cmath>
#include <initializer_list>
#include <set>

#include "geometry/shape_check.h"
#include "mesh/mesh_loader.h"
#include "mesh/mesh_query.h"
#include "model/hull_clearance.h"
#include "world/imu_keys.h"
#include "world/vehicle_file.h"
#include "world/yaml_reader.h"

namespace snookie::world {
namespace {

namespace fs = std::filesystem;
using geometry::Box;
using geometry::Cylinder;
using geometry::Mesh;
using geometry::Obstacle;
using geometry::Sphere;
using geometry::Wall;
using math::Vec3;

math::Quat rotation_from_deg(const Vec3& rpy_deg) {
  return math::quat_from_rpy(math::deg_to_rad(rpy_deg.x()), math::deg_to_rad(rpy_deg.y()),
                             math::deg_to_rad(rpy_deg.z()));
}

void read_water(MapReader m, model::Water& w) {
  m.read("density", w.density, Range::kPositive, false);
  m.read("kinematic_viscosity", w.kinematic_viscosity, Range::kPositive, false);
  m.read_celsius("temperature_c", w.temperature);
  m.read("gravity", w.gravity, Range::kNonNegative, false);
  m.finish();
}

void read_start(MapReader m, model::StartState& s) {
  m.read("position", s.p_WB, false);
  double roll = 0, pitch = 0, heading = 0;
  m.read("heading_deg", heading, Range::kAny, false);
  m.read("pitch_deg", pitch, Range::kAny, false);
  m.read("roll_deg", roll, Range::kAny, false);
  s.q_WB = rotation_from_deg({roll, pitch, heading});
  m.read("velocity", s.v_B, false);
  Vec3 rates_deg = math::rad_to_deg(1.0) * s.w_B;
  m.read("angular_velocity_deg_s", rates_deg, false);
  s.w_B = math::deg_to_rad(1.0) * rates_deg;
  m.finish();
}

// A mesh obstacle: the file (relative to the world file), its units and scale, then the
// rotation and position of the box's convention.
Mesh read_mesh(MapReader& m, const fs::path& base_dir) {
  Mesh mesh;
  std::string file;
  m.read("file", file);
  const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : base_dir / file;
  mesh.file = fs::absolute(path).lexically_normal().string();
  mesh::MeshPlacement placement;
  m.read("units", mesh.units, false);
  const std::optional<double> unit = mesh::unit_length(mesh.units);
  if (!unit) m.fail("units", "expected m, cm or mm; got '" + mesh.units + "'");
  placement.unit = *unit;
  if (m.has("scale")) {
    if (m.node()["scale"].IsSequence()) {
      const std::vector<double> s = m.numbers("scale", Range::kPositive);
      if (s.size() != 3) {
        m.fail("scale",
               "expected a positive number or a list of 3 positive numbers [x, y, z], got " +
                   std::to_string(s.size()) + " numbers");
      }
      mesh.scale = Vec3(s[0], s[1], s[2]);
    } else {
      double s = 1;
      m.read("scale", s, Range::kPositive);
      mesh.scale = Vec3::Constant(s);
    }
  }
  placement.scale = mesh.scale;
  m.read("position", mesh.position, false);
  Vec3 rpy = Vec3::Zero();
  m.read("rotation_deg", rpy, false);
  mesh.rotation = rotation_from_deg(rpy);
  placement.rotation = mesh.rotation;
  placement.position = mesh.position;
  try {
    mesh.query = std::make_shared<const mesh::MeshQuery>(
        std::make_shared<const mesh::TriangleMesh>(mesh::load_mesh(path, placement)));
  } catch (const Error& e) {
    // The world's position of the `file` key, then the mesh file's own message.
    m.fail("file", e.what());
  }
  return mesh;
}

Obstacle read_obstacle(MapReader m, const fs::path& base_dir) {
  Obstacle o;
  m.read("name", o.name);
  std::string type;
  if (!m.has("type")) m.fail("type", "missing; expected one of wall, box, cylinder, sphere, mesh");
  m.read("type", type);
  if (type == "wall") {
    Wall w;
    m.read("point", w.point);
    m.read("normal", w.normal);
    o.shape = w;
  } else if (type == "box") {
    Box b;
    m.read("center", b.center);
    Vec3 size;
    m.read("size", size);
    b.half_extents = 0.5 * size;
    Vec3 rpy = Vec3::Zero();
    m.read("rotation_deg", rpy, false);
    b.rotation = rotation_from_deg(rpy);
    o.shape = b;
  } else if (type == "cylinder") {
    Cylinder c;
    m.read("center", c.center);
    m.read("axis", c.axis, false);
    m.read("radius", c.radius);
    m.read("length", c.length);
    o.shape = c;
  } else if (type == "sphere") {
    Sphere s;
    m.read("center", s.center);
    m.read("radius", s.radius);
    o.shape = s;
  } else if (type == "mesh") {
    o.shape = read_mesh(m, base_dir);
  } else {
    m.fail("type", "expected one of wall, box, cylinder, sphere, mesh; got '" + type + "'");
  }
  if (const auto problem = geometry::check_shape(o.shape))
    m.fail(problem->field, problem->expected);
  o.shape = geometry::normalized(std::move(o.shape));
  m.finish();
  return o;
}

void read_sensor_settings(MapReader m, model::SensorSettings& s) {
  std::string integrator = integrator_name(s.integrator);
  m.read("integrator", integrator, false);
  if (const auto i = integrator_from_name(integrator)) {
    s.integrator = *i;
  } else {
    m.fail("integrator", "expected fast or paper; got '" + integrator + "'");
  }
  m.read("obstacle_range", s.obstacle_range, Range::kNonNegative, false);
  std::string flow = s.flow->name();
  m.read("flow_model", flow, false);
  s.flow = flow::make_flow_model(flow);
  if (!s.flow) m.fail("flow_model", "expected mirror or exact; got '" + flow + "'");
  m.finish();
}

// A key whose value names one of `choices` (by `name`); `expected` says what each means.
template <typename E>
void read_choice(MapReader& r, const char* key, E& out, const char* (*name)(E),
                 std::initializer_list<E> choices, const char* expected) {
  std::string value = name(out);
  r.read(key, value, false);
  for (E c : choices) {
    if (value == name(c)) {
      out = c;
      return;
    }
  }
  std::string message = "expected ";
  message.append(expected).append("; got '").append(value).append("'");
  r.fail(key, message);
}

// The closed-loop mission: initial set points, timed changes, the controller's rate.
void read_mission(MapReader m, model::Mission& mission) {
  mission.enabled = true;
  auto read_set_points = [](MapReader& r, std::optional<double>& speed,
                            std::optional<double>& depth, std::optional<double>& bearing,
                            std::optional<double>& pitch) {
    r.read("speed", speed);
    r.read("depth", depth);
    std::optional<double> bearing_deg, pitch_deg;
    r.read("bearing_deg", bearing_deg);
    r.read("pitch_deg", pitch_deg);
    if (bearing_deg) bearing = math::deg_to_rad(*bearing_deg);
    if (pitch_deg) pitch = math::deg_to_rad(*pitch_deg);
  };
  model::SetPointChange start;
  read_set_points(m, start.speed, start.depth, start.bearing, start.pitch);
  control::SetPoints& sp = mission.initial;
  sp.speed = start.speed.value_or(sp.speed);
  sp.depth = start.depth.value_or(sp.depth);
  sp.bearing = start.bearing.value_or(sp.bearing);
  sp.pitch = start.pitch.value_or(sp.pitch);
  m.read("control_rate_hz", mission.control_rate, Range::kPositive, false);
  if (m.has("avoidance")) {
    control::AvoidanceParams& a = mission.avoidance;
    MapReader r = m.map("avoidance");
    a.enabled = true;
    r.read("enabled", a.enabled, false);
    r.read("filter_tau", a.filter_tau, Range::kPositive, false);
    read_choice(r, "criterion", a.criterion, control::criterion_name,
                {control::DetectionCriterion::kBoth, control::DetectionCriterion::kNorm},
                "both (the paper's: difference and norm) or norm");
    read_choice(r, "detector", a.detector, control::detector_name,
                {control::Detector::kPaper, control::Detector::kCompensated},
                "paper (the voltages themselves) or compensated (less the vehicle's own motion)");
    read_choice(r, "estimator", a.estimator, control::estimator_name,
                {control::Estimator::kPopulation, control::Estimator::kPattern},
                "population (the paper's) or pattern");
    if (a.estimator == control::Estimator::kPattern &&
        a.detector != control::Detector::kCompensated) {
      r.fail("estimator",
             "pattern needs `detector: compensated` (it fits the residual of the vehicle's own "
             "motion)");
    }
    read_choice(r, "steering", a.steering, control::steering_name,
                {control::Steering::kMirror, control::Steering::kAlong},
                "mirror (the paper's mirrored velocity) or along (along the obstacle)");
    read_choice(r, "rearm", a.rearm, control::rearm_name,
                {control::Rearm::kDelay, control::Rearm::kSettled},
                "delay (rearm_delay after the turn) or settled (once the cruise has settled)");
    double diff_mv = 1e3 * a.difference_threshold, norm_mv = 1e3 * a.norm_threshold;
    r.read("difference_threshold_mv", diff_mv, Range::kNonNegative, false);
    r.read("norm_threshold_mv", norm_mv, Range::kNonNegative, false);
    a.difference_threshold = 1e-3 * diff_mv;
    a.norm_threshold = 1e-3 * norm_mv;
    r.read("reverse_speed", a.reverse_speed, Range::kPositive, false);
    double tol_deg = math::rad_to_deg(a.bearing_tolerance);
    r.read("bearing_tolerance_deg", tol_deg, Range::kPositive, false);
    a.bearing_tolerance = math::deg_to_rad(tol_deg);
    r.read("rate_tolerance", a.rate_tolerance, Range::kPositive, false);
    r.read("cruise_speed", a.cruise_speed, Range::kNonNegative, false);
    r.read("rearm_delay", a.rearm_delay, Range::kNonNegative, false);
    r.read("settle_speed_tolerance", a.settle_speed_tolerance, Range::kPositive, false);
    r.read("resume_distance", a.resume_distance, Range::kPositive);
    r.finish();
  }
  if (m.has("imu")) {
    // Per channel {bias, stddev}; angles in degrees, rates in degrees per second.
    MapReader r = m.map("imu");
    for (const ImuChannelKey& key : kImuChannelKeys) {
      if (!r.has(key.key)) continue;
      control::ImuChannelNoise& c = mission.imu_noise.*key.channel;
      MapReader k = r.map(key.key);
      double bias = c.bias / key.to_si, stddev = c.stddev / key.to_si;
      k.read("bias", bias, Range::kAny, false);
      k.read("stddev", stddev, Range::kNonNegative, false);
      c.bias = bias * key.to_si;
      c.stddev = stddev * key.to_si;
      k.finish();
    }
    double seed = 0;
    r.read("seed", seed, Range::kNonNegative, false);
    if (seed != std::floor(seed) || seed > 9.0e15)
      r.fail("seed", "expected a whole number below 9e15");
    mission.imu_seed = static_cast<std::uint64_t>(seed);
    r.finish();
  }
  if (m.has("changes")) {
    const std::vector<YAML::Node> items = m.sequence("changes");
    for (size_t i = 0; i < items.size(); ++i) {
      MapReader c(items[i], m.file(), m.child_path("changes") + "[" + std::to_string(i) + "]");
      model::SetPointChange change;
      c.read("t", change.t, Range::kNonNegative);
      if (!mission.changes.empty() && change.t < mission.changes.back().t) {
        c.fail("t", "expected change times in increasing order");
      }
      read_set_points(c, change.speed, change.depth, change.bearing, change.pitch);
      if (!change.speed && !change.depth && !change.bearing && !change.pitch) {
        c.fail("t", "expected at least one of speed, depth, bearing_deg, pitch_deg with t");
      }
      c.finish();
      mission.changes.push_back(change);
    }
  }
  m.finish();
}

void read_simulation(MapReader m, model::SimParams& s) {
  m.read("duration", s.duration, Range::kPositive, false);
  m.read("dt", s.dt, Range::kPositive, false);
  if (s.dt > 0.1) m.fail("dt", "expected a physics step of at most 0.1 s");
  if (s.duration / s.dt > 1e9) m.fail("duration", "expected at most 1e9 steps of dt");
  m.read("stop_on_contact", s.stop_on_contact, false);
  if (m.has("limits")) {
    MapReader l = m.map("limits");
    l.read("max_speed", s.limits.max_speed, Range::kPositive, false);
    l.read("max_rate", s.limits.max_rate, Range::kPositive, false);
    l.read("max_distance", s.limits.max_distance, Range::kPositive, false);
    l.finish();
  }
  m.finish();
}

control::Schedule read_schedule(MapReader& parent, const std::vector<YAML::Node>& items,
                                size_t n_thrusters) {
  control::Schedule s;
  for (size_t i = 0; i < items.size(); ++i) {
    MapReader m(items[i], parent.file(),
                parent.child_path("schedule") + "[" + std::to_string(i) + "]");
    control::SchedulePiece p;
    m.read("t", p.start, Range::kNonNegative);
    if (!s.pieces.empty() && !(p.start > s.pieces.back().start)) {
      m.fail("t", "expected start times in increasing order");
    }
    if (m.has("thrusters")) {
      p.kind = control::SchedulePiece::Kind::kThrusters;
      const std::vector<double> f = m.numbers("thrusters");
      if (f.size() != n_thrusters) {
        m.fail("thrusters", "expected " + std::to_string(n_thrusters) +
                                " forces [N], one per thruster, got " + std::to_string(f.size()));
      }
      p.forces = Eigen::Map<const Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size()));
    } else {
      p.kind = control::SchedulePiece::Kind::kWrench;
      const char* keys[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
      bool any = false;
      for (int k = 0; k < 6; ++k) {
        any = any || m.has(keys[k]);
        m.read(keys[k], p.wrench[k], Range::kAny, false);
      }
      if (!any) {
        m.fail("thrusters", "missing; expected `thrusters` or surge/sway/heave/roll/pitch/yaw");
      }
    }
    m.finish();
    s.pieces.push_back(p);
  }
  return s;
}

// A hull that starts inside or touching an obstacle is an error at the start pose.
void check_start_clearance(MapReader& top, const model::Model& model) {
  const std::optional<model::StartOverlap> overlap = model::start_overlap(model);
  if (!overlap) return;
  const std::string message = start_overlap_message(*overlap);
  if (!top.has("start")) top.fail("start", message);
  MapReader start = top.map("start");
  start.fail("position", message);
}

model::VehicleParams read_vehicle_entry(MapReader m, const fs::path& base_dir,
                                        model::Model& model) {
  model::VehicleParams p;
  if (m.has("definition")) {
    if (m.has("file")) m.fail("file", "give either `file` or `definition`, not both");
    MapReader def = m.map("definition");
    read_vehicle(def, p, /*require_all=*/true);
    model.vehicle_file.clear();
  } else {
    std::string file;
    if (!m.has("file")) m.fail("file", "missing; expected `file` (a vehicle file) or `definition`");
    m.read("file", file);
    fs::path path = fs::path(file).is_absolute() ? fs::path(file) : base_dir / file;
    if (!fs::is_regular_file(path)) {
      m.fail("file", "cannot open vehicle file '" + path.string() + "'");
    }
    model.vehicle_file = path;
    p = load_vehicle(path);
  }
  if (m.has("overrides")) {
    MapReader o = m.map("overrides");
    read_vehicle(o, p, /*require_all=*/false);
  }
  m.finish();
  return p;
}

// A goal: {point, radius} or {plane: {point, normal}}.
model::Goal read_goal(MapReader g) {
  model::Goal goal;
  const bool has_point = g.has("point"), has_plane = g.has("plane");
  if (has_point == has_plane) {
    g.fail(has_point ? "plane" : "point",
           has_point ? "give either `point` (with `radius`) or `plane`, not both"
                     : "missing; expected `point` with `radius` (a sphere to enter) or `plane` "
                       "with `point` and `normal` (a plane to cross)");
  }
  if (has_point) {
    goal.kind = model::Goal::Kind::kPoint;
    g.read("point", goal.point);
    g.read("radius", goal.radius, Range::kPositive);
  } else {
    goal.kind = model::Goal::Kind::kPlane;
    MapReader plane = g.map("plane");
    plane.read("point", goal.point);
    plane.read("normal", goal.normal, true, /*nonzero=*/true);
    goal.normal.normalize();
    plane.finish();
  }
  g.finish();
  return goal;
}

model::Model read_world(const YAML::Node& root, const std::string& name, const fs::path& base_dir) {
  model::Model model;
  MapReader top(root, name, "");
  std::string ignored;
  top.read("name", ignored, false);
  top.read("description", ignored, false);
  if (top.has("water")) read_water(top.map("water"), model.water);
  if (!top.has("vehicle")) {
    top.fail("vehicle", "missing; expected a map with `file` (a vehicle file) or `definition`");
  }
  const model::VehicleParams params = read_vehicle_entry(top.map("vehicle"), base_dir, model);
  if (top.has("start")) read_start(top.map("start"), model.start);
  if (top.has("obstacles")) {
    std::set<std::string> names;
    const std::vector<YAML::Node> items = top.sequence("obstacles");
    for (size_t i = 0; i < items.size(); ++i) {
      MapReader m(items[i], name, "obstacles[" + std::to_string(i) + "]");
      Obstacle o = read_obstacle(m, base_dir);
      if (!names.insert(o.name).second) m.fail("name", "duplicate obstacle name '" + o.name + "'");
      model.obstacles.push_back(std::move(o));
    }
  }
  if (top.has("goal")) model.goal = read_goal(top.map("goal"));
  if (top.has("sensors")) read_sensor_settings(top.map("sensors"), model.sensors);
  if (top.has("simulation")) read_simulation(top.map("simulation"), model.sim);
  if (top.has("output")) {
    MapReader o = top.map("output");
    o.read("record_interval", model.sim.record_interval, Range::kNonNegative, false);
    o.finish();
  }
  if (top.has("mission")) {
    if (top.has("schedule"))
      top.fail("mission", "give either `mission` (autopilot) or `schedule` (open loop), not both");
    read_mission(top.map("mission"), model.mission);
    if (model.mission.control_rate * model.sim.dt > 1) {
      top.fail("mission", "expected a control rate of at most one tick per physics step");
    }
  }
  if (top.has("schedule")) {
    model.schedule = read_schedule(top, top.sequence("schedule"), params.thrusters.size());
  }
  top.finish();
  try {
    model::finalize(model, params);
  } catch (const std::invalid_argument& e) {
    top.fail("vehicle", e.what());
  }
  check_start_clearance(top, model);
  return model;
}

}  // namespace

model::VehicleParams load_vehicle(const fs::path& vehicle_file) {
  const YAML::Node root = load_yaml_file(vehicle_file.string());
  MapReader m(root, vehicle_file.string(), "");
  model::VehicleParams p;
  read_vehicle(m, p, /*require_all=*/true);
  return p;
}

model::Model load_world(const fs::path& world_file, const std::vector<Override>& overrides) {
  YAML::Node root = load_yaml_file(world_file.string());
  std::vector<std::string> applied;
  try {
    applied = apply_overrides(root, overrides);
    model::Model m = read_world(root, world_file.string(), world_file.parent_path());
    m.world_file = world_file;
    return m;
  } catch (const Error& e) {
    throw relocate(e, overrides, applied);
  }
}

model::Model load_world_string(const std::string& yaml, const std::string& name,
                               const fs::path& base_dir, const std::vector<Override>& overrides) {
  YAML::Node root = load_yaml_string(yaml, name);
  std::vector<std::string> applied;
  try {
    applied = apply_overrides(root, overrides);
    return read_world(root, name, base_dir);
  } catch (const Error& e) {
    throw relocate(e, overrides, applied);
  }
}

}  // namespace snookie::world
