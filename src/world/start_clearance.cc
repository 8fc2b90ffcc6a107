#include "world/start_clearance.h"

#include "world/nearest_surface.h"

namespace snookie::world {

double hull_clearance(const model::Vehicle& vehicle, const Shape& shape, const math::Vec3& p_WB,
                      const math::Quat& q_WB) {
  const double a = vehicle.params.radius;
  const double half = 0.5 * (vehicle.params.length - 2 * a);
  const math::Vec3 centre = p_WB + q_WB * vehicle.r_GB;
  const math::Vec3 axis = q_WB * math::Vec3::UnitX();
  int hint = -1;
  return nearest_surface_to_segment(shape, centre - half * axis, centre + half * axis, hint)
             .distance -
         a;
}

}  // namespace snookie::world
