// Roll, pitch and yaw against the rotations they stand for, including at gimbal lock.
#include "math/rotation.h"

#include <gtest/gtest.h>

#include <random>

namespace snookie::math {
namespace {

// The angle of the rotation taking a to b [rad].
double angle_between(const Quat& a, const Quat& b) { return a.angularDistance(b); }

TEST(Rotation, AnglesGiveBackTheRotation) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> turn(-M_PI, M_PI), tilt(-M_PI / 2, M_PI / 2);
  for (int i = 0; i < 10000; ++i) {
    const double roll = turn(rng), pitch = tilt(rng), yaw = turn(rng);
    const Quat q = quat_from_rpy(roll, pitch, yaw);
    const Vec3 rpy = rpy_from_quat(q);
    EXPECT_LT(angle_between(quat_from_rpy(rpy.x(), rpy.y(), rpy.z()), q), 1e-9);
    // Away from the lock the angles themselves come back.
    if (std::abs(std::abs(pitch) - M_PI / 2) > 1e-3) {
      EXPECT_NEAR(rpy.x(), roll, 1e-9);
      EXPECT_NEAR(rpy.y(), pitch, 1e-9);
      EXPECT_NEAR(rpy.z(), yaw, 1e-9);
    }
  }
}

// At pitch ±90° only roll ∓ yaw is defined; the angles must still give back the rotation (they
// did not: roll and yaw were taken from rounding noise, up to 125° off).
TEST(Rotation, AtGimbalLockTheAnglesStillGiveBackTheRotation) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> turn(-M_PI, M_PI), near(-1e-6, 1e-6);
  for (const double lock : {M_PI / 2, -M_PI / 2}) {
    for (int i = 0; i < 2000; ++i) {
      const double pitch = lock + (i % 2 == 0 ? 0.0 : near(rng));
      const Quat q = quat_from_rpy(turn(rng), pitch, turn(rng));
      const Vec3 rpy = rpy_from_quat(q);
      EXPECT_LT(angle_between(quat_from_rpy(rpy.x(), rpy.y(), rpy.z()), q), 2e-7) << pitch;
      EXPECT_LE(std::abs(rpy.y()), M_PI / 2);
    }
  }
  // The world-file case that showed it: [30, 90, 0] degrees.
  const Quat q = quat_from_rpy(deg_to_rad(30), deg_to_rad(90), 0);
  const Vec3 rpy = rpy_from_quat(q);
  EXPECT_LT(angle_between(quat_from_rpy(rpy.x(), rpy.y(), rpy.z()), q), 1e-9);
}

}  // namespace
}  // namespace snookie::math
