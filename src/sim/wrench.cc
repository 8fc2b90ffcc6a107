// Stage 5: the wrench on the hull (thrust, drag, restoring) and the accelerations it gives.
#include "hydro/drag.h"
#include "hydro/kirchhoff.h"
#include "hydro/restoring.h"
#include "sim/stages.h"

namespace snookie::sim {

void compute_wrench(const model::Model& m, Data& d) {
  const model::Vehicle& v = m.vehicle;
  const double rho = m.water.density, g = m.water.gravity;
  d.tau_thrust = v.thruster_matrix * d.thrust;
  // Drag acts at the hull centre, with that point's velocity.
  const math::Vec3 v_centre = d.v_B + d.w_B.cross(v.r_GB);
  const math::Vec3 f_drag = hydro::drag_force(v_centre, rho, v.drag);
  d.tau_drag << f_drag, v.r_GB.cross(f_drag);
  d.tau_restoring = hydro::restoring_wrench(d.q_WB, v.mass * g, rho * g * v.volume, v.r_GB);
  math::Vec6 nu;
  nu << d.v_B, d.w_B;
  d.nu_dot =
      hydro::body_acceleration(v.mu, v.mu_inv, nu, d.tau_thrust + d.tau_drag + d.tau_restoring);
}

}  // namespace snookie::sim
