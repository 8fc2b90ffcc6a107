#include "control/autopilot.h"

#include <cmath>

namespace snookie::control {

math::Vec6 autopilot(const AutopilotGains& g, const SetPoints& sp, const ImuReading& imu,
                     double forward_speed, double drag_feedforward, double dt, AutopilotState& s) {
  // Rates of depth and speed by differences between ticks; zero at the first tick.
  const double depth_rate = std::isnan(s.last_depth) ? 0 : (imu.depth - s.last_depth) / dt;
  const double accel = std::isnan(s.last_speed) ? 0 : (forward_speed - s.last_speed) / dt;
  s.last_depth = imu.depth;
  s.last_speed = forward_speed;

  math::Vec6 w = math::Vec6::Zero();
  w[0] = drag_feedforward * sp.speed * std::abs(sp.speed) +
         pd(sp.speed - forward_speed, -accel, g.speed);
  // Depth grows downwards and body z points up: a positive output pushes down.
  w[2] = -pd(sp.depth - imu.depth, -depth_rate, g.depth);
  w[3] = pd(-imu.roll, -imu.p, g.roll);                            // keep the hull upright
  w[4] = pd(heading_error(sp.pitch, imu.pitch), -imu.q, g.pitch);  // +M turns the nose down
  w[5] = pd(heading_error(sp.bearing, imu.yaw), -imu.r, g.yaw);    // shortest way round
  return w;
}

}  // namespace snookie::control
