#include "snookie/sensor.h"

#include <cmath>
#include <limits>

#include "flow/flow_model.h"
#include "sensors/thermistor.h"
#include "sim/drag_rig.h"
#include "snookie/error.h"

namespace snookie {
namespace {

bool positive(double x) { return x > 0 && std::isfinite(x); }

Thermistor checked(const Thermistor& t, const std::string& source) {
  if (const auto problem = sensors::check_thermistor(t)) {
    throw Error(source, 0, 0, problem->field, problem->expected);
  }
  return t;
}

}  // namespace

SteadyState thermistor_steady_state(const Thermistor& t, double speed, double water_temperature) {
  const Thermistor p = checked(t, "<thermistor>");
  if (!positive(water_temperature)) {
    throw Error("<thermistor>", 0, 0, "water_temperature",
                "expected a positive finite temperature [K]");
  }
  if (!(speed >= 0) || !std::isfinite(speed)) {
    throw Error("<thermistor>", 0, 0, "speed", "expected a finite speed >= 0 [m/s]");
  }
  SteadyState s;
  s.speed = speed;
  s.temperature = sensors::steady_temperature(p, speed, water_temperature);
  s.resistance = sensors::resistance(p, s.temperature);
  s.voltage = sensors::voltage(p, s.temperature);
  s.sensitivity = speed > 0 ? sensors::steady_sensitivity(p, speed, water_temperature)
                            : std::numeric_limits<double>::quiet_NaN();
  s.time_constant = sensors::time_constant(p, s.temperature, speed, water_temperature);
  return s;
}

DragRigTrace run_drag_rig(const DragRig& rig) {
  const std::string source = "<drag rig>";
  auto need = [&](bool ok, const char* key, const char* what) {
    if (!ok) throw Error(source, 0, 0, key, what);
  };
  need(positive(rig.sphere_radius), "sphere_radius", "expected a positive finite radius [m]");
  need(positive(rig.speed), "speed", "expected a positive finite speed [m/s]");
  need(positive(rig.cylinder_radius), "cylinder_radius", "expected a positive finite radius [m]");
  need(std::isfinite(rig.cylinder_offset) &&
           rig.cylinder_offset > rig.sphere_radius + rig.cylinder_radius,
       "cylinder_offset", "expected the cylinder clear of the sphere's path [m]");
  need(positive(rig.half_window), "half_window", "expected a positive finite time [s]");
  need(positive(rig.dt) && rig.dt <= rig.half_window, "dt",
       "expected a positive step within the window [s]");
  need(2 * rig.half_window / rig.dt <= 1e8, "dt", "expected at most 1e8 steps");
  need(positive(rig.water_temperature), "water_temperature",
       "expected a positive finite temperature [K]");

  DragRig r = rig;
  for (size_t i = 0; i < rig.sensors.size(); ++i) {
    const RigSensor& s = rig.sensors[i];
    const std::string key = "sensors[" + std::to_string(i) + "]";
    if (!std::isfinite(s.polar) || !std::isfinite(s.azimuth)) {
      throw Error(source, 0, 0, key, "expected finite angles [rad]");
    }
    r.sensors[i].thermistor = checked(s.thermistor, source + " " + key + ".thermistor");
  }
  const std::shared_ptr<const flow::FlowModel> flow = flow::make_flow_model(rig.flow_model);
  need(flow != nullptr, "flow_model", "expected mirror or exact");
  return sim::run_drag_rig(r, *flow);
}

double cylinder_offset_for_sensor_gap(double sphere_radius, double cylinder_radius, double gap) {
  return sim::offset_for_sensor_gap(sphere_radius, cylinder_radius, gap);
}

TraceSummary summarize(const std::vector<double>& time, const std::vector<double>& voltage) {
  return sim::summarize(time, voltage);
}

}  // namespace snookie
