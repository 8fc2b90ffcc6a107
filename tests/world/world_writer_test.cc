// resolved_world_yaml (src/world/world_writer.cc): the resolved world, loaded again, gives the
// same Model.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <tuple>
#include <variant>

#include "mesh/mesh_query.h"
#include "world/world_file.h"

namespace snookie::world {
using namespace geometry;  // the obstacle shapes
namespace {

namespace fs = std::filesystem;
using math::Vec3;

const fs::path kWorlds = SNOOKIE_WORLDS_DIR;

// Values that pass through a unit conversion (°C, degrees) may differ in the last bits.
constexpr double kTol = 1e-12;

void expect_vec(const Vec3& a, const Vec3& b, const std::string& what) {
  EXPECT_LT((a - b).norm(), kTol) << what << ": " << a.transpose() << " vs " << b.transpose();
}

void expect_same_shape(const Shape& a, const Shape& b, const std::string& what) {
  ASSERT_EQ(a.index(), b.index()) << what;
  if (const auto* w = std::get_if<Wall>(&a)) {
    const Wall& v = std::get<Wall>(b);
    expect_vec(w->point, v.point, what + ".point");
    expect_vec(w->normal, v.normal, what + ".normal");
  } else if (const auto* x = std::get_if<Box>(&a)) {
    const Box& y = std::get<Box>(b);
    expect_vec(x->center, y.center, what + ".center");
    expect_vec(x->half_extents, y.half_extents, what + ".half_extents");
    EXPECT_LT(x->rotation.angularDistance(y.rotation), kTol) << what << ".rotation";
  } else if (const auto* c = std::get_if<Cylinder>(&a)) {
    const Cylinder& d = std::get<Cylinder>(b);
    expect_vec(c->center, d.center, what + ".center");
    expect_vec(c->axis, d.axis, what + ".axis");
    EXPECT_EQ(c->radius, d.radius) << what;
    EXPECT_EQ(c->length, d.length) << what;
  } else if (const auto* s = std::get_if<Sphere>(&a)) {
    const Sphere& t = std::get<Sphere>(b);
    expect_vec(s->center, t.center, what + ".center");
    EXPECT_EQ(s->radius, t.radius) << what;
  } else if (const auto* m = std::get_if<Mesh>(&a)) {
    const Mesh& n = std::get<Mesh>(b);
    EXPECT_EQ(m->file, n.file) << what;
    EXPECT_EQ(m->units, n.units) << what;
    expect_vec(m->scale, n.scale, what + ".scale");
    expect_vec(m->position, n.position, what + ".position");
    EXPECT_LT(m->rotation.angularDistance(n.rotation), kTol) << what << ".rotation";
    // The placed vertices agree to the rounding of the rotation through degrees.
    const mesh::TriangleMesh &mx = m->query->mesh(), &my = n.query->mesh();
    ASSERT_EQ(mx.vertices.size(), my.vertices.size()) << what;
    EXPECT_EQ(mx.triangles, my.triangles) << what;
    for (size_t i = 0; i < mx.vertices.size(); ++i) {
      ASSERT_LT((mx.vertices[i] - my.vertices[i]).norm(), 1e-9) << what << " vertex " << i;
    }
  }
}

void expect_same_thermistor(const Thermistor& a, const Thermistor& b, const std::string& what) {
  EXPECT_EQ(a.A, b.A) << what;
  EXPECT_EQ(a.B, b.B) << what;
  EXPECT_EQ(a.n, b.n) << what;
  EXPECT_EQ(a.C, b.C) << what;
  EXPECT_EQ(a.beta, b.beta) << what;
  EXPECT_EQ(a.R0, b.R0) << what;
  EXPECT_NEAR(a.T0, b.T0, kTol) << what;
  EXPECT_EQ(a.current, b.current) << what;
}

void expect_same_vehicle(const model::VehicleParams& a, const model::VehicleParams& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.mass, b.mass);
  expect_vec(a.cg_offset, b.cg_offset, "cg_offset");
  EXPECT_EQ(a.c_forward, b.c_forward);
  EXPECT_EQ(a.c_side, b.c_side);
  ASSERT_EQ(a.thrusters.size(), b.thrusters.size());
  for (size_t i = 0; i < a.thrusters.size(); ++i) {
    const std::string what = "thrusters[" + std::to_string(i) + "]";
    EXPECT_EQ(a.thrusters[i].name, b.thrusters[i].name) << what;
    expect_vec(a.thrusters[i].position, b.thrusters[i].position, what + ".position");
    expect_vec(a.thrusters[i].direction, b.thrusters[i].direction, what + ".direction");
    EXPECT_EQ(a.thrusters[i].max_force, b.thrusters[i].max_force) << what;
  }
  ASSERT_EQ(a.sensors.size(), b.sensors.size());
  for (size_t i = 0; i < a.sensors.size(); ++i) {
    const std::string what = "sensors[" + std::to_string(i) + "]";
    const model::SensorSpec &s = a.sensors[i], &t = b.sensors[i];
    EXPECT_EQ(s.name, t.name) << what;
    EXPECT_NEAR(s.polar, t.polar, kTol) << what;
    EXPECT_NEAR(s.azimuth, t.azimuth, kTol) << what;
    ASSERT_EQ(s.direction.has_value(), t.direction.has_value()) << what;
    if (s.direction) expect_vec(*s.direction, *t.direction, what + ".direction");
    expect_same_thermistor(s.thermistor, t.thermistor, what);
  }
  const control::AutopilotGains &x = a.autopilot, &y = b.autopilot;
  for (auto [what, g, h] : {std::tuple{"roll", &x.roll, &y.roll},
                            {"pitch", &x.pitch, &y.pitch},
                            {"yaw", &x.yaw, &y.yaw},
                            {"depth", &x.depth, &y.depth},
                            {"speed", &x.speed, &y.speed}}) {
    EXPECT_EQ(g->kp, h->kp) << "autopilot." << what;
    EXPECT_EQ(g->kd, h->kd) << "autopilot." << what;
    EXPECT_EQ(g->limit, h->limit) << "autopilot." << what;
  }
}

// Angles pass through degrees: kTol.
void expect_same_set_point(const std::optional<double>& a, const std::optional<double>& b,
                           const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (a) {
    EXPECT_NEAR(*a, *b, kTol) << what;
  }
}

void expect_same_mission(const model::Mission& a, const model::Mission& b) {
  EXPECT_EQ(a.enabled, b.enabled);
  EXPECT_EQ(a.control_rate, b.control_rate);
  EXPECT_EQ(a.initial.speed, b.initial.speed);
  EXPECT_EQ(a.initial.depth, b.initial.depth);
  EXPECT_NEAR(a.initial.bearing, b.initial.bearing, kTol);
  EXPECT_NEAR(a.initial.pitch, b.initial.pitch, kTol);
  ASSERT_EQ(a.changes.size(), b.changes.size());
  for (size_t i = 0; i < a.changes.size(); ++i) {
    const std::string what = "mission.changes[" + std::to_string(i) + "]";
    const model::SetPointChange &c = a.changes[i], &e = b.changes[i];
    EXPECT_EQ(c.t, e.t) << what;
    expect_same_set_point(c.speed, e.speed, what + ".speed");
    expect_same_set_point(c.depth, e.depth, what + ".depth");
    expect_same_set_point(c.bearing, e.bearing, what + ".bearing");
    expect_same_set_point(c.pitch, e.pitch, what + ".pitch");
  }
  const control::AvoidanceParams &p = a.avoidance, &q = b.avoidance;
  EXPECT_EQ(p.enabled, q.enabled);
  EXPECT_EQ(p.filter_tau, q.filter_tau);
  EXPECT_EQ(p.criterion, q.criterion);
  EXPECT_EQ(p.detector, q.detector);
  EXPECT_EQ(p.estimator, q.estimator);
  EXPECT_NEAR(p.difference_threshold, q.difference_threshold, kTol);  // through millivolts
  EXPECT_NEAR(p.norm_threshold, q.norm_threshold, kTol);
  EXPECT_EQ(p.reverse_speed, q.reverse_speed);
  EXPECT_NEAR(p.bearing_tolerance, q.bearing_tolerance, kTol);
  EXPECT_EQ(p.rate_tolerance, q.rate_tolerance);
  EXPECT_EQ(p.cruise_speed, q.cruise_speed);
  EXPECT_EQ(p.rearm_delay, q.rearm_delay);
  EXPECT_EQ(p.steering, q.steering);
  EXPECT_EQ(p.rearm, q.rearm);
  EXPECT_EQ(p.settle_speed_tolerance, q.settle_speed_tolerance);
  EXPECT_EQ(p.resume_distance, q.resume_distance);
}

// Every field of the Model that the world file determines.
void expect_same_model(const model::Model& a, const model::Model& b) {
  EXPECT_EQ(a.water.density, b.water.density);
  EXPECT_EQ(a.water.kinematic_viscosity, b.water.kinematic_viscosity);
  EXPECT_NEAR(a.water.temperature, b.water.temperature, kTol);
  EXPECT_EQ(a.water.gravity, b.water.gravity);

  expect_same_vehicle(a.vehicle.params, b.vehicle.params);
  // The derived matrices follow from the same parameters.
  EXPECT_NEAR(a.vehicle.mass, b.vehicle.mass, kTol);
  EXPECT_LT((a.vehicle.mu - b.vehicle.mu).norm(), 1e-9);
  EXPECT_LT((a.vehicle.thruster_matrix - b.vehicle.thruster_matrix).norm(), kTol);
  EXPECT_EQ(a.thrust_limits, b.thrust_limits);

  expect_vec(a.start.p_WB, b.start.p_WB, "start.position");
  EXPECT_LT(a.start.q_WB.angularDistance(b.start.q_WB), kTol);
  expect_vec(a.start.v_B, b.start.v_B, "start.velocity");
  expect_vec(a.start.w_B, b.start.w_B, "start.angular_velocity");

  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].name, b.obstacles[i].name);
    expect_same_shape(a.obstacles[i].shape, b.obstacles[i].shape,
                      "obstacles[" + std::to_string(i) + "]");
  }

  EXPECT_EQ(a.sensors.integrator, b.sensors.integrator);
  EXPECT_EQ(a.sensors.obstacle_range, b.sensors.obstacle_range);
  EXPECT_EQ(a.sensors.flow->name(), b.sensors.flow->name());

  EXPECT_EQ(a.sim.dt, b.sim.dt);
  EXPECT_EQ(a.sim.duration, b.sim.duration);
  EXPECT_EQ(a.sim.record_interval, b.sim.record_interval);
  EXPECT_EQ(a.sim.stop_on_contact, b.sim.stop_on_contact);
  EXPECT_EQ(a.sim.limits.max_speed, b.sim.limits.max_speed);
  EXPECT_EQ(a.sim.limits.max_rate, b.sim.limits.max_rate);
  EXPECT_EQ(a.sim.limits.max_distance, b.sim.limits.max_distance);

  ASSERT_EQ(a.schedule.pieces.size(), b.schedule.pieces.size());
  for (size_t i = 0; i < a.schedule.pieces.size(); ++i) {
    const control::SchedulePiece &p = a.schedule.pieces[i], &q = b.schedule.pieces[i];
    EXPECT_EQ(p.start, q.start) << "schedule[" << i << "]";
    EXPECT_EQ(p.kind, q.kind) << "schedule[" << i << "]";
    EXPECT_EQ(p.forces, q.forces) << "schedule[" << i << "]";
    EXPECT_EQ(p.wrench, q.wrench) << "schedule[" << i << "]";
  }
  expect_same_mission(a.mission, b.mission);
}

