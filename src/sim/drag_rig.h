// The drag-rig experiment of the paper's Figs. 6-8: a sphere with flow sensors dragged at
// constant velocity along a straight line past a vertical cylinder. Kinematic (the motion is
// prescribed); the flow and sensor models are those of the vehicle simulation.
#pragma once

#include <string>
#include <vector>

#include "flow/flow_model.h"
#include "model/vehicle.h"
#include "snookie/types.h"

namespace snookie::sim {

struct DragRig {
  double sphere_radius = 0.075;    // a [m] (Fig. 6: diameter 15 cm)
  double speed = 0.1;              // along +x [m/s]
  double cylinder_radius = 0.045;  // [m] (diameter 9 cm), axis along z
  // The cylinder stands beside the path, on the +y side, its axis at this distance from the
  // path of the sphere's centre [m].
  double cylinder_offset = 0.135;
  double half_window = 5;             // simulate from t = -half_window to +half_window [s]
  double dt = 1e-3;                   // [s]
  double water_temperature = 293.15;  // T∞ [K]
  SensorIntegrator integrator = SensorIntegrator::kFast;
  std::vector<model::SensorSpec> sensors;  // on the sphere; azimuth 0 = facing the cylinder (+y)
};

struct DragRigTrace {
  std::vector<double> t;                     // [s], 0 at closest approach of the centre
  std::vector<std::vector<double>> voltage;  // [sensor][sample] U [V]
  std::vector<std::vector<double>> speed;    // [sensor][sample] v_s [m/s]
};

// Runs the rig with the paper's mirror-sphere flow (the cylinder replaced by its tangent plane
// at the point nearest the sphere's centre). Thermistors start at their steady state.
DragRigTrace run_drag_rig(const DragRig& rig, const flow::FlowModel& flow);

// Cylinder offset that puts the surface of the cylinder `gap` [m] from a sensor on the
// sphere's equator facing it.
double offset_for_sensor_gap(double sphere_radius, double cylinder_radius, double gap);

// Per-sensor summary of a trace.
struct TraceSummary {
  double baseline = 0;     // voltage at the start, far from the cylinder [V]
  double peak_change = 0;  // the largest |U - baseline|, with its sign [V]
  double peak_time = 0;    // when it happens [s], relative to the closest approach
};
TraceSummary summarize(const std::vector<double>& t, const std::vector<double>& u);

}  // namespace snookie::sim
