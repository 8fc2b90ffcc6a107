// The hull's clearance from obstacles at the start pose, and the load error for a hull that
// starts inside or touching one.
#include "model/hull_clearance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>

#include "snookie/error.h"
#include "tests/support/mesh_writer.h"
#include "tests/support/shapes.h"
#include "world/world_file.h"

namespace snookie::model {
namespace {

namespace fs = std::filesystem;
using geometry::Sphere;
using geometry::Wall;
using math::Vec3;

// Snookie: a = 0.125 m, L = 0.74 m, so the axis segment runs ±0.245 m about the centre.
constexpr double kA = 0.125, kHalfSegment = 0.245;

model::Model snookie() {
  return world::load_world_string("vehicle: {file: vehicles/snookie.yaml}\n", "<test>",
                                  SNOOKIE_WORLDS_DIR);
}

TEST(StartClearance, WallAtAnAngleIsTheNearerEndCapsDistance) {
  const model::Model m = snookie();
  Wall w;
  w.point = Vec3(1, 0, 0);
  w.normal = Vec3(-1, 1, 0).normalized();
  // The hull along x at the origin: the front cap's centre (0.245, 0, 0) is nearest the plane.
  const double expected = w.normal.dot(Vec3(kHalfSegment, 0, 0) - w.point) - kA;
  EXPECT_NEAR(hull_clearance(m.vehicle, w, Vec3::Zero(), math::Quat::Identity()), expected, 1e-12);
}

TEST(StartClearance, SphereBesideTheHullIsMeasuredFromTheAxis) {
  const model::Model m = snookie();
  Sphere s;
  s.center = Vec3(0.1, 0.5, 0);
  s.radius = 0.2;
  // The nearest axis point is (0.1, 0, 0): clearance 0.5 - 0.2 - a.
  EXPECT_NEAR(hull_clearance(m.vehicle, s, Vec3::Zero(), math::Quat::Identity()), 0.5 - 0.2 - kA,
              1e-9);
  // Turned by 90° about z, the axis runs along y: the cap centre (0, 0.245, 0) is nearest.
  const double d = (Vec3(0, kHalfSegment, 0) - s.center).norm() - s.radius - kA;
  EXPECT_NEAR(hull_clearance(m.vehicle, s, Vec3::Zero(), math::quat_from_rpy(0, 0, M_PI / 2)), d,
              1e-9);
}

std::string load_error(const std::string& yaml, const fs::path& dir) {
  try {
    (void)world::load_world_string(yaml, "world.yaml", dir);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(StartClearance, HullStartingInsideOrTouchingAMeshIsAnError) {
  const fs::path dir = fs::temp_directory_path() / "snookie_start_clearance_test";
  fs::create_directories(dir);
  mesh::write_obj(mesh::box_mesh(Vec3::Constant(0.5)), dir / "crate.obj");
  const std::string vehicle =
      "vehicle: {file: " + (fs::path(SNOOKIE_WORLDS_DIR) / "vehicles/snookie.yaml").string() +
      "}\n";
  auto world = [&](double x) {
    // All the digits: the 1 µm below must survive the text.
    std::ostringstream at;
    at << std::setprecision(17) << x;
    return vehicle +
           "start: {position: [0, 0, 0]}\nobstacles:\n"
           "  - {name: far, type: sphere, center: [0, 30, 0], radius: 1}\n"
           "  - {name: crate, type: mesh, file: crate.obj, position: [" +
           at.str() + ", 0, 0]}\n";
  };
  // The nose tip is at x = 0.37, the crate's face 0.5 before its centre. Closer than 1 µm
  // counts as touching, as for contacts: 2 µm away is clear, 0.5 µm away is touching.
  EXPECT_EQ(load_error(world(0.37 + 0.5 + 1e-5), dir), "");
  EXPECT_EQ(load_error(world(0.37 + 0.5 + 2e-6), dir), "");
  const std::string touching = load_error(world(0.37 + 0.5 + 5e-7), dir);
  EXPECT_NE(touching.find("world.yaml:2:"), std::string::npos) << touching;
  EXPECT_NE(touching.find("key 'start.position': the vehicle starts inside or touching obstacle "
                          "'crate'"),
            std::string::npos)
      << touching;
  const std::string inside = load_error(world(0), dir);
  EXPECT_NE(inside.find("obstacle 'crate' (hull clearance -"), std::string::npos) << inside;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace snookie::model
