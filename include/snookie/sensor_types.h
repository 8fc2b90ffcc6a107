// The plain value types of the hot-thermistor sensor and of the drag-rig experiment (paper §III,
// Figs. 6-8), used by the library inside as they are (the functions are in snookie/sensor.h).
#pragma once

#include <string>
#include <vector>

#include "snookie/types.h"

namespace snookie {

// Constants of eqs (1)-(4); the defaults are the paper's (Snookie's sensors).
struct Thermistor {
  double A = 1.03e-3;      // still-water heat conductance [W/K]
  double B = 0.74e-3;      // flow-dependent conductance [W/(K (m/s)^n)]
  double n = 0.34;         // flow exponent [-]
  double C = 9e-5;         // thermal capacity [J/K]
  double beta = -3090;     // β of eq (4) [K]
  double R0 = 2000;        // resistance at T0 [Ω]
  double T0 = 293.15;      // reference temperature [K]
  double current = 0.019;  // constant heating current I [A]
};

// The sensor in a steady flow of speed v past it.
struct SteadyState {
  double speed = 0;          // |v_s| [m/s]
  double temperature = 0;    // [K]
  double resistance = 0;     // [Ω]
  double voltage = 0;        // U = R·I [V]
  double sensitivity = 0;    // dU/dv [V s/m]; NaN at v = 0, where U(v) has an infinite slope
  double time_constant = 0;  // of small changes about this state [s]
};

// A sensor on the rig's sphere: polar angle from the direction of motion (+x), azimuth about
// it, 0 facing the cylinder (+y) [rad]; preferred direction along the meridian, backwards.
struct RigSensor {
  std::string name;
  double polar = 1.5707963267948966;
  double azimuth = 0;
  Thermistor thermistor;
};

// Fig. 6: a sphere dragged at constant speed along +x past a vertical cylinder on its +y side.
struct DragRig {
  double sphere_radius = 0.075;       // [m] (Fig. 6: diameter 15 cm)
  double speed = 0.1;                 // [m/s]
  double cylinder_radius = 0.045;     // [m] (diameter 9 cm)
  double cylinder_offset = 0.135;     // cylinder axis to the sphere centre's path [m]
  double half_window = 5;             // simulated from t = -half_window to +half_window [s]
  double dt = 1e-3;                   // [s]
  double water_temperature = 293.15;  // [K]
  SensorIntegrator integrator = SensorIntegrator::kFast;  // kPaper: the paper's 0.01 ms Euler steps
  std::string flow_model = "mirror";  // as sensors.flow_model: mirror (the paper's) or exact
  std::vector<RigSensor> sensors;
};

struct DragRigTrace {
  std::vector<double> time;                  // [s], 0 at the closest approach
  std::vector<std::vector<double>> voltage;  // [sensor][sample] U [V]
  std::vector<std::vector<double>> speed;    // [sensor][sample] v_s [m/s]
};

// A trace's baseline (its first voltage), its largest change from it (signed) and when [s].
struct TraceSummary {
  double baseline = 0, peak_change = 0, peak_time = 0;
};

}  // namespace snookie
