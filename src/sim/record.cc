#include "math/rotation.h"
#include "sim/stages.h"

namespace snookie::sim {

void record(const model::Model& m, Data& d) {
  // Half a step of slack so that sampling at multiples of the interval does not drift.
  if (d.t + 0.5 * m.sim.dt < d.next_record_time) return;
  Sample s;
  s.t = d.t;
  s.p_WB = d.p_WB;
  s.q_WB = d.q_WB;
  s.rpy = math::rpy_from_quat(d.q_WB);
  s.v_B = d.v_B;
  s.w_B = d.w_B;
  s.thrust = d.thrust;
  s.sensor_speed = d.sensor_speed;
  s.sensor_temperature = d.sensor_temperature;
  s.sensor_voltage = d.sensor_voltage;
  s.sensor_plane_distance = d.sensor_plane_distance;
  s.phase = d.phase;
  s.sensor_filtered = d.filtered_voltage;
  d.trajectory.push_back(std::move(s));
  d.next_record_time += m.sim.record_interval;
}

}  // namespace snookie::sim
