// Proportional-derivative control (paper §V-D): one PD loop each for roll, pitch, yaw, depth
// and forward speed, and the angle wrapping a heading loop needs.
#pragma once

#include <limits>

namespace snookie::control {

// Gains of one PD loop. Units follow the loop: for depth, kp [N/m], kd [N s/m], limit [N];
// for an attitude angle, kp [N m/rad], kd [N m s/rad], limit [N m].
struct PdGains {
  double kp = 0;  // proportional gain [output / error]
  double kd = 0;  // derivative gain [output / (error/s)]
  // |output| saturation, symmetric, >= 0 [output]; default: none.
  double limit = std::numeric_limits<double>::infinity();
};

// u = kp·error + kd·error_rate, saturated symmetrically to [-limit, limit].
// Prefer the derivative on the measurement: with a set point that jumps, pass
// error_rate = -(rate of the measured value) instead of the rate of the error, so that a step
// in the set point gives no derivative kick; with a constant set point the two are the same.
// The output pushes the measured value up: for depth, u = pd(depth_desired - depth,
// -depth_rate, g) is a downward force, so the body heave force (z up) is Z = -u.
double pd(double error, double error_rate, const PdGains& g);

// The angle a [rad] wrapped to (-π, π]; -π maps to +π.
double wrap_angle(double a);

// Signed heading error desired - actual [rad], wrapped to (-π, π] so that a loop turns the
// short way round (desired 179°, actual -179° gives -2°, not +358°). Positive: turn towards
// positive yaw (counter-clockwise seen from above, world z up). Exactly opposite headings
// give +π.
double heading_error(double desired, double actual);

}  // namespace snookie::control
