// Stage 3, the IMU: read when the controller ticks, as on the vehicle. This stage keeps the
// controller's clock, so that the IMU, the controller and the clearance metric share its ticks.
#include "control/imu.h"

#include <algorithm>
#include <cmath>

#include "sim/stages.h"

namespace snookie::sim {

long steps_per_tick(const model::Model& m) {
  return std::max(1L, std::lround(1.0 / (m.mission.control_rate * m.sim.dt)));
}

void read_imu(const model::Model& m, Data& d) {
  d.tick = 0;
  if (d.step_count < d.next_control_step) return;
  const long steps_per_tick = sim::steps_per_tick(m);
  d.next_control_step += steps_per_tick;
  d.tick = static_cast<double>(steps_per_tick) * m.sim.dt;
  d.imu = control::read_imu(d.p_WB, d.q_WB, d.w_B, m.mission.imu_noise, d.rng);
}

}  // namespace snookie::sim
