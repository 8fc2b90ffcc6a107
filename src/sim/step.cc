#include "sim/step.h"

#include <cmath>

#include "sim/stages.h"

namespace snookie::sim {

void step(const model::Model& m, Data& d) {
  find_nearby_obstacles(m, d);  // 1. tangent planes of the obstacles near the nose
  compute_sensor_flow(m, d);    // 2. dipole + mirror images (6); v_s along each sensor (7)
  update_sensors(m, d);         // 3. thermistors (1)-(4) over the step; U = R·I (5)
  read_imu(m, d);               //    the IMU, at the controller's ticks
  measure_clearance(m, d);      //    the hull's clearance at those ticks (an outcome metric)
  control(m, d);                // 4. thruster forces: autopilot, external controller or schedule
  compute_wrench(m, d);         // 5. thrust + drag (15-16) + restoring; ν̇ from (12)-(14)
  integrate(m, d);              // 6. Bullet advances the hull; contacts give the outcome
  check_goal(m, d);             //    a navigation task's goal: reached, or timed out at the end
  check_divergence(m, d);       //    a non-finite or absurd state ends the run
  record(m, d);                 // 7. trajectory sample
}

void run(const model::Model& m, Data& d, const std::function<void(const Data&)>& progress) {
  const long steps = std::lround(m.sim.duration / m.sim.dt);
  const long steps_per_second = std::max(1L, std::lround(1.0 / m.sim.dt));
  if (d.step_count == 0) record(m, d);
  while (!d.done && d.step_count < steps) {
    step(m, d);
    if (progress && d.step_count % steps_per_second == 0) progress(d);
  }
  d.done = true;
}

}  // namespace snookie::sim
