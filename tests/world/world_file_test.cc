#include "world/world_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "geometry/nearest_surface.h"
#include "mesh/mesh_query.h"
#include "snookie/error.h"
#include "tests/support/mesh_writer.h"
#include "tests/support/shapes.h"

namespace snookie::world {
using namespace geometry;  // the obstacle shapes
namespace {

namespace fs = std::filesystem;
using math::Vec3;

constexpr double kPi = std::numbers::pi;
const fs::path kWorlds = SNOOKIE_WORLDS_DIR;

double deg(double d) { return d * kPi / 180; }

// R = Rz(yaw) Ry(pitch) Rx(roll) (DESIGN.md: roll, pitch, heading about x, y, z).
math::Quat rpy_deg(double roll, double pitch, double yaw) {
  return math::Quat(Eigen::AngleAxisd(deg(yaw), Vec3::UnitZ()) *
                    Eigen::AngleAxisd(deg(pitch), Vec3::UnitY()) *
                    Eigen::AngleAxisd(deg(roll), Vec3::UnitX()));
}

model::Model load(const std::string& yaml) {
  return load_world_string(yaml, "inline.yaml", kWorlds);
}

// 1-based line and column of the first occurrence of `token` in `text`.
std::pair<int, int> position_of(const std::string& text, const std::string& token) {
  const size_t at = text.find(token);
  EXPECT_NE(at, std::string::npos) << token;
  int line = 1, column = 1;
  for (size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// The Error that loading `yaml` throws (fails the test when there is none).
Error error_of(const std::string& yaml) {
  try {
    (void)load(yaml);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no Error for:\n" << yaml;
  return Error("", 0, 0, "", "");
}

void expect_vec(const Vec3& actual, const Vec3& expected, double tol = 1e-12) {
  EXPECT_LT((actual - expected).norm(), tol)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

void expect_rotation(const math::Quat& actual, const math::Quat& expected) {
  EXPECT_LT(actual.angularDistance(expected), 1e-12);
}

// Snookie's vehicle file (worlds/vehicles/snookie.yaml): a = 0.125 m, L = 0.74 m, six ±7 N
// thrusters, four pushing forward and two up.
void expect_snookie(const model::VehicleParams& p) {
  EXPECT_EQ(p.name, "snookie");
  EXPECT_DOUBLE_EQ(p.radius, 0.125);
  EXPECT_DOUBLE_EQ(p.length, 0.74);
  EXPECT_FALSE(p.mass.has_value());
  EXPECT_DOUBLE_EQ(p.c_forward, 0.3);
  EXPECT_DOUBLE_EQ(p.c_side, 0.3);
  const char* names[] = {"upper_left",  "upper_right",   "lower_left",
                         "lower_right", "vertical_left", "vertical_right"};
  ASSERT_EQ(p.thrusters.size(), 6U);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(p.thrusters[i].name, names[i]);
    EXPECT_DOUBLE_EQ(p.thrusters[i].max_force, 7);
    expect_vec(p.thrusters[i].direction, i < 4 ? Vec3::UnitX() : Vec3::UnitZ());
  }
  expect_vec(p.thrusters[0].position, {-0.25, 0.13, 0.13});
  expect_vec(p.thrusters[5].position, {0.0, -0.20, 0.0});
}

// §V-A: neutral buoyancy, m = ρπ[4a³/3 + a²(L - 2a)].
double neutral_mass(double rho, double a, double length) {
  return rho * kPi * (4 * a * a * a / 3 + a * a * (length - 2 * a));
}

TEST(WorldFile, LoadsOpenWater) {
  const model::Model m = load_world(kWorlds / "open_water.yaml");
  EXPECT_EQ(m.world_file, kWorlds / "open_water.yaml");
  EXPECT_EQ(fs::weakly_canonical(m.vehicle_file),
            fs::weakly_canonical(kWorlds / "vehicles" / "snookie.yaml"));
  EXPECT_DOUBLE_EQ(m.water.density, 1000);
  EXPECT_DOUBLE_EQ(m.water.kinematic_viscosity, 1.0e-6);
  EXPECT_NEAR(m.water.temperature, 293.15, 1e-12);
  expect_snookie(m.vehicle.params);
  EXPECT_NEAR(m.vehicle.mass, neutral_mass(1000, 0.125, 0.74), 1e-9);
  expect_vec(m.start.p_WB, {0, 0, -2});
  expect_rotation(m.start.q_WB, math::Quat::Identity());
  expect_vec(m.start.v_B, {0.1, 0, 0});
  expect_vec(m.start.w_B, Vec3::Zero());
  EXPECT_TRUE(m.obstacles.empty());
  EXPECT_DOUBLE_EQ(m.sim.duration, 60);
  EXPECT_DOUBLE_EQ(m.sim.dt, 0.001);
  EXPECT_DOUBLE_EQ(m.sim.record_interval, 0.01);

  using Kind = control::SchedulePiece::Kind;
  const auto& s = m.schedule.pieces;
  ASSERT_EQ(s.size(), 5U);
  const double starts[] = {0, 20, 30, 40, 41};
  for (size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(s[i].start, starts[i]);
  EXPECT_EQ(s[0].kind, Kind::kWrench);
  EXPECT_EQ(s[0].wrench, (math::Vec6() << 2.0, 0, 0, 0, 0, 0).finished());
  EXPECT_EQ(s[1].wrench, (math::Vec6() << 2.0, 0, 0, 0, 0, 0.15).finished());
  EXPECT_EQ(s[2].wrench, (math::Vec6() << 2.0, 0, -0.5, 0, 0, 0).finished());
  EXPECT_EQ(s[3].kind, Kind::kThrusters);
  EXPECT_EQ(s[3].forces, (Eigen::VectorXd(6) << -7, -7, -7, -7, 0, 0).finished());
  EXPECT_EQ(s[4].kind, Kind::kWrench);
  EXPECT_EQ(s[4].wrench, math::Vec6::Zero());
}

TEST(WorldFile, LoadsWallAhead) {
  const model::Model m = load_world(kWorlds / "wall_ahead.yaml");
  expect_snookie(m.vehicle.params);
  expect_vec(m.start.p_WB, {0, 0, -2});
  expect_vec(m.start.v_B, {0.1, 0, 0});
  ASSERT_EQ(m.obstacles.size(), 2U);
  EXPECT_EQ(m.obstacles[0].name, "wall");
  const Wall* w = std::get_if<Wall>(&m.obstacles[0].shape);
  ASSERT_NE(w, nullptr);
  expect_vec(w->point, {1.37, 0, 0});
  expect_vec(w->normal, {-1, 0, 0});
  EXPECT_EQ(m.obstacles[1].name, "pillar");
  const Cylinder* c = std::get_if<Cylinder>(&m.obstacles[1].shape);
  ASSERT_NE(c, nullptr);
  expect_vec(c->center, {0.5, 1.5, -2});
  expect_vec(c->axis, {0, 0, 1});
  EXPECT_DOUBLE_EQ(c->radius, 0.045);
  EXPECT_DOUBLE_EQ(c->length, 2);
  EXPECT_DOUBLE_EQ(m.sim.duration, 30);
  EXPECT_DOUBLE_EQ(m.sim.dt, 0.001);
  ASSERT_EQ(m.schedule.pieces.size(), 1U);
  EXPECT_EQ(m.schedule.pieces[0].wrench, (math::Vec6() << 1.0, 0, 0, 0, 0, 0).finished());
}

TEST(WorldFile, ReadsEveryObstacleTypeAndConvertsUnits) {
  const model::Model m = load(R"(
water: {density: 1025, kinematic_viscosity: 1.5e-6, temperature_c: 4, gravity: 9.8}
vehicle: {file: vehicles/snookie.yaml}
start:
  position: [1, 2, -3]
  heading_deg: 90
  pitch_deg: 10
  roll_deg: 5
  velocity: [0.2, 0, 0.05]
  angular_velocity_deg_s: [0, 45, 180]
obstacles:
  - {name: wall, type: wall, point: [5, 0, 0], normal: [-3, 4, 0]}
  - {name: crate, type: box, center: [0, 5, -2], size: [2, 1, 0.5], rotation_deg: [0, 0, 30]}
  - {name: pole, type: cylinder, center: [2, 2, -2], axis: [0, 2, 0], radius: 0.1, length: 3}
  - {name: ball, type: sphere, center: [-4, 0, -2], radius: 0.7}
simulation:
  duration: 2.5
  dt: 0.002
  stop_on_contact: true
  limits: {max_speed: 5, max_rate: 20, max_distance: 100}
output: {record_interval: 0}
schedule:
  - {t: 0, thrusters: [1, 2, 3, 4, 5, 6]}
  - {t: 1.5, sway: 0.5, yaw: -0.2}
)");
  EXPECT_DOUBLE_EQ(m.water.density, 1025);
  EXPECT_DOUBLE_EQ(m.water.kinematic_viscosity, 1.5e-6);
  EXPECT_NEAR(m.water.temperature, 277.15, 1e-12);  // 4 °C
  EXPECT_DOUBLE_EQ(m.water.gravity, 9.8);
  // The neutral-buoyancy mass follows the water's density.
  EXPECT_NEAR(m.vehicle.mass, neutral_mass(1025, 0.125, 0.74), 1e-9);

  expect_vec(m.start.p_WB, {1, 2, -3});
  expect_rotation(m.start.q_WB, rpy_deg(5, 10, 90));
  // Heading 90° points the nose along +y; a positive pitch turns it down.
  expect_vec(m.start.q_WB * Vec3::UnitX(), {0, std::cos(deg(10)), -std::sin(deg(10))});
  expect_vec(m.start.v_B, {0.2, 0, 0.05});
  expect_vec(m.start.w_B, {0, kPi / 4, kPi});

  ASSERT_EQ(m.obstacles.size(), 4U);
  const Wall& w = std::get<Wall>(m.obstacles[0].shape);
  expect_vec(w.point, {5, 0, 0});
  expect_vec(w.normal, {-0.6, 0.8, 0});  // normalised
  const Box& b = std::get<Box>(m.obstacles[1].shape);
  EXPECT_EQ(m.obstacles[1].name, "crate");
  expect_vec(b.center, {0, 5, -2});
  expect_vec(b.half_extents, {1, 0.5, 0.25});
  expect_vec(b.rotation * Vec3::UnitX(), {std::cos(deg(30)), std::sin(deg(30)), 0});
  expect_vec(b.rotation * Vec3::UnitZ(), Vec3::UnitZ());
  const Cylinder& c = std::get<Cylinder>(m.obstacles[2].shape);
  expect_vec(c.center, {2, 2, -2});
  expect_vec(c.axis, {0, 1, 0});  // normalised
  EXPECT_DOUBLE_EQ(c.radius, 0.1);
  EXPECT_DOUBLE_EQ(c.length, 3);
  const Sphere& s = std::get<Sphere>(m.obstacles[3].shape);
  EXPECT_EQ(m.obstacles[3].name, "ball");
  expect_vec(s.center, {-4, 0, -2});
  EXPECT_DOUBLE_EQ(s.radius, 0.7);

  EXPECT_DOUBLE_EQ(m.sim.duration, 2.5);
  EXPECT_DOUBLE_EQ(m.sim.dt, 0.002);
  EXPECT_TRUE(m.sim.stop_on_contact);
  EXPECT_DOUBLE_EQ(m.sim.limits.max_speed, 5);
  EXPECT_DOUBLE_EQ(m.sim.limits.max_rate, 20);
  EXPECT_DOUBLE_EQ(m.sim.limits.max_distance, 100);
  EXPECT_DOUBLE_EQ(m.sim.record_interval, 0);

  ASSERT_EQ(m.schedule.pieces.size(), 2U);
  EXPECT_EQ(m.schedule.pieces[0].kind, control::SchedulePiece::Kind::kThrusters);
  EXPECT_EQ(m.schedule.pieces[0].forces, (Eigen::VectorXd(6) << 1, 2, 3, 4, 5, 6).finished());
  EXPECT_EQ(m.schedule.pieces[1].kind, control::SchedulePiece::Kind::kWrench);
  EXPECT_DOUBLE_EQ(m.schedule.pieces[1].start, 1.5);
  EXPECT_EQ(m.schedule.pieces[1].wrench, (math::Vec6() << 0, 0.5, 0, 0, 0, -0.2).finished());
}

TEST(WorldFile, DefaultsWhenOptionalSectionsAreAbsent) {
  const model::Model m = load("vehicle: {file: vehicles/snookie.yaml}\n");
  const model::Water water;
  EXPECT_EQ(m.water.density, water.density);
  EXPECT_EQ(m.water.kinematic_viscosity, water.kinematic_viscosity);
  EXPECT_EQ(m.water.gravity, water.gravity);
  EXPECT_NEAR(m.water.temperature, 293.15, 1e-12);  // DESIGN.md: T∞ defaults to 20 °C
  expect_vec(m.start.p_WB, Vec3::Zero());
  expect_rotation(m.start.q_WB, math::Quat::Identity());
  expect_vec(m.start.v_B, Vec3::Zero());
  expect_vec(m.start.w_B, Vec3::Zero());
  EXPECT_TRUE(m.obstacles.empty());
  EXPECT_TRUE(m.schedule.pieces.empty());
  const model::SimParams sim;
  EXPECT_EQ(m.sim.dt, sim.dt);
  EXPECT_EQ(m.sim.duration, sim.duration);
  EXPECT_EQ(m.sim.record_interval, sim.record_interval);
  EXPECT_EQ(m.sim.stop_on_contact, sim.stop_on_contact);
  EXPECT_EQ(m.sim.limits.max_speed, sim.limits.max_speed);
  EXPECT_EQ(m.sim.limits.max_rate, sim.limits.max_rate);
  EXPECT_EQ(m.sim.limits.max_distance, sim.limits.max_distance);
  // Optional keys inside a present section keep their defaults too.
  const model::Model m2 = load(
      "vehicle: {file: vehicles/snookie.yaml}\nwater: {density: 1020}\n"
      "start: {position: [0, 0, -1]}\nsimulation: {duration: 3}\n");
  EXPECT_EQ(m2.water.density, 1020);
  EXPECT_EQ(m2.water.kinematic_viscosity, water.kinematic_viscosity);
  EXPECT_NEAR(m2.water.temperature, 293.15, 1e-12);
  expect_rotation(m2.start.q_WB, math::Quat::Identity());
  EXPECT_EQ(m2.sim.duration, 3);
  EXPECT_EQ(m2.sim.dt, sim.dt);
}

TEST(WorldFile, VehicleOverridesAndInlineDefinition) {
  const model::Model m = load(R"(
vehicle:
  file: vehicles/snookie.yaml
  overrides:
    mass_kg: 30
    geometry: {length: 0.8}
    drag: {c_side: 0.5}
)");
  EXPECT_DOUBLE_EQ(m.vehicle.params.length, 0.8);
  EXPECT_DOUBLE_EQ(m.vehicle.params.radius, 0.125);  // not overridden
  EXPECT_DOUBLE_EQ(m.vehicle.mass, 30);
  EXPECT_DOUBLE_EQ(m.vehicle.params.c_forward, 0.3);
  EXPECT_DOUBLE_EQ(m.vehicle.params.c_side, 0.5);
  EXPECT_EQ(m.vehicle.params.thrusters.size(), 6U);

  const model::Model d = load(R"(
vehicle:
  definition:
    name: tiny
    geometry: {radius: 0.05, length: 0.3}
    drag: {c_forward: 0.2, c_side: 0.4}
    thrusters:
      - {name: main, position: [-0.15, 0, 0], direction: [2, 0, 0], max_force: 3}
      - {name: lift, position: [0, 0, 0], direction: [0, 0, -0.5], max_force: 1}
)");
  EXPECT_TRUE(d.vehicle_file.empty());
  EXPECT_EQ(d.vehicle.params.name, "tiny");
  EXPECT_NEAR(d.vehicle.mass, neutral_mass(1000, 0.05, 0.3), 1e-12);
  ASSERT_EQ(d.vehicle.params.thrusters.size(), 2U);
  expect_vec(d.vehicle.params.thrusters[0].direction, Vec3::UnitX());  // normalised
  expect_vec(d.vehicle.params.thrusters[1].direction, -Vec3::UnitZ());
  EXPECT_DOUBLE_EQ(d.vehicle.params.thrusters[1].max_force, 1);
}

TEST(WorldFile, LoadsTheVehicleFileOnItsOwn) {
  expect_snookie(load_vehicle(kWorlds / "vehicles" / "snookie.yaml"));
}

// Errors name the key path through lists and the 1-based line and column of the bad value.
TEST(WorldFile, ErrorsNameKeyPathLineAndColumn) {
  {
    const std::string text =
        "vehicle: {file: vehicles/snookie.yaml}\n"
        "obstacles:\n"
        "  - {name: a, type: sphere, center: [0, 0, 5], radius: 1}\n"
        "  - name: b\n"
        "    type: cylinder\n"
        "    center: [0, 3, 0]\n"
        "    length: 2\n"
        "    radius: zero\n";
    const Error e = error_of(text);
    EXPECT_EQ(e.file(), "inline.yaml");
    EXPECT_EQ(e.key(), "obstacles[1].radius");
    EXPECT_EQ(std::pair(e.line(), e.column()), std::pair(8, 13));
    EXPECT_EQ(position_of(text, "zero"), std::pair(8, 13));
    EXPECT_EQ(std::string(e.what()),
              "inline.yaml:8:13: key 'obstacles[1].radius': expected a number, got 'zero'");
  }
  // Each case: the text, the key the error names, the token it points at, and a word of its
  // message ("" for any).
  struct Case {
    const char* what;
    std::string text, key, token, message;
  };
  const std::vector<Case> cases = {
      {"a flow-style list element: the position is that of the bad number",
       "vehicle: {file: vehicles/snookie.yaml}\n"
       "obstacles:\n"
       "  - {name: a, type: sphere, center: [0, 0, 5], radius: 1}\n"
       "  - {name: b, type: sphere, center: [0, 9, 5], radius: -2.5}\n",
       "obstacles[1].radius", "-2.5", "positive"},
      {"an unknown key is located at the key itself",
       "vehicle: {file: vehicles/snookie.yaml}\n"
       "obstacles:\n"
       "  - {name: a, type: sphere, center: [0, 0, 5], radius: 1}\n"
       "  - {name: b, type: sphere, center: [0, 9, 5], radius: 1, colour: red}\n",
       "obstacles[1].colour", "colour", ""},
      {"lists inside an inline vehicle definition",
       "vehicle:\n"
       "  definition:\n"
       "    name: tiny\n"
       "    geometry: {radius: 0.05, length: 0.3}\n"
       "    drag: {c_forward: 0.2, c_side: 0.4}\n"
       "    thrusters:\n"
       "      - {name: t0, position: [0, 0, 0], direction: [1, 0, 0], max_force: 3}\n"
       "      - {name: t1, position: [0, 0, 0], direction: [1, 0, 0], max_force: -7}\n",
       "vehicle.definition.thrusters[1].max_force", "-7", ""},
      {"the schedule",
       "vehicle: {file: vehicles/snookie.yaml}\n"
       "start: {position: [0, 0, -2]}\n"
       "schedule:\n"
       "  - {t: 0, surge: 1}\n"
       "  - {t: 1, surge: fast}\n",
       "schedule[1].surge", "fast", ""},
      {"a vector element that is not a number",
       "vehicle: {file: vehicles/snookie.yaml}\n"
       "start:\n"
       "  position: [0, 0, deep]\n",
       "start.position", "deep", ""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const Error e = error_of(c.text);
    EXPECT_EQ(e.key(), c.key);
    EXPECT_EQ(std::pair(e.line(), e.column()), position_of(c.text, c.token));
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
  }
}

TEST(WorldFile, ErrorsInAVehicleFileNameTheVehicleFile) {
  const fs::path vehicles = fs::path(SNOOKIE_TEST_DATA_DIR) / "vehicles";
  try {
    (void)load_world_string("vehicle: {file: zero_thruster_direction.yaml}\n", "world.yaml",
                            vehicles);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(fs::path(e.file()).filename(), "zero_thruster_direction.yaml") << e.what();
    EXPECT_EQ(e.key(), "thrusters[1].direction");
    EXPECT_GT(e.line(), 0);
  }
}

// A mesh obstacle: the cube written to a file in centimetres, loaded with a per-axis scale, a
// rotation and a position, is the box primitive of the same placement.
TEST(WorldFile, MeshObstacleIsPlacedAsTheBoxOfTheSamePlacement) {
  const fs::path dir = fs::temp_directory_path() / "snookie_world_mesh_test";
  fs::create_directories(dir);
  mesh::write_obj(mesh::box_mesh(math::Vec3::Constant(50)), dir / "cube_cm.obj");  // 1 m edges
  const model::Model m = load_world_string(
      "vehicle: {file: " + (fs::path(SNOOKIE_WORLDS_DIR) / "vehicles/snookie.yaml").string() +
          "}\n"
          "obstacles:\n"
          "  - {name: crate, type: mesh, file: cube_cm.obj, units: cm, scale: [0.4, 1, 2],\n"
          "     position: [3, 1, -2], rotation_deg: [10, -20, 30]}\n"
          "  - {name: twin, type: box, center: [3, 1, -2], size: [0.4, 1, 2], rotation_deg: [10, "
          "-20, 30]}\n",
      "world.yaml", dir);
  ASSERT_EQ(m.obstacles.size(), 2U);
  const auto* mesh = std::get_if<Mesh>(&m.obstacles[0].shape);
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(std::string(shape_type_name(m.obstacles[0].shape)), "mesh");
  EXPECT_EQ(mesh->file, (dir / "cube_cm.obj").string());
  EXPECT_TRUE(mesh->query->mesh().closed);
  const Shape& box = m.obstacles[1].shape;
  for (const math::Vec3& p :
       {math::Vec3(0, 0, -2), math::Vec3(3.1, 1.2, -2.3), math::Vec3(5, -1, 0)}) {
    const SurfacePoint a = nearest_surface(m.obstacles[0].shape, p), b = nearest_surface(box, p);
    EXPECT_NEAR(a.distance, b.distance, 1e-12) << p.transpose();
    EXPECT_NEAR((a.point - b.point).norm(), 0, 1e-12) << p.transpose();
    EXPECT_NEAR((a.normal - b.normal).norm(), 0, 1e-12) << p.transpose();
  }
  // The bounding sphere holds the box's corners (half diagonal 1.1489 m about the centre).
  const BoundingSphere bs = bounding_sphere(m.obstacles[0].shape);
  EXPECT_NEAR((bs.center - math::Vec3(3, 1, -2)).norm(), 0, 1e-12);
  EXPECT_NEAR(bs.radius, 0.5 * std::sqrt(0.16 + 1 + 4), 1e-12);
  fs::remove_all(dir);
}

// A binary STL in millimetres with a single-number scale: an icosphere of radius 250 mm,
// scaled by 2, is a 0.5 m sphere where the world puts it. Its signed distance and normal at
// points inside and outside are the sphere's within the tessellation (the faces lie inside
// the sphere by at most `gap`); with the units or the scale ignored they would be off by
// metres or by 0.25 m.
TEST(WorldFile, MeshInMillimetresWithOneScaleIsTheSphereItModels) {
  const fs::path dir = fs::temp_directory_path() / "snookie_world_mesh_mm_test";
  fs::create_directories(dir);
  const double r_mm = 250;
  const mesh::TriangleMesh ball = mesh::icosphere(r_mm, 4);
  mesh::write_stl(ball, dir / "ball_mm.stl", /*binary=*/true);
  // The placed mesh's departure from its sphere: the file's, in metres (1e-3) and scaled by 2.
  const mesh::SphereDeparture departure = mesh::sphere_departure(ball, r_mm);
  const double gap = 2e-3 * departure.gap, turn = departure.spread;  // [m], [rad]
  const model::Model m = load_world_string(
      "vehicle: {file: " + (fs::path(SNOOKIE_WORLDS_DIR) / "vehicles/snookie.yaml").string() +
          "}\n"
          "obstacles:\n"
          "  - {name: ball, type: mesh, file: ball_mm.stl, units: mm, scale: 2,\n"
          "     position: [1, -2, 4], rotation_deg: [15, 25, -40]}\n",
      "world.yaml", dir);
  ASSERT_EQ(m.obstacles.size(), 1U);
  const Vec3 centre(1, -2, 4);
  const double R = 0.5;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int inside = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p = centre + 0.9 * Vec3(u(rng), u(rng), u(rng));
    const double r = (p - centre).norm();
    if (r < 0.05) continue;  // near the centre the nearest face is anyone's
    const SurfacePoint s = nearest_surface(m.obstacles[0].shape, p);
    EXPECT_GE(s.distance, r - R - 1e-12) << p.transpose();
    EXPECT_LE(s.distance, r - R + gap + 1e-12) << p.transpose();
    // Outwards, from the surface towards a point outside and away from one inside: the
    // radial direction, turned by at most a face's angle (deep inside, the nearest face need
    // not be the one the radius crosses).
    if (r > 0.3) {
      EXPECT_GE(s.normal.dot((p - centre) / r), std::cos(turn) - 1e-9) << p.transpose();
    }
    if (s.distance < 0) ++inside;
  }
  EXPECT_GT(inside, 50);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace snookie::world
