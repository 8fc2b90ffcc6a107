// The stages of sim::step, each a free function of (const Model&, Data&).
#pragma once

#include "model/model.h"
#include "sim/data.h"

namespace snookie::sim {

// 1: nose centre and velocity; tangent planes of the obstacles within range of the nose.
void find_nearby_obstacles(const model::Model& m, Data& d);
// 2: flow velocity v_s along each sensor's preferred direction (eqs 6-7).
void compute_sensor_flow(const model::Model& m, Data& d);
// 3: thermistor temperatures and voltages over the step (eqs 1-5) that ends at this step's
// flow, which goes from the previous step's to this one's across it.
void update_sensors(const model::Model& m, Data& d);
// Thermistors at their steady state for the current flow (start of a run).
void settle_sensors(const model::Model& m, Data& d);
// 3: the IMU, read at the controller's ticks; sets d.tick (0 between ticks).
void read_imu(const model::Model& m, Data& d);
// The controller's period in physics steps: 1/control_rate rounded to whole steps, at least 1.
long steps_per_tick(const model::Model& m);

// 4: thruster forces for this step: an external controller or the autopilot at its ticks, or
// the open-loop schedule.
void control(const model::Model& m, Data& d);
// 5: thrust + drag (eqs 15-16) + restoring wrench, then ν̇ from Kirchhoff's equations (12-14).
void compute_wrench(const model::Model& m, Data& d);
// 6: the hull over one step: a fourth-order Runge-Kutta step of eqs (12)-(16) in free water, and
// Bullet's contact-resolving steps (of at most kContactStep) where the hull could touch an
// obstacle within the step; contacts give the collision outcome.
void integrate(const model::Model& m, Data& d);
// At the controller's ticks: the hull's least clearance from the obstacles, an outcome metric.
void measure_clearance(const model::Model& m, Data& d);
// The hull's clearance from the obstacles [m] where it is below `bound`, else `bound`: exact,
// querying only the obstacles that could be nearer than `bound` (bounds cached in Data).
double clearance_below(const model::Model& m, Data& d, double bound);
// A navigation task's goal: reaching it ends the run (`reached` without contact); the last
// step without it and without contact makes the run a `timeout`.
void check_goal(const model::Model& m, Data& d);
// Ends the run as diverged when the state is non-finite or beyond the model's limits.
void check_divergence(const model::Model& m, Data& d);
// 7: appends a trajectory sample when the record interval has elapsed.
void record(const model::Model& m, Data& d);

}  // namespace snookie::sim
