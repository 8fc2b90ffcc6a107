// Stage 5: the wrench on the hull (thrust, drag, restoring) and the accelerations it gives.
#include "hydro/kirchhoff.h"
#include "sim/stages.h"

namespace snookie::sim {

void compute_wrench(const model::Model& m, Data& d) {
  d.tau_thrust = m.vehicle.thruster_matrix * d.thrust;
  math::Vec6 nu;
  nu << d.v_B, d.w_B;
  const hydro::HullPlant plant = model::hull_plant(m);
  const hydro::HullWrench w = hydro::hull_wrench(plant, d.q_WB, nu);
  d.tau_drag = w.drag;
  d.tau_restoring = w.restoring;
  d.nu_dot = hydro::body_acceleration(plant.mu, plant.mu_inv, nu,
                                      d.tau_thrust + d.tau_drag + d.tau_restoring);
}

}  // namespace snookie::sim
