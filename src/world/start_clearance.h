// Whether the hull starts clear of the obstacles: a vehicle placed inside or touching one is
// bad input, not a collision at t = 0.
#pragma once

#include "math/rotation.h"
#include "model/vehicle.h"
#include "world/obstacles.h"

namespace snookie::world {

// Distance from the hull (a capsule: the segment of its axis swept by the radius a) at pose
// (p_WB, q_WB) to the obstacle's surface [m]: negative when they overlap. The axis's least
// signed distance (nearest_surface_to_segment) less a: exact while the axis is outside the
// obstacle, within 0.5 mm when it is inside a mesh.
double hull_clearance(const model::Vehicle& vehicle, const Shape& shape, const math::Vec3& p_WB,
                      const math::Quat& q_WB);

}  // namespace snookie::world
