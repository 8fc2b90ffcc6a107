// Whether the hull starts clear of the obstacles: a vehicle placed inside or touching one is
// bad input, not a collision at t = 0.
#pragma once

#include "math/rotation.h"
#include "model/vehicle.h"
#include "world/obstacles.h"

namespace snookie::world {

// Distance from the hull (a capsule: the segment of its axis swept by the radius a) at pose
// (p_WB, q_WB) to the obstacle's surface [m]: negative when they overlap. The axis is sampled
// every millimetre and the best sample refined, which is exact for walls and convex obstacles
// and within 0.5 mm for any other (the distance changes at most as fast as the point moves).
double hull_clearance(const model::Vehicle& vehicle, const Shape& shape, const math::Vec3& p_WB,
                      const math::Quat& q_WB);

}  // namespace snookie::world
