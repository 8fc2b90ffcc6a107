// The drag-rig experiment of the paper's Figs. 6-8: a sphere with flow sensors dragged at
// constant velocity along a straight line past a vertical cylinder. Kinematic (the motion is
// prescribed); the flow and sensor models are those of the vehicle simulation.
#pragma once

#include <string>
#include <vector>

#include "flow/flow_model.h"
#include "model/vehicle.h"
#include "snookie/sensor_types.h"

namespace snookie::sim {

// Runs the rig with the paper's mirror-sphere flow (the cylinder replaced by its tangent plane
// at the point nearest the sphere's centre). Thermistors start at their steady state.
DragRigTrace run_drag_rig(const DragRig& rig, const flow::FlowModel& flow);

// Cylinder offset that puts the surface of the cylinder `gap` [m] from a sensor on the
// sphere's equator facing it.
double offset_for_sensor_gap(double sphere_radius, double cylinder_radius, double gap);

// Per-sensor summary of a trace: its baseline, largest change and when.
TraceSummary summarize(const std::vector<double>& t, const std::vector<double>& u);

}  // namespace snookie::sim
