#include "hydro/kirchhoff.h"

namespace snookie::hydro {

math::Vec6 kirchhoff_bias(const math::Mat6& mu, const math::Vec6& nu) {
  const math::Vec6 p = mu * nu;
  const math::Vec3 v = nu.head<3>(), w = nu.tail<3>();
  const math::Vec3 p1 = p.head<3>(), p2 = p.tail<3>();
  math::Vec6 c;
  c.head<3>() = w.cross(p1);
  c.tail<3>() = w.cross(p2) + v.cross(p1);  // v × p1 holds the Munk moment
  return c;
}

math::Vec6 body_acceleration(const math::Mat6& mu, const math::Mat6& mu_inv, const math::Vec6& nu,
                             const math::Vec6& tau) {
  return mu_inv * (tau - kirchhoff_bias(mu, nu));
}

double kinetic_energy(const math::Mat6& mu, const math::Vec6& nu) { return 0.5 * nu.dot(mu * nu); }

}  // namespace snookie::hydro
