#include "flow/dipole.h"

namespace snookie::flow {

math::Vec3 dipole_velocity(const math::Vec3& r, const math::Vec3& V, double a) {
  const double r2 = r.squaredNorm();
  if (r2 == 0) return math::Vec3::Zero();
  const double r5 = r2 * r2 * std::sqrt(r2);
  return (a * a * a / (2 * r5)) * (3 * V.dot(r) * r - r2 * V);
}

void add_dipole_velocities(const PointBatch& r, const math::Vec3& center, const math::Vec3& V,
                           double a, PointBatch& v) {
  using Column = Eigen::Array<double, kBatch, 1>;
  const Column x = r.col(0).array() - center.x();
  const Column y = r.col(1).array() - center.y();
  const Column z = r.col(2).array() - center.z();
  const Column r2 = (x * x + y * y) + z * z;
  const Column r5 = r2 * r2 * r2.sqrt();
  // a³/(2|r|⁵), and zero at r = 0 as in dipole_velocity.
  const Column k = (r2 == 0).select(Column::Zero(), (a * a * a) / (2 * r5));
  const Column s = 3 * ((V.x() * x + V.y() * y) + V.z() * z);  // 3 (V·r)
  v.col(0).array() += k * (s * x - r2 * V.x());
  v.col(1).array() += k * (s * y - r2 * V.y());
  v.col(2).array() += k * (s * z - r2 * V.z());
}

}  // namespace snookie::flow
