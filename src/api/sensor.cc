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

sensors::ThermistorParams checked(const Thermistor& t, const std::string& source) {
  auto need = [&](bool ok, const char* key, const char* what) {
    if (!ok) throw Error(source, 0, 0, key, what);
  };
  need(positive(t.A), "A", "expected a positive finite conductance [W/K]");
  need(t.B >= 0 && std::isfinite(t.B), "B", "expected a finite conductance >= 0");
  need(positive(t.n), "n", "expected a positive finite exponent");
  need(positive(t.C), "C", "expected a positive finite heat capacity [J/K]");
  need(std::isfinite(t.beta), "beta", "expected a finite number [K]");
  need(positive(t.R0), "R0", "expected a positive finite resistance [ohm]");
  need(positive(t.T0), "T0", "expected a positive finite temperature [K]");
  need(positive(t.current), "current", "expected a positive finite current [A]");
  return sensors::ThermistorParams{t.A, t.B, t.n, t.C, t.beta, t.R0, t.T0, t.current};
}

}  // namespace

SteadyState thermistor_steady_state(const Thermistor& t, double speed, double water_temperature) {
  const sensors::ThermistorParams p = checked(t, "<thermistor>");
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

  sim::DragRig r;
  r.sphere_radius = rig.sphere_radius;
  r.speed = rig.speed;
  r.cylinder_radius = rig.cylinder_radius;
  r.cylinder_offset = rig.cylinder_offset;
  r.half_window = rig.half_window;
  r.dt = rig.dt;
  r.water_temperature = rig.water_temperature;
  r.integrator = rig.integrator;
  for (size_t i = 0; i < rig.sensors.size(); ++i) {
    const RigSensor& s = rig.sensors[i];
    const std::string key = "sensors[" + std::to_string(i) + "]";
    if (!std::isfinite(s.polar) || !std::isfinite(s.azimuth)) {
      throw Error(source, 0, 0, key, "expected finite angles [rad]");
    }
    model::SensorSpec spec;
    spec.name = s.name;
    spec.polar = s.polar;
    spec.azimuth = s.azimuth;
    spec.thermistor = checked(s.thermistor, source + " " + key + ".thermistor");
    r.sensors.push_back(spec);
  }
  const sim::DragRigTrace tr = sim::run_drag_rig(r, flow::MirrorSphereFlow());
  return DragRigTrace{tr.t, tr.voltage, tr.speed};
}

double cylinder_offset_for_sensor_gap(double sphere_radius, double cylinder_radius, double gap) {
  return sim::offset_for_sensor_gap(sphere_radius, cylinder_radius, gap);
}

TraceSummary summarize(const std::vector<double>& time, const std::vector<double>& voltage) {
  const sim::TraceSummary s = sim::summarize(time, voltage);
  return TraceSummary{s.baseline, s.peak_change, s.peak_time};
}

}  // namespace snookie
