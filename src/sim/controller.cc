#include <cmath>

#include "control/allocation.h"
#include "control/mixer.h"
#include "hydro/drag.h"
#include "control/open_loop.h"
#include "sim/stages.h"

namespace snookie::sim {

namespace {

// The autopilot at its own rate; the thrust is held between its ticks.
void autopilot_tick(const model::Model& m, Data& d) {
  if (d.step_count < d.next_control_step) return;
  const double tick = 1.0 / m.mission.control_rate;
  d.next_control_step += std::max(1L, std::lround(tick / m.sim.dt));
  const auto& changes = m.mission.changes;
  while (d.next_change < changes.size() && changes[d.next_change].t <= d.t + 0.5 * m.sim.dt) {
    const model::SetPointChange& c = changes[d.next_change++];
    if (c.speed) d.set_points.speed = *c.speed;
    if (c.depth) d.set_points.depth = *c.depth;
    if (c.bearing) d.set_points.bearing = *c.bearing;
    if (c.pitch) d.set_points.pitch = *c.pitch;
  }
  d.imu = control::read_imu(d.p_WB, d.q_WB, d.w_B, control::ImuNoise{}, d.rng);
  const hydro::DragParams& drag = m.vehicle.drag;
  const double feedforward = 0.5 * m.water.density * drag.c_forward * drag.area_forward;
  d.desired_wrench = control::autopilot(m.vehicle.params.autopilot, d.set_points, d.imu, d.v_B.x(),
                                        feedforward, tick, d.autopilot);
  control::mix(m.mixer, d.desired_wrench, d.thrust);
}

}  // namespace

void control(const model::Model& m, Data& d) {
  if (m.mission.enabled) return autopilot_tick(m, d);
  const control::SchedulePiece* piece = control::piece_at(m.schedule, d.t);
  if (piece == nullptr) {
    d.thrust.setZero();
  } else if (piece->kind == control::SchedulePiece::Kind::kThrusters) {
    d.thrust = piece->forces.cwiseMax(-m.thrust_limits).cwiseMin(m.thrust_limits);
  } else {
    control::allocate(m.allocation, piece->wrench, m.thrust_limits, d.thrust);
  }
}

}  // namespace snookie::sim
