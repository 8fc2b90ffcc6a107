// Stage 3: the thermistors over the step (eqs 1-5), and their steady state at the start.
#include <cmath>

#include "sensors/thermistor_bank.h"
#include "sim/stages.h"

namespace snookie::sim {

void update_sensors(const model::Model& m, Data& d) {
  const sensors::ThermistorBank& bank = m.vehicle.thermistors;
  // eqs (1)-(4) for all sensors at once, over the step that ends now: the flow goes from the
  // previous step's to this one's (at the first step they are the same, and the thermistors
  // are at their steady state). eq (1) takes |v_s|, which the bank applies.
  if (d.sensor_speed_before.size() != d.sensor_speed.size()) d.sensor_speed_before = d.sensor_speed;
  sensors::step_bank(bank, m.sensors.integrator, d.sensor_speed_before, d.sensor_speed,
                     m.water.temperature, m.sim.dt, d.sensor_temperature, d.sensor_resistance);
  d.sensor_voltage.array() = d.sensor_resistance.array() * bank.current;  // eq (5): U = R·I
  d.sensor_speed_before = d.sensor_speed;
}

void settle_sensors(const model::Model& m, Data& d) {
  find_nearby_obstacles(m, d);
  compute_sensor_flow(m, d);
  d.sensor_speed_before = d.sensor_speed;
  const sensors::ThermistorBank& bank = m.vehicle.thermistors;
  sensors::steady_state(bank, d.sensor_speed, m.water.temperature, d.sensor_temperature,
                        d.sensor_resistance);
  d.sensor_voltage.array() = d.sensor_resistance.array() * bank.current;  // eq (5)
}

}  // namespace snookie::sim
