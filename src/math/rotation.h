// Rotations between the world frame W (z up) and the body frame B (x forward, y left, z up).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace snookie::math {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;

// Cross-product matrix: skew(c) * x == c.cross(x) (the paper's "c×").
inline Mat3 skew(const Vec3& c) {
  Mat3 s;
  s << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
  return s;
}

// Roll, pitch, yaw [rad] (intrinsic z-y'-x'', R = Rz(yaw) Ry(pitch) Rx(roll)) to R_WB.
// With y to the left, a positive pitch turns the nose down (as in ROS REP 103).
inline Quat quat_from_rpy(double roll, double pitch, double yaw) {
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

// Inverse of quat_from_rpy; pitch in [-pi/2, pi/2], roll and yaw in (-pi, pi]. At pitch ±90°
// (gimbal lock) only roll ∓ yaw is defined: yaw is then 0 and roll carries it, so that the
// angles still give back the rotation (within 1e-7 rad near the lock).
inline Vec3 rpy_from_quat(const Quat& q) {
  const Mat3 r = q.toRotationMatrix();
  const double c = std::hypot(r(0, 0), r(1, 0));  // |cos(pitch)|
  const double pitch = std::atan2(-r(2, 0), c);
  if (c < 1e-7) {
    // R = Rz(yaw) Ry(±90°) Rx(roll): r(0,1) = ±sin(roll ∓ yaw), r(1,1) = cos(roll ∓ yaw).
    const double roll = r(2, 0) < 0 ? std::atan2(r(0, 1), r(1, 1)) : std::atan2(-r(0, 1), r(1, 1));
    return {roll, pitch, 0.0};
  }
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {roll, pitch, yaw};
}

inline double deg_to_rad(double deg) { return deg * (M_PI / 180.0); }
inline double rad_to_deg(double rad) { return rad * (180.0 / M_PI); }

}  // namespace snookie::math
