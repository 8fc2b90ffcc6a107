// Stage 1: the nose, and the obstacles within range of it as tangent planes.
#include "geometry/nearest_surface.h"
#include "sim/stages.h"

namespace snookie::sim {

void find_nearby_obstacles(const model::Model& m, Data& d) {
  const model::Vehicle& v = m.vehicle;
  d.p_WN = d.p_WB + d.q_WB * v.r_GN;
  d.v_WN = d.q_WB * (d.v_B + d.w_B.cross(v.r_GN));  // N moves with G plus Ω × r_GN
  d.nearby.clear();
  if (d.surface_hint.size() != m.obstacles.size()) d.surface_hint.assign(m.obstacles.size(), -1);
  const double reach = v.params.radius + m.sensors.obstacle_range;
  const bool cull = m.obstacle_bounds.size() == m.obstacles.size();  // set by model::finalize
  // The index's candidates (a superset of what the cull below keeps), in increasing order.
  model::obstacles_near(m, d.p_WN, reach + 1e-9, d.candidates);  // the slack: rounding
  for (const int k : d.candidates) {
    const auto i = static_cast<size_t>(k);
    if (cull) {  // skip what its bounding sphere puts out of reach
      const geometry::BoundingSphere& b = m.obstacle_bounds[i];
      if ((d.p_WN - b.center).squaredNorm() > (reach + b.radius) * (reach + b.radius)) continue;
    }
    const geometry::SurfacePoint s =
        geometry::nearest_surface(m.obstacles[i].shape, d.p_WN, d.surface_hint[i]);
    if (s.distance > reach) continue;
    // The obstacle becomes its tangent plane at the point nearest N (§IV, generalised).
    d.nearby.push_back({static_cast<int>(i), s.point, s.normal});
  }
}

}  // namespace snookie::sim
