// The hull's clearance from the obstacles, measured at the controller's ticks: an outcome metric
// (Outcome::min_clearance), not an input of the controller.
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/nearest_surface.h"
#include "sim/stages.h"

namespace snookie::sim {

// Hull clearance: the least signed distance from the capsule's axis to each obstacle's surface
// less the radius (geometry::nearest_surface_to_segment: exact while the axis is outside),
// lowered from `bound` [m] (the run's minimum so far); returns min(bound, clearance).
//
// Two lower bounds skip obstacles that cannot lower the minimum, so that the result is the same
// as querying every obstacle. An obstacle inside a bounding sphere (c, ρ) is nowhere nearer to
// a point p than |p - c| - ρ (for p inside the obstacle too: the signed distance is then
// -depth >= |p - c| - ρ). And the signed distance changes no faster than the point moves, so
// an obstacle is no nearer to the axis than at its last query less the farthest any axis point
// has moved since. One whose bound is farther than radius + bound is not queried. The slack
// keeps rounding in the bounds from skipping an obstacle at exactly the minimum.
double clearance_below(const model::Model& m, Data& d, double bound) {
  constexpr double kSlack = 1e-6;  // [m]
  const model::Vehicle& v = m.vehicle;
  const double half = 0.5 * v.params.length - v.params.radius;
  const math::Vec3 centre = d.p_WB + d.q_WB * v.r_GB, axis = d.q_WB * math::Vec3::UnitX();
  const bool cull = m.obstacle_bounds.size() == m.obstacles.size();  // set by model::finalize
  if (d.axis_distance.size() != m.obstacles.size()) d.axis_distance.assign(m.obstacles.size(), {});
  double best = bound;
  // The obstacles whose bounds come within the run's least clearance of the axis (all while
  // there is none yet: an infinite reach), in increasing order; the bounds below pick among them.
  model::obstacles_near(m, centre - half * axis, centre + half * axis,
                        best + v.params.radius + kSlack + 1e-9, d.candidates);
  for (const int k : d.candidates) {
    const auto i = static_cast<size_t>(k);
    Data::AxisDistance& last = d.axis_distance[i];
    const double moved = (centre - last.centre).norm() + half * (axis - last.axis).norm();
    if (last.distance - moved - v.params.radius > best + kSlack) continue;
    if (cull) {
      const geometry::BoundingSphere& b = m.obstacle_bounds[i];  // infinite for a wall
      const double s = std::clamp((b.center - centre).dot(axis), -half, half);
      const double lower = (centre + s * axis - b.center).norm() - b.radius - v.params.radius;
      if (lower > best + kSlack) continue;
    }
    const geometry::SegmentDistance a = geometry::nearest_surface_to_segment(
        m.obstacles[i].shape, centre - half * axis, centre + half * axis, last.hint);
    // Exact unless the axis is inside an obstacle (where a mesh's is sampled): then no bound.
    last.distance = a.distance > 0 ? a.distance : -std::numeric_limits<double>::infinity();
    last.centre = centre, last.axis = axis;
    best = std::min(best, a.distance - v.params.radius);
  }
  return best;
}

void measure_clearance(const model::Model& m, Data& d) {
  if (d.tick == 0 || m.obstacles.empty()) return;
  d.outcome.min_clearance = clearance_below(m, d, d.outcome.min_clearance);
}

}  // namespace snookie::sim
