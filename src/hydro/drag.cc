#include "hydro/drag.h"

#include <cmath>

namespace snookie::hydro {

math::Vec3 drag_force(const math::Vec3& v_B, double density, const DragParams& p) {
  const double q_f = 0.5 * density * p.c_forward * p.area_forward;
  const double q_s = 0.5 * density * p.c_side * p.area_side;
  const double v_side = std::sqrt(v_B.y() * v_B.y() + v_B.z() * v_B.z());
  const math::Vec3 form(-q_f * std::abs(v_B.x()) * v_B.x(), -q_s * v_B.y() * v_side,
                        -q_s * v_B.z() * v_side);
  if (p.skin_friction == 0) return form;
  return form - p.skin_friction * std::sqrt(v_B.norm()) * v_B;
}

}  // namespace snookie::hydro
