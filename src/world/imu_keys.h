// The `mission.imu` keys of world files: each IMU channel's name and the factor from the file's
// unit (metres, degrees, degrees per second) to SI. The reader and the writer share the list.
#pragma once

#include <array>
#include <numbers>

#include "control/imu.h"

namespace snookie::world {

struct ImuChannelKey {
  const char* key;
  control::ImuChannelNoise control::ImuNoise::*channel;
  double to_si;
};

inline constexpr double kDegree = std::numbers::pi / 180;
inline constexpr std::array<ImuChannelKey, 7> kImuChannelKeys{{
    {"depth", &control::ImuNoise::depth, 1},
    {"roll_deg", &control::ImuNoise::roll, kDegree},
    {"pitch_deg", &control::ImuNoise::pitch, kDegree},
    {"yaw_deg", &control::ImuNoise::yaw, kDegree},
    {"p_deg_s", &control::ImuNoise::p, kDegree},
    {"q_deg_s", &control::ImuNoise::q, kDegree},
    {"r_deg_s", &control::ImuNoise::r, kDegree},
}};

}  // namespace snookie::world
