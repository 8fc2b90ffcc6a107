// The hot-thermistor flow sensor (paper §III) on its own: its constants, its steady state
// against the flow speed, and the drag-rig experiment of Figs. 6-8 (a sphere with sensors
// dragged past a vertical cylinder), with the flow model the vehicle simulation uses.
#pragma once

#include <string>
#include <vector>

#include "snookie/sensor_types.h"
#include "snookie/types.h"

namespace snookie {

// Throws Error (file "<thermistor>", key the constant) unless A, n, C, R0, I, T0 and the water
// temperature are positive and finite and B >= 0.
SteadyState thermistor_steady_state(const Thermistor& t, double speed,
                                    double water_temperature = 293.15);

// Runs the rig (kinematic: the motion is prescribed; thermistors start at their steady state).
// Throws Error (file "<drag rig>") for non-positive sizes, speeds or steps, a cylinder that
// overlaps the sphere's path, or bad thermistor constants.
DragRigTrace run_drag_rig(const DragRig& rig);

// The cylinder offset that puts its surface `gap` [m] from a sensor on the sphere's equator
// facing it.
double cylinder_offset_for_sensor_gap(double sphere_radius, double cylinder_radius, double gap);

// A trace's baseline (its first voltage), its largest change from it (signed) and when [s].
TraceSummary summarize(const std::vector<double>& time, const std::vector<double>& voltage);

}  // namespace snookie
