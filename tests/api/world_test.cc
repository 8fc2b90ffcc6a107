// snookie::World: the built-in vehicle, obstacles built in code, and their checks.
#include "snookie/world.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "snookie/error.h"
#include "snookie/simulation.h"

namespace snookie {
namespace {

constexpr double kPi = std::numbers::pi;

std::string world_file(const std::string& name) {
  return std::string(SNOOKIE_WORLDS_DIR) + "/" + name + ".yaml";
}

// §II and §V-A: a = 12.5 cm, L = 74 cm, six thrusters of 7 N, eight sensors, and the neutral
// buoyancy mass m = ρπ[4a³/3 + a²(L - 2a)] in water of 1000 kg/m³.
TEST(World, BuiltInVehicleIsThePapersSnookie) {
  const VehicleInfo v = World().vehicle();
  EXPECT_EQ(v.name, "snookie");
  EXPECT_EQ(v.radius, 0.125);
  EXPECT_EQ(v.length, 0.74);
  const double a = 0.125, L = 0.74;
  EXPECT_NEAR(v.mass, 1000 * kPi * (4 * a * a * a / 3 + a * a * (L - 2 * a)), 1e-9);
  ASSERT_EQ(v.thrusters.size(), 6u);
  for (double f : v.max_thrust) EXPECT_EQ(f, 7.0);
  EXPECT_EQ(v.sensors.size(), 8u);
  // The nose sphere's centre is one radius behind the tip, L/2 ahead of the hull centre.
  EXPECT_NEAR(v.nose_center[0], L / 2 - a, 1e-12);
  EXPECT_TRUE(World().obstacles().empty());
  EXPECT_FALSE(World().mission().autopilot);
}

TEST(World, ObstaclesBuiltInCodeReadBack) {
  World w;
  w.add_wall("w", {2, 0, 0}, {-2, 0, 0})
      .add_box("b", {3, 1, -2}, {1, 0.5, 2}, {0, 0, 0.5})
      .add_cylinder("c", {2, 2, -2}, {0, 0, 3}, 0.045, 2)
      .add_sphere("s", {4, 0, -2}, 0.3);
  const std::vector<Obstacle> o = w.obstacles();
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(o[0].name, "w");
  EXPECT_EQ(std::get<Wall>(o[0].shape).normal, (Vec3{-1, 0, 0}));  // normalised
  const Box& b = std::get<Box>(o[1].shape);
  EXPECT_NEAR(b.size[1], 0.5, 1e-15);
  EXPECT_NEAR(b.rotation[2], 0.5, 1e-12);
  EXPECT_EQ(std::get<Cylinder>(o[2].shape).axis, (Vec3{0, 0, 1}));
  EXPECT_EQ(std::get<Sphere>(o[3].shape).radius, 0.3);
}

TEST(World, DegenerateOrDuplicateObstaclesAreErrors) {
  World w;
  w.add_sphere("s", {0, 0, 0}, 1);
  auto key_of = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      return e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(key_of([&] { w.add_sphere("s", {1, 0, 0}, 1); }), "obstacles[1].name");
  EXPECT_EQ(key_of([&] { w.add_sphere("t", {1, 0, 0}, -1); }), "obstacles[1].radius");
  EXPECT_EQ(key_of([&] { w.add_wall("u", {0, 0, 0}, {0, 0, 0}); }), "obstacles[1].normal");
  EXPECT_EQ(key_of([&] { w.add_box("v", {0, 0, 0}, {1, 0, 1}); }), "obstacles[1].size");
  EXPECT_EQ(key_of([&] {
              w.add_cylinder("x", {0, NAN, 0}, {0, 0, 1}, 1, 1);
            }),
            "obstacles[1].center");
  EXPECT_EQ(w.obstacles().size(), 1u);  // nothing was added by a failed call
}

TEST(World, YamlObstacleEntriesGoThroughTheLoader) {
  World w;
  w.add_yaml("{name: ball, type: sphere, center: [1, 2, 3], radius: 0.5}");
  ASSERT_EQ(w.obstacles().size(), 1u);
  EXPECT_EQ(std::get<Sphere>(w.obstacles()[0].shape).center, (Vec3{1, 2, 3}));
  try {
    w.add_yaml("{name: b2, type: sphere, center: [1, 2, 3], radius: -1}");
    FAIL() << "added";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "obstacles[0].radius");
    EXPECT_NE(std::string(e.what()).find("positive"), std::string::npos) << e.what();
  }
}

// A unit cube as an OBJ file: 8 vertices, 12 outward-facing triangles.
std::filesystem::path write_cube_obj() {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("snookie-api-cube-" + std::to_string(::getpid()) + ".obj");
  std::ofstream(file) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                         "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                         "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  return file;
}

// A mesh goes through the world-file loader, and reads back as given.
TEST(World, MeshesAreLoadedFromTheirFile) {
  const std::filesystem::path cube = write_cube_obj();
  World w;
  w.add_mesh("crate", Mesh{cube.string(), {2, 0, -2}, {0, 0, 0.25}, {0.5, 0.5, 2}, "m"});
  std::filesystem::remove(cube);
  ASSERT_EQ(w.obstacles().size(), 1u);
  const std::vector<Obstacle> obstacles = w.obstacles();  // a copy: keep it alive
  const Mesh& m = std::get<Mesh>(obstacles[0].shape);
  EXPECT_EQ(m.file, cube.string());
  EXPECT_EQ(m.position, (Vec3{2, 0, -2}));
  EXPECT_EQ(m.scale, (Vec3{0.5, 0.5, 2}));
  EXPECT_NEAR(m.rotation[2], 0.25, 1e-12);
  try {
    w.add_mesh("missing", Mesh{"/nonexistent/rock.obj"});
    FAIL() << "added";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "obstacles[0].file");
    EXPECT_NE(std::string(e.what()).find("rock.obj"), std::string::npos) << e.what();
  }
}

