// One checker for every obstacle shape: each rule, and the same words for a bad shape from a
// world file and from code.
#include "geometry/shape_check.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "snookie/error.h"
#include "snookie/world.h"

namespace snookie::geometry {
namespace {

using math::Vec3;

std::string field_of(const Shape& s) {
  const auto p = check_shape(s);
  return p ? p->field + ": " + p->expected : "ok";
}

TEST(ShapeCheck, EachRuleNamesItsField) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field_of(Wall{Vec3::Zero(), Vec3::UnitX()}), "ok");
  EXPECT_EQ(field_of(Wall{Vec3::Zero(), Vec3::Zero()}), "normal: expected a non-zero vector");
  EXPECT_EQ(field_of(Wall{Vec3(kNan, 0, 0), Vec3::UnitX()}),
            "point: expected three finite numbers");
  Box b;
  EXPECT_EQ(field_of(b), "ok");
  b.half_extents = Vec3(1, 0, 1);
  EXPECT_EQ(field_of(b), "size: expected three positive edge lengths [m]");
  EXPECT_EQ(field_of(Cylinder{Vec3::Zero(), Vec3::Zero(), 0.1, 1}),
            "axis: expected a non-zero vector");
  EXPECT_EQ(field_of(Cylinder{Vec3::Zero(), Vec3::UnitZ(), -0.5, 1}),
            "radius: expected a positive number, got -0.5");
  EXPECT_EQ(field_of(Cylinder{Vec3::Zero(), Vec3::UnitZ(), 0.1, 0}),
            "length: expected a positive number, got 0");
  EXPECT_EQ(field_of(Sphere{Vec3::Zero(), kNan}), "radius: expected a finite number, got nan");
}

TEST(ShapeCheck, NormalizedMakesDirectionsUnit) {
  const Shape w = normalized(Wall{Vec3::Zero(), Vec3(0, 3, 4)});
  EXPECT_DOUBLE_EQ(std::get<Wall>(w).normal.norm(), 1.0);
  const Shape c = normalized(Cylinder{Vec3::Zero(), Vec3(0, 0, 2), 0.1, 1});
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(c).axis.z(), 1.0);
}

// A cylinder of negative radius, once in a world file and once added in code: the same message
// after the location.
TEST(ShapeCheck, AWorldFileAndCodeRefuseABadShapeInTheSameWords) {
  std::string from_file, from_code;
  try {
    (void)snookie::World::parse(
        "vehicle: {file: vehicles/snookie.yaml}\n"
        "obstacles:\n  - {name: post, type: cylinder, center: [1, 0, 0], radius: -0.5, length: "
        "1}\n",
        "w.yaml", SNOOKIE_WORLDS_DIR);
  } catch (const snookie::Error& e) {
    from_file = e.message();
  }
  try {
    snookie::World w;
    w.add("post", snookie::Cylinder{{1, 0, 0}, {0, 0, 1}, -0.5, 1});
  } catch (const snookie::Error& e) {
    from_code = e.message();
  }
  EXPECT_EQ(from_file, "expected a positive number, got -0.5");
  EXPECT_EQ(from_code, from_file);
}

}  // namespace
}  // namespace snookie::geometry
