#include "hydro/drag.h"

#include <cmath>

namespace snookie::hydro {

math::Vec3 drag_force(const math::Vec3& v_B, double density, const DragParams& p) {
  const double q_f = 0.5 * density * p.c_forward * p.area_forward;
  const double q_s = 0.5 * density * p.c_side * p.area_side;
  const double v_side = std::sqrt(v_B.y() * v_B.y() + v_B.z() * v_B.z());
  return {-q_f * std::abs(v_B.x()) * v_B.x(), -q_s * v_B.y() * v_side, -q_s * v_B.z() * v_side};
}

}  // namespace snookie::hydro
