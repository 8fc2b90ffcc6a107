#include "hydro/hull_motion.h"

#include "hydro/kirchhoff.h"
#include "hydro/restoring.h"

namespace snookie::hydro {
namespace {

// The time derivative of the state, with q̇ as a 4-vector (w, x, y, z).
struct Rate {
  math::Vec3 p_dot;
  Eigen::Vector4d q_dot;
  math::Vec6 nu_dot;
};

Rate rate(const HullState& x, const math::Vec6& nu_dot) {
  const math::Vec3 v = x.nu.head<3>(), w = x.nu.tail<3>();
  const math::Quat qw = x.q_WB * math::Quat(0, w.x(), w.y(), w.z());
  return {x.q_WB * v, 0.5 * Eigen::Vector4d(qw.w(), qw.x(), qw.y(), qw.z()), nu_dot};
}

// x + h·k, the quaternion renormalised.
HullState advance(const HullState& x, const Rate& k, double h) {
  HullState y;
  y.p_WB = x.p_WB + h * k.p_dot;
  const Eigen::Vector4d q =
      Eigen::Vector4d(x.q_WB.w(), x.q_WB.x(), x.q_WB.y(), x.q_WB.z()) + h * k.q_dot;
  y.q_WB = math::Quat(q(0), q(1), q(2), q(3)).normalized();
  y.nu = x.nu + h * k.nu_dot;
  return y;
}

}  // namespace

HullWrench hull_wrench(const HullPlant& plant, const math::Quat& q_WB, const math::Vec6& nu) {
  const math::Vec3 v_centre = nu.head<3>() + nu.tail<3>().cross(plant.r_GB);
  const math::Vec6 drag = drag_wrench(v_centre, nu.tail<3>(), plant.density, plant.drag);
  HullWrench w;
  w.drag << drag.head<3>(), drag.tail<3>() + plant.r_GB.cross(drag.head<3>());  // about G
  w.restoring = restoring_wrench(q_WB, plant.weight, plant.buoyancy, plant.r_GB);
  return w;
}

math::Vec6 hull_acceleration(const HullPlant& plant, const math::Quat& q_WB, const math::Vec6& nu,
                             const math::Vec6& tau_thrust) {
  const HullWrench w = hull_wrench(plant, q_WB, nu);
  return body_acceleration(plant.mu, plant.mu_inv, nu, tau_thrust + w.drag + w.restoring);
}

HullState rk4_step(const HullPlant& plant, const HullState& x, const math::Vec6& tau_thrust,
                   const math::Vec6& nu_dot, double dt) {
  auto at = [&](const HullState& s) {
    return rate(s, hull_acceleration(plant, s.q_WB, s.nu, tau_thrust));
  };
  const Rate k1 = rate(x, nu_dot);
  const Rate k2 = at(advance(x, k1, 0.5 * dt));
  const Rate k3 = at(advance(x, k2, 0.5 * dt));
  const Rate k4 = at(advance(x, k3, dt));
  const Rate sum{k1.p_dot + 2 * k2.p_dot + 2 * k3.p_dot + k4.p_dot,
                 k1.q_dot + 2 * k2.q_dot + 2 * k3.q_dot + k4.q_dot,
                 k1.nu_dot + 2 * k2.nu_dot + 2 * k3.nu_dot + k4.nu_dot};
  return advance(x, sum, dt / 6);
}

}  // namespace snookie::hydro