// Loads the resolved text of m again (no base folder needed: the vehicle is inline).
model::Model reload(const model::Model& m) {
  return load_world_string(resolved_world_yaml(m), "resolved.yaml", fs::path("/nonexistent"));
}

const char* kEverything = R"(
name: everything
water: {density: 1025, kinematic_viscosity: 1.3e-6, temperature_c: 11.5, gravity: 9.79}
vehicle:
  file: vehicles/snookie.yaml
  overrides:
    name: heavy snookie
    mass_kg: 33.5
    cg_offset: [0.01, 0, -0.02]
    geometry: {length: 0.8}
    drag: {c_forward: 0.25}
start:
  position: [0.5, -1.25, -3]
  heading_deg: -35
  pitch_deg: 12.5
  roll_deg: 3
  velocity: [0.3, 0.01, -0.02]
  angular_velocity_deg_s: [1, -2, 7.5]
obstacles:
  - {name: wall, type: wall, point: [5, 0, 0], normal: [-1, 0.2, 0.1]}
  - {name: crate, type: box, center: [3, 2, -2], size: [1, 0.5, 2], rotation_deg: [10, -20, 30]}
  - {name: pole, type: cylinder, center: [2, -2, -2], axis: [0.1, 0, 1], radius: 0.045, length: 3}
  - {name: "null", type: sphere, center: [-3, 0, -2.5], radius: 0.3333333333333333}
