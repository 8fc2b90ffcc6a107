// Snookie's thruster matrix worked out by hand, for the allocation and mixer tests.
#pragma once

#include <Eigen/Dense>

namespace snookie::test {

// From worlds/vehicles/snookie.yaml (centre of gravity at the hull centre), column i =
// (d, r × d). Forward thrusters at (-0.25, ±0.13, ±0.13) pushing +x give r × x̂ = (0, r_z, -r_y);
// vertical ones at (0, ±0.20, 0) pushing +z give r × ẑ = (r_y, -r_x, 0). Order: upper_left,
// upper_right, lower_left, lower_right, vertical_left, vertical_right.
inline Eigen::Matrix<double, 6, Eigen::Dynamic> snookie_thruster_matrix() {
  Eigen::Matrix<double, 6, Eigen::Dynamic> t(6, 6);
  t << 1, 1, 1, 1, 0, 0,               // surge
      0, 0, 0, 0, 0, 0,                // sway: no authority
      0, 0, 0, 0, 1, 1,                // heave
      0, 0, 0, 0, 0.20, -0.20,         // roll
      0.13, 0.13, -0.13, -0.13, 0, 0,  // pitch
      -0.13, 0.13, -0.13, 0.13, 0, 0;  // yaw
  return t;
}

}  // namespace snookie::test
