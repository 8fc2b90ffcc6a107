// The hull's clearance from an obstacle, and whether it starts clear of all of them: a vehicle
// placed inside or touching one is bad input, not a collision at t = 0.
#pragma once

#include <optional>
#include <string>

#include "geometry/obstacles.h"
#include "math/rotation.h"
#include "model/model.h"
#include "model/vehicle.h"

namespace snookie::model {

// Distance from the hull (a capsule: the segment of its axis swept by the radius a) at pose
// (p_WB, q_WB) to the obstacle's surface [m]: negative when they overlap. The axis's least
// signed distance (geometry::nearest_surface_to_segment) less a: exact while the axis is outside
// the obstacle, within 0.5 mm when it is inside a mesh.
double hull_clearance(const Vehicle& vehicle, const geometry::Shape& shape, const math::Vec3& p_WB,
                      const math::Quat& q_WB);

// The first obstacle that the hull at the model's start pose is inside or touching, with its
// clearance [m]; touching allows 1 µm, as the contacts do (src/physics/bullet_world.cc). Both the
// world-file loader and a world built in code are checked with it.
struct StartOverlap {
  const geometry::Obstacle* obstacle = nullptr;
  double clearance = 0;  // [m]
};
std::optional<StartOverlap> start_overlap(const Model& model);
// "the vehicle starts inside or touching obstacle 'NAME' (hull clearance C m); expected ...".
std::string start_overlap_message(const StartOverlap& overlap);

}  // namespace snookie::model
