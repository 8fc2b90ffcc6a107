// Nearest surface point, outward normal and signed distance of an obstacle from a query point:
// what the flow model needs to replace an obstacle by its tangent plane. Analytic for the
// primitives; triangle meshes through their bounding-volume tree (mesh::MeshQuery): signed for a
// closed mesh, unsigned with the normal facing the point for an open one.
#pragma once

#include "geometry/obstacles.h"
#include "math/rotation.h"

namespace snookie::geometry {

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

// The least signed distance from the segment p0 + s (p1 - p0), s in [0, 1], to the obstacle's
// surface [m] (negative where the segment is inside it), and an s where it is reached: the
// hull's clearance is this for its axis, less its radius. Exact (to rounding) for a wall, a
// sphere, a box the segment stays outside of, and a mesh the segment stays outside of (the
// mesh's tree walked for the segment); the signed distance of a cylinder, and of a box, is
// convex along the segment and is minimised by golden-section search to 1e-7 m along it. A
// segment inside a closed mesh, or crossing its surface, is sampled every millimetre and the
// best sample refined (within 0.5 mm then). `hint` as for nearest_surface.
struct SegmentDistance {
  double distance = 0;  // [m]
  double s = 0;         // [-]
};
SegmentDistance nearest_surface_to_segment(const Shape& shape, const math::Vec3& p0,
                                           const math::Vec3& p1, int& hint);

// A sphere that holds the obstacle, for cheap culling; radius is infinite for a wall.
struct BoundingSphere {
  math::Vec3 center = math::Vec3::Zero();  // [m]
  double radius = 0;                       // [m]
};
BoundingSphere bounding_sphere(const Shape& shape);

}  // namespace snookie::geometry
