#include "world/start_clearance.h"

#include <algorithm>
#include <cmath>

#include "world/nearest_surface.h"

namespace snookie::world {

double hull_clearance(const model::Vehicle& vehicle, const Shape& shape, const math::Vec3& p_WB,
                      const math::Quat& q_WB) {
  const double a = vehicle.params.radius;
  const double half = 0.5 * (vehicle.params.length - 2 * a);
  const math::Vec3 centre = p_WB + q_WB * vehicle.r_GB;
  const math::Vec3 axis = q_WB * math::Vec3::UnitX();
  int hint = -1;  // the samples are neighbours: each warm-starts the next
  auto distance = [&](double s) { return nearest_surface(shape, centre + s * axis, hint).distance; };
  constexpr double kSpacing = 1e-3;  // [m]
  const int n = std::max(1, static_cast<int>(std::ceil(2 * half / kSpacing)));
  const double h = 2 * half / n;
  double best = distance(-half), best_s = -half;
  for (int i = 1; i <= n; ++i) {
    const double s = -half + i * h, d = distance(s);
    if (d < best) best = d, best_s = s;
  }
  // Golden-section search around the best sample finds a minimum between samples.
  double lo = std::max(-half, best_s - h), hi = std::min(half, best_s + h);
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 40 && hi - lo > 1e-9; ++it) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (distance(x1) < distance(x2)) {
      hi = x2;
    } else {
      lo = x1;
    }
  }
  best = std::min(best, distance(0.5 * (lo + hi)));
  return best - a;
}

}  // namespace snookie::world