// The Fig. 9 world built in code (the built-in vehicle, the wall, the start and the mission as
// options) runs exactly as the world file does.
TEST(World, Fig9BuiltInCodeRunsAsTheWorldFile) {
  const World file = World::load(world_file("fig9_wall45"));
  World code;
  code.set_start(Start{{0, 0, -2}, 0, 0, 0, {0.1, 0, 0}, {}});
  code.add_wall("wall", {1.0, 0, 0}, {-0.7071067811865476, 0.7071067811865476, 0});
  SimulationOptions o;
  o.duration = 15;
  o.dt = 0.001;
  o.mission.set_points = SetPoints{0.1, 2.0, 0, 0};
  o.mission.avoidance = true;
  Simulation a(file), b(code, o);
  const Outcome& oa = a.run();
  const Outcome& ob = b.run();
  EXPECT_EQ(oa.result, Result::kOk);
  EXPECT_EQ(ob.result, oa.result);
  ASSERT_EQ(ob.events.size(), oa.events.size());
  ASSERT_GE(oa.events.size(), 1u);
  EXPECT_EQ(ob.events[0].time, oa.events[0].time);
  EXPECT_EQ(b.state().position, a.state().position);
  EXPECT_EQ(b.sensor_voltages(), a.sensor_voltages());
}

}  // namespace
}  // namespace snookie

namespace snookie {
namespace {

// §V-B: Lamb's k-factors of the prolate spheroid b = L/2, a, computed here from their closed
// forms; the added mass in surge and sway is k ρ (4/3)π a² b, and μ = M_RB + M_A.
TEST(World, VehicleInfoCarriesTheMassPropertiesOfLamb) {
  const VehicleInfo v = World().vehicle();
  const double a = 0.125, b = 0.74 / 2, rho = 1000;
  const double e = std::sqrt(1 - a * a / (b * b));
  const double ln = std::log((1 + e) / (1 - e));
  const double alpha0 = 2 * (1 - e * e) / (e * e * e) * (ln / 2 - e);
  const double beta0 = 1 / (e * e) - (1 - e * e) / (2 * e * e * e) * ln;
  EXPECT_NEAR(v.lamb.eccentricity, e, 1e-15);
  EXPECT_NEAR(v.lamb.k1, alpha0 / (2 - alpha0), 1e-12);
  EXPECT_NEAR(v.lamb.k2, beta0 / (2 - beta0), 1e-12);
  const double displaced = rho * 4.0 / 3.0 * kPi * a * a * b;
  EXPECT_NEAR(v.added_mass[0][0], v.lamb.k1 * displaced, 1e-9);
  EXPECT_NEAR(v.added_mass[1][1], v.lamb.k2 * displaced, 1e-9);
  EXPECT_NEAR(v.volume * rho, v.mass, 1e-9);  // neutral buoyancy
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(v.virtual_mass[i][j], v.virtual_mass[j][i], 1e-12) << i << j;
      const double rigid = v.virtual_mass[i][j] - v.added_mass[i][j];
      if (i < 3 && j < 3) {
        EXPECT_NEAR(rigid, i == j ? v.mass : 0.0, 1e-9) << i << j;
      }
      if (i >= 3 && j >= 3) {
        EXPECT_NEAR(rigid, v.inertia[i - 3][j - 3], 1e-12) << i << j;
      }
    }
  }
  // Each thruster's wrench at 1 N: a unit force.
  ASSERT_EQ(v.thruster_wrench.size(), 6u);
  for (const Wrench& w : v.thruster_wrench) {
    EXPECT_NEAR(std::hypot(w[0], w[1], w[2]), 1.0, 1e-12);
  }
  EXPECT_GT(v.c_forward, 0);
  EXPECT_NEAR(v.area_forward, kPi * a * a, 1e-12);
  EXPECT_NEAR(v.area_side, kPi * a * a + 2 * a * (2 * b - 2 * a), 1e-12);
}

TEST(World, OverridesSetWorldFileValues) {
  const World w = World::load(world_file("fig9_wall45"),
                              {{"mission.speed", "0.2"}, {"obstacles[0].point", "[2, 0, 0]"}});
  EXPECT_DOUBLE_EQ(w.mission().set_points.speed, 0.2);
  EXPECT_EQ(std::get<Wall>(w.obstacles().at(0).shape).point, (Vec3{2, 0, 0}));
  // The resolved world loads back to the same values.
  const World again = World::parse(w.resolved_yaml(), "resolved.yaml", SNOOKIE_WORLDS_DIR);
  EXPECT_DOUBLE_EQ(again.mission().set_points.speed, 0.2);
  try {
    World::load(world_file("fig9_wall45"), {{"mission.speed", "fast"}});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "<override mission.speed=fast>");
    EXPECT_EQ(e.key(), "mission.speed");
    EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace snookie
