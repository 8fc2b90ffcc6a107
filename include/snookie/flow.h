// The nose's flow models side by side near a wall (docs/sensors.md, "How much the mirror
// misses"): what each sensor of a vehicle reads with the paper's mirror model and with the
// exact sphere-wall flow, and the nose sphere's added mass near the wall under each.
#pragma once

#include <string>
#include <vector>

#include "snookie/world.h"

namespace snookie {

struct FlowComparisonOptions {
  // Nose surface to wall [m] (the nose sphere's gap, not a sensor's).
  std::vector<double> gaps = {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0};
  // Angle between the nose's velocity and the wall's inward normal, reversed: 0 is head-on.
  std::vector<double> incidences_deg = {0, 15, 30, 45, 60, 75, 90};
  double speed = 0.1;  // [m/s]; every v_s is proportional to it
  // Centre-to-wall distances over the nose radius for the added mass.
  std::vector<double> added_mass_h = {1.05, 1.1, 1.25, 1.5, 2, 3, 5};
  // Also the whole hull (a capsule of the vehicle's radius and length) by the panel method, at
  // the gaps of at least hull_min_gap (its nose panels are about 2 cm; a solve takes about a
  // quarter of a second).
  bool hull = false;
  double hull_min_gap = 0.01;  // [m]
};

// One placement: the nose swimming level along body x, heading `incidence` away from the
// wall's normal, its sensors as the vehicle carries them.
struct FlowComparisonPoint {
  double gap = 0, incidence_deg = 0;
  std::vector<double> free, mirror, exact;  // v_s per sensor [m/s]: no wall, each model
  // With `hull`: the panel method's v_s on the hull and on the nose sphere alone (the same
  // panels on the nose), each with the wall and without; empty below hull_min_gap.
  std::vector<double> hull, hull_free, panel_sphere, panel_sphere_free;
};

// The added-mass coefficient C_m (the fluid's kinetic energy over a displaced sphere's moving
// with the nose) at h = centre-to-wall distance over the radius, moving normal to the wall and
// along it: the mirror model's, the exact flow's and the far-field series 1/2 [1 + (3/8) h^-3]
// (normal) and 1/2 [1 + (3/16) h^-3] (parallel).
struct AddedMassPoint {
  double h = 0;
  double mirror_normal = 0, exact_normal = 0, series_normal = 0;
  double mirror_parallel = 0, exact_parallel = 0, series_parallel = 0;
};

struct FlowComparison {
  std::vector<std::string> sensors;  // the vehicle's, in order
  double radius = 0, speed = 0;      // nose radius [m], speed [m/s]
  std::vector<FlowComparisonPoint> points;
  std::vector<AddedMassPoint> added_mass;
};

// The exact values come from a direct solve at each gap (not the run's table). Throws Error for
// a gap <= 0, an incidence outside [0, 90], a non-positive speed or an h <= 1.
FlowComparison compare_flow_models(const World& world, const FlowComparisonOptions& options = {});

}  // namespace snookie