sensors: {integrator: paper, obstacle_range: 0.75}
simulation:
  duration: 12.5
  dt: 0.0005
  stop_on_contact: true
  limits: {max_speed: 7, max_rate: 30, max_distance: 250}
output: {record_interval: 0.02}
schedule:
  - {t: 0, surge: 1.5, sway: 0.1, heave: -0.2, roll: 0.01, pitch: -0.02, yaw: 0.3}
  - {t: 2.5, thrusters: [1, -1, 0.5, -0.5, 2, 2.25]}
  - {t: 7, surge: 0}
)";

TEST(WorldWriter, RoundTripsEveryField) {
  const model::Model m = load_world_string(kEverything, "everything.yaml", kWorlds);
  // The input really exercises what it claims to.
  ASSERT_EQ(m.obstacles.size(), 4U);
  ASSERT_TRUE(m.vehicle.params.mass.has_value());
  ASSERT_EQ(m.schedule.pieces.size(), 3U);
  ASSERT_EQ(m.schedule.pieces[1].kind, control::SchedulePiece::Kind::kThrusters);
  ASSERT_EQ(m.schedule.pieces[2].kind, control::SchedulePiece::Kind::kWrench);

  const std::string text = resolved_world_yaml(m);
  SCOPED_TRACE(text);
  model::Model r;
  ASSERT_NO_THROW(r = reload(m));
  expect_same_model(m, r);
  EXPECT_TRUE(r.vehicle_file.empty());  // the vehicle is inline now
  // Writing the reloaded model again changes nothing that matters.
  expect_same_model(m, reload(r));
}

