#include "flow/dipole.h"

namespace snookie::flow {

math::Vec3 dipole_velocity(const math::Vec3& r, const math::Vec3& V, double a) {
  const double r2 = r.squaredNorm();
  if (r2 == 0) return math::Vec3::Zero();
  const double r5 = r2 * r2 * std::sqrt(r2);
  return (a * a * a / (2 * r5)) * (3 * V.dot(r) * r - r2 * V);
}

}  // namespace snookie::flow
