// Static obstacles of a world, in world coordinates.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "math/rotation.h"

namespace snookie::world {

// An infinite plane through `point`; `normal` (unit) points into the water.
struct Wall {
  math::Vec3 point = math::Vec3::Zero();   // [m]
  math::Vec3 normal = math::Vec3::UnitX(); // [-]
};

struct Box {
  math::Vec3 center = math::Vec3::Zero();       // [m]
  math::Quat rotation = math::Quat::Identity(); // R_W,box
  math::Vec3 half_extents = math::Vec3::Ones(); // [m]
};

// A finite cylinder with flat caps around `axis` (unit) through `center`.
struct Cylinder {
  math::Vec3 center = math::Vec3::Zero();  // [m]
  math::Vec3 axis = math::Vec3::UnitZ();   // [-]
  double radius = 0.045;                   // [m]
  double length = 1;                       // [m]
};

struct Sphere {
  math::Vec3 center = math::Vec3::Zero();  // [m]
  double radius = 1;                       // [m]
};

using Shape = std::variant<Wall, Box, Cylinder, Sphere>;

struct Obstacle {
  std::string name;
  Shape shape;
};

// The obstacle type's name as world files spell it ("wall", "box", "cylinder", "sphere").
const char* shape_type_name(const Shape& shape);

}  // namespace snookie::world
