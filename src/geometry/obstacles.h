// Static obstacles of a world, in world coordinates.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "math/rotation.h"

namespace snookie::mesh {
class MeshQuery;
}

namespace snookie::geometry {

// An infinite plane through `point`; `normal` (unit) points into the water.
struct Wall {
  math::Vec3 point = math::Vec3::Zero();    // [m]
  math::Vec3 normal = math::Vec3::UnitX();  // [-]
};

struct Box {
  math::Vec3 center = math::Vec3::Zero();        // [m]
  math::Quat rotation = math::Quat::Identity();  // R_W,box
  math::Vec3 half_extents = math::Vec3::Ones();  // [m]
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

// A triangle mesh from a file, placed in the world: p_W = position + R · (scale ∘ (unit · p)),
// R = Rz(yaw)·Ry(pitch)·Rx(roll) as for the box. The query holds the placed mesh (world
// coordinates) and its bounding-volume tree; it is shared, never changed after loading.
struct Mesh {
  std::shared_ptr<const mesh::MeshQuery> query;
  std::string file;                              // the mesh file, absolute
  std::string units = "m";                       // m, cm or mm
  math::Vec3 scale = math::Vec3::Ones();         // per axis [-]
  math::Quat rotation = math::Quat::Identity();  // R_W,mesh
  math::Vec3 position = math::Vec3::Zero();      // [m]
};

using Shape = std::variant<Wall, Box, Cylinder, Sphere, Mesh>;

struct Obstacle {
  std::string name;
  Shape shape;
};

// The obstacle type's name as world files spell it ("wall", "box", "cylinder", "sphere", "mesh").
const char* shape_type_name(const Shape& shape);

}  // namespace snookie::geometry
