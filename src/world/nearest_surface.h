// Nearest surface point, outward normal and signed distance of an obstacle from a query point:
// what the flow model needs to replace an obstacle by its tangent plane. Analytic for the
// primitives; triangle meshes through their bounding-volume tree (mesh::MeshQuery): signed for a
// closed mesh, unsigned with the normal facing the point for an open one.
#pragma once

#include "math/rotation.h"
#include "world/obstacles.h"

namespace snookie::world {

struct SurfacePoint {
  math::Vec3 point = math::Vec3::Zero();    // nearest point on the surface [m]
  math::Vec3 normal = math::Vec3::UnitX();  // outward unit normal there [-]
  double distance = 0;                      // signed: negative inside the obstacle [m]
};

SurfacePoint nearest_surface(const Shape& shape, const math::Vec3& p);
// The same answer, with a warm start for a mesh: `hint` is a triangle believed near p (the
// previous answer's, for a point that moves; -1 for none) and becomes this answer's. A query
// that starts from the nearest triangle's bound opens a fraction of the tree. The other shapes
// leave it alone.
SurfacePoint nearest_surface(const Shape& shape, const math::Vec3& p, int& hint);

// A sphere that holds the obstacle, for cheap culling; radius is infinite for a wall.
struct BoundingSphere {
  math::Vec3 center = math::Vec3::Zero();  // [m]
  double radius = 0;                       // [m]
};
BoundingSphere bounding_sphere(const Shape& shape);

}  // namespace snookie::world