// A closed-loop mission (exclusive with `schedule`) and autopilot gains overridden in part: a
// half-overridden loop keeps its other defaults, and those survive the round trip too.
const char* kMission = R"(
name: mission
vehicle:
  file: vehicles/snookie.yaml
  overrides:
    autopilot:
      yaw: {kp: 3.5, kd: 1.25, limit: 2.5}
      depth: {kp: 15}
      speed: {kp: 40, kd: 0.5}
start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}
mission:
  speed: 0.15
  depth: 2.25
  bearing_deg: -30
  pitch_deg: 5
  control_rate_hz: 40
  avoidance: {filter_tau: 1.5, criterion: norm, detector: compensated, estimator: pattern,
              difference_threshold_mv: 0.8, norm_threshold_mv: 1.2, reverse_speed: 0.05,
              bearing_tolerance_deg: 4, rate_tolerance: 0.04, cruise_speed: 0.12,
              rearm_delay: 3, steering: along, rearm: settled, settle_speed_tolerance: 0.004,
              resume_distance: 1.5}
  changes:
    - {t: 0.5, depth: 3}
    - {t: 2, bearing_deg: 135, speed: 0.2}
    - {t: 2, pitch_deg: -7.5}
    - {t: 9.75, speed: 0, depth: 1, bearing_deg: 0.1, pitch_deg: 0}
simulation: {duration: 12, dt: 0.001}
)";

TEST(WorldWriter, RoundTripsAMissionAndAutopilotGains) {
  const model::Model m = load_world_string(kMission, "mission.yaml", kWorlds);
  ASSERT_TRUE(m.mission.enabled);
  ASSERT_EQ(m.mission.changes.size(), 4U);
  ASSERT_EQ(m.vehicle.params.autopilot.yaw.kp, 3.5);
  ASSERT_EQ(m.vehicle.params.autopilot.depth.kp, 15.0);
  ASSERT_EQ(m.vehicle.params.autopilot.depth.kd, control::AutopilotGains{}.depth.kd);
  ASSERT_EQ(m.vehicle.params.autopilot.speed.limit, control::AutopilotGains{}.speed.limit);
  ASSERT_EQ(m.mission.avoidance.steering, control::Steering::kAlong);
  ASSERT_EQ(m.mission.avoidance.resume_distance, 1.5);
  const std::string text = resolved_world_yaml(m);
  SCOPED_TRACE(text);
  model::Model r;
  ASSERT_NO_THROW(r = reload(m));
  expect_same_model(m, r);
  EXPECT_TRUE(r.schedule.pieces.empty());
  expect_same_model(m, reload(r));
}

TEST(WorldWriter, RoundTripsTheExampleWorlds) {
  for (const char* name : {"open_water.yaml", "wall_ahead.yaml", "rocks.yaml", "tank.yaml"}) {
    SCOPED_TRACE(name);
    const model::Model m = load_world(kWorlds / name);
    model::Model r;
    ASSERT_NO_THROW(r = reload(m)) << resolved_world_yaml(m);
    expect_same_model(m, r);
  }
}

TEST(WorldWriter, RoundTripsDefaultsAndAnEmptySchedule) {
  const model::Model m =
      load_world_string("vehicle: {file: vehicles/snookie.yaml}\n", "min.yaml", kWorlds);
  const model::Model r = reload(m);
  expect_same_model(m, r);
  EXPECT_TRUE(r.schedule.pieces.empty());
  EXPECT_TRUE(r.obstacles.empty());
}

}  // namespace
}  // namespace snookie::world
