#include "model/hull_clearance.h"

#include <fmt/format.h>

#include "geometry/nearest_surface.h"

namespace snookie::model {

double hull_clearance(const Vehicle& vehicle, const geometry::Shape& shape, const math::Vec3& p_WB,
                      const math::Quat& q_WB) {
  const double a = vehicle.params.radius;
  const double half = 0.5 * (vehicle.params.length - 2 * a);
  const math::Vec3 centre = p_WB + q_WB * vehicle.r_GB;
  const math::Vec3 axis = q_WB * math::Vec3::UnitX();
  int hint = -1;
  return geometry::nearest_surface_to_segment(shape, centre - half * axis, centre + half * axis,
                                              hint)
             .distance -
         a;
}

std::optional<StartOverlap> start_overlap(const Model& model) {
  constexpr double kTouching = 1e-6;  // [m]
  for (const geometry::Obstacle& o : model.obstacles) {
    const double c = hull_clearance(model.vehicle, o.shape, model.start.p_WB, model.start.q_WB);
    if (c <= kTouching) return StartOverlap{&o, c};
  }
  return std::nullopt;
}

std::string start_overlap_message(const StartOverlap& overlap) {
  return fmt::format(
      "the vehicle starts inside or touching obstacle '{}' (hull clearance {:.4g} m); expected "
      "the hull clear of every obstacle",
      overlap.obstacle->name, overlap.clearance);
}

}  // namespace snookie::model
