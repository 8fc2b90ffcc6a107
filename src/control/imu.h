// Simulated inertial measurement unit (paper §II, §V-D): what Snookie's IMU and pressure sensor
// (Ascending Technologies) hand the controller, computed from the true state.
#pragma once

#include <random>

#include "math/rotation.h"

namespace snookie::control {

// The random engine of every noisy kernel: passed in by reference, so that a run seeded once
// is reproducible.
using Rng = std::mt19937_64;

// One IMU sample, fields in the order the unit delivers its fused data: depth from the
// pressure sensor, then orientation, then body angular velocity. SI units; the paper (§V-D)
// assumes these are exact, which is the default (zero noise).
struct ImuReading {
  double depth = 0;  // depth of G below the surface, -z of G in the world (z up) [m]
  double roll = 0;   // rotation about body x (forward) [rad], (-π, π]
  double pitch = 0;  // rotation about body y (left), positive nose down [rad], [-π/2, π/2]
  double yaw = 0;    // heading, from world +x towards +y (counter-clockwise from above) [rad],
                     // (-π, π]
  double p = 0;      // angular velocity about body x [rad/s] (the paper's Ω1)
  double q = 0;      // angular velocity about body y [rad/s] (Ω2)
  double r = 0;      // angular velocity about body z [rad/s] (Ω3)
};
// Angles are intrinsic z-y'-x'' (R_WB = Rz(yaw) Ry(pitch) Rx(roll)), as math::quat_from_rpy.

// Error model of one channel, in that channel's unit: reading = true + bias + stddev·N(0, 1).
struct ImuChannelNoise {
  double bias = 0;    // constant offset [channel unit]
  double stddev = 0;  // Gaussian standard deviation σ [channel unit]
};

// Per-channel noise; all zero by default, and then the reading is exact.
struct ImuNoise {
  ImuChannelNoise depth;  // [m]
  ImuChannelNoise roll;   // [rad]
  ImuChannelNoise pitch;  // [rad]
  ImuChannelNoise yaw;    // [rad]
  ImuChannelNoise p;      // [rad/s]
  ImuChannelNoise q;      // [rad/s]
  ImuChannelNoise r;      // [rad/s]
};

// The reading for the pose (p_WB [m] position of G in W, q_WB rotation B to W) and body angular
// velocity w_B [rad/s]. One standard normal is drawn from rng per channel whose stddev is not
// zero, in field order (depth, roll, pitch, yaw, p, q, r); an exact reading draws nothing.
// Roll and yaw are wrapped to (-π, π] after the noise; pitch is not (noise may push it past
// ±π/2, as a real sensor's would).
ImuReading read_imu(const math::Vec3& p_WB, const math::Quat& q_WB, const math::Vec3& w_B,
                    const ImuNoise& noise, Rng& rng);

}  // namespace snookie::control
