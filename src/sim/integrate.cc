#include <algorithm>

#include "math/arrays.h"
#include "physics/bullet_world.h"
#include "sim/stages.h"

namespace snookie::sim {

void integrate(const model::Model& m, Data& d) {
  // Body-frame derivatives to world-frame accelerations: v_W = R v_B gives
  // a_W = R (V̇ + Ω × V); ω_W = R Ω gives α_W = R Ω̇.
  const math::Vec3 a_W = d.q_WB * (d.nu_dot.head<3>() + d.w_B.cross(d.v_B));
  const math::Vec3 alpha_W = d.q_WB * d.nu_dot.tail<3>();
  const math::Vec3 p_before = d.p_WB;
  const double t_before = d.t;
  // Data holds the state: hand it to Bullet, so that a pose or velocity set between steps counts.
  physics::BodyState start;
  start.p_WB = d.p_WB;
  start.q_WB = d.q_WB;
  start.v_W = d.q_WB * d.v_B;
  start.w_W = d.q_WB * d.w_B;
  d.world->set_state(start);
  d.world->step(m.sim.dt, a_W, alpha_W);

  // Contacts were found at the positions this step started from.
  const std::vector<physics::ContactPoint>& contacts = d.world->contacts();
  for (const physics::ContactPoint& c : contacts) {
    // Between the controller's ticks, where the clearance is measured, a contact lowers it.
    d.outcome.min_clearance = std::min(d.outcome.min_clearance, c.distance);
  }
  if (!contacts.empty()) {
    ++d.outcome.contact_steps;
    if (!d.outcome.first_contact) {
      const physics::ContactPoint& c = contacts.front();
      d.outcome.first_contact =
          Contact{m.obstacles[static_cast<size_t>(c.obstacle)].name, c.obstacle, t_before,
                  math::to_array(c.point_W), std::max(0.0, -c.distance)};
      d.outcome.result = Result::kCollision;
      if (m.sim.stop_on_contact) d.done = true;
    }
  }

  const physics::BodyState s = d.world->state();
  d.p_WB = s.p_WB;
  d.q_WB = s.q_WB;
  d.v_B = s.q_WB.conjugate() * s.v_W;
  d.w_B = s.q_WB.conjugate() * s.w_W;
  ++d.step_count;
  d.t = static_cast<double>(d.step_count) * m.sim.dt;  // no drift from summing dt
  d.outcome.distance_travelled += (d.p_WB - p_before).norm();
  d.outcome.max_speed = std::max(d.outcome.max_speed, d.v_B.norm());
}

}  // namespace snookie::sim
