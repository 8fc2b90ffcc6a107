// Stage 6: the hull over one step. In free water, one fourth-order Runge-Kutta step of
// eqs (12)-(16) with the thrust held; where it could touch an obstacle within the step, Bullet's
// contact-resolving steps instead, short enough for its contact reach.
#include <algorithm>
#include <cmath>

#include "hydro/hull_motion.h"
#include "math/arrays.h"
#include "physics/bullet_world.h"
#include "sim/stages.h"

namespace snookie::sim {
namespace {

// Near an obstacle the step is cut into Bullet steps of at most this [s]: its semi-implicit
// Euler step with contacts, which stops the hull at a surface when each step moves it well
// inside the contact reach (about 7 mm on the hull; 1 mm per step at 1 m/s).
constexpr double kContactStep = 1e-3;
// The hull counts as near when its clearance is below this plus twice the farthest any of its
// points could move in the step at its present speeds: Bullet's contact reach, with room [m].
constexpr double kNearClearance = 0.02;

// The clearance is asked this much farther out than the step needs, so that the answer (or the
// lower bound it gives) lets the following steps skip the query until the hull has moved as far.
constexpr double kLookAhead = 0.25;  // [m]

// Whether the hull could come within Bullet's reach of an obstacle during this step.
bool near_obstacle(const model::Model& m, Data& d) {
  if (m.obstacles.empty()) return false;
  const model::Vehicle& v = m.vehicle;
  const double lever = 0.5 * v.params.length + v.r_GB.norm();  // from G to any hull point
  const double travel = (d.v_B.norm() + d.w_B.norm() * lever) * m.sim.dt;
  const double bound = kNearClearance + 2 * travel;
  // The clearance falls no faster than the axis's points move (sim/clearance.cc).
  const double half = 0.5 * v.params.length - v.params.radius;
  const math::Vec3 centre = d.p_WB + d.q_WB * v.r_GB, axis = d.q_WB * math::Vec3::UnitX();
  Data::AxisDistance& last = d.free_space;
  const double moved = (centre - last.centre).norm() + half * (axis - last.axis).norm();
  if (last.distance - moved >= bound) return false;
  last.distance = clearance_below(m, d, bound + kLookAhead);
  last.centre = centre;
  last.axis = axis;
  return last.distance < bound;
}

// One Bullet step of h [s] from the state in Data with body accelerations nu_dot, starting at
// time t [s]; its contacts lower the clearance and give the first contact.
void bullet_step(const model::Model& m, Data& d, const math::Vec6& nu_dot, double h, double t) {
  // Body-frame derivatives to world-frame accelerations: v_W = R v_B gives
  // a_W = R (V̇ + Ω × V); ω_W = R Ω gives α_W = R Ω̇.
  const math::Vec3 a_W = d.q_WB * (nu_dot.head<3>() + d.w_B.cross(d.v_B));
  const math::Vec3 alpha_W = d.q_WB * nu_dot.tail<3>();
  // Data holds the state: hand it to Bullet, so that a pose or velocity set between steps counts.
  physics::BodyState start;
  start.p_WB = d.p_WB;
  start.q_WB = d.q_WB;
  start.v_W = d.q_WB * d.v_B;
  start.w_W = d.q_WB * d.w_B;
  d.world->set_state(start);
  d.world->step(h, a_W, alpha_W);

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
          Contact{m.obstacles[static_cast<size_t>(c.obstacle)].name, c.obstacle, t,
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
}

}  // namespace

void integrate(const model::Model& m, Data& d) {
  const math::Vec3 p_before = d.p_WB;
  const hydro::HullPlant plant = model::hull_plant(m);
  if (near_obstacle(m, d)) {
    const double dt = m.sim.dt;
    const long n = std::max(1L, static_cast<long>(std::ceil(dt / kContactStep - 1e-9)));
    const double h = dt / static_cast<double>(n);
    math::Vec6 nu_dot = d.nu_dot;  // stage 5's, at the step's start
    for (long k = 0; k < n && !d.done; ++k) {
      if (k > 0) {
        math::Vec6 nu;
        nu << d.v_B, d.w_B;
        nu_dot = hydro::hull_acceleration(plant, d.q_WB, nu, d.tau_thrust);
      }
      bullet_step(m, d, nu_dot, h, d.t + static_cast<double>(k) * h);
    }
  } else {
    hydro::HullState x;
    x.p_WB = d.p_WB;
    x.q_WB = d.q_WB;
    x.nu << d.v_B, d.w_B;
    const hydro::HullState y = hydro::rk4_step(plant, x, d.tau_thrust, d.nu_dot, m.sim.dt);
    d.p_WB = y.p_WB;
    d.q_WB = y.q_WB;
    d.v_B = y.nu.head<3>();
    d.w_B = y.nu.tail<3>();
  }
  ++d.step_count;
  d.t = static_cast<double>(d.step_count) * m.sim.dt;  // no drift from summing dt
  d.outcome.distance_travelled += (d.p_WB - p_before).norm();
  d.outcome.max_speed = std::max(d.outcome.max_speed, d.v_B.norm());
}

}  // namespace snookie::sim
