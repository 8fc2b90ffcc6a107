#include "hydro/restoring.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace snookie::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// Snookie's weight with neutral buoyancy: m g = 32.234 kg · 9.81 m/s² (§V-A).
constexpr double kWeight = 32.234 * 9.81;
// Tolerance: a few rotations and cross products of O(300 N) numbers; 1e-11 N (N m) is a few
// hundred ulps.
constexpr double kTol = 1e-11;

// The world "up" axis in body coordinates for R_WB = Rz(ψ) Ry(θ) Rx(φ), worked out by hand:
// the third row of R_WB, independent of yaw.
math::Vec3 up_in_body(double roll, double pitch) {
  return {-std::sin(pitch), std::cos(pitch) * std::sin(roll), std::cos(pitch) * std::cos(roll)};
}

TEST(Restoring, ZeroForNeutralBuoyancyWithCgAtCb) {
  for (double roll : {0.0, 0.7, -2.0}) {
    for (double pitch : {0.0, 0.4, -1.2}) {
      const math::Quat q = math::quat_from_rpy(roll, pitch, 0.9);
      const math::Vec6 w = restoring_wrench(q, kWeight, kWeight, math::Vec3::Zero());
      EXPECT_NEAR(w.norm(), 0, kTol) << roll << " " << pitch;
    }
  }
}

TEST(Restoring, CgBelowCbRightsRollAndPitch) {
  // Centre of buoyancy h above the centre of gravity: r_GB = (0, 0, h). The buoyancy B up_B
  // at r_GB gives the moment r_GB × B up_B = B h (-cos θ sin φ, -sin θ, 0): at pure roll
  // -W h sin φ, at pure pitch -W h sin θ (W = B). Both push back towards upright.
  const double h = 0.02;
  const math::Vec3 r_gb(0, 0, h);
  for (double yaw : {0.0, 2.0}) {
    for (double angle : {-2.5, -1.0, -0.3, 0.05, 0.3, 1.0, 1.5, 3.0}) {
      const math::Vec6 roll_only =
          restoring_wrench(math::quat_from_rpy(angle, 0, yaw), kWeight, kWeight, r_gb);
      EXPECT_NEAR(roll_only(3), -kWeight * h * std::sin(angle), kTol) << angle;
      EXPECT_NEAR(roll_only(4), 0, kTol);
      EXPECT_NEAR(roll_only(5), 0, kTol);
      EXPECT_LT(roll_only(3) * std::sin(angle), 0) << "roll moment rights the hull";
      EXPECT_NEAR(roll_only.head<3>().norm(), 0, kTol) << "neutral: no net force";

      if (std::abs(angle) >= kPi / 2) continue;  // pitch stays within ±90°
      const math::Vec6 pitch_only =
          restoring_wrench(math::quat_from_rpy(0, angle, yaw), kWeight, kWeight, r_gb);
      EXPECT_NEAR(pitch_only(4), -kWeight * h * std::sin(angle), kTol) << angle;
      EXPECT_NEAR(pitch_only(3), 0, kTol);
      EXPECT_NEAR(pitch_only(5), 0, kTol);
      // Positive pitch is nose down (y left); the negative moment lifts the nose again.
      EXPECT_LT(pitch_only(4) * angle, 0) << "pitch moment rights the hull";
    }
  }
  // Combined roll and pitch.
  for (double roll : {-0.8, 0.4, 2.2}) {
    for (double pitch : {-1.1, 0.3, 0.9}) {
      const math::Vec6 w =
          restoring_wrench(math::quat_from_rpy(roll, pitch, -0.6), kWeight, kWeight, r_gb);
      EXPECT_NEAR(w(3), -kWeight * h * std::cos(pitch) * std::sin(roll), kTol);
      EXPECT_NEAR(w(4), -kWeight * h * std::sin(pitch), kTol);
      EXPECT_NEAR(w(5), 0, kTol);
    }
  }
}

TEST(Restoring, BuoyancyAheadOfCgLiftsTheNose) {
  // r_GB = (d, 0, 0): r_GB × B(-sin θ, 0, cos θ) = (0, -B d cos θ, 0), a nose-up moment.
  const double d = 0.01;
  for (double pitch : {-1.0, 0.0, 0.6}) {
    const math::Vec6 w =
        restoring_wrench(math::quat_from_rpy(0, pitch, 0.3), kWeight, kWeight, math::Vec3(d, 0, 0));
    EXPECT_NEAR(w(4), -kWeight * d * std::cos(pitch), kTol) << pitch;
    EXPECT_NEAR(w(3), 0, kTol);
    EXPECT_NEAR(w(5), 0, kTol);
  }
}

TEST(Restoring, NetForceIsBuoyancyMinusWeightUpInWorld) {
  for (double buoyancy : {0.9 * kWeight, 1.1 * kWeight, 0.0}) {
    for (double roll : {0.0, 0.5, -2.8}) {
      for (double pitch : {0.0, -0.7, 1.3}) {
        const math::Quat q = math::quat_from_rpy(roll, pitch, 1.7);
        const math::Vec6 w = restoring_wrench(q, kWeight, buoyancy, math::Vec3(0.01, -0.02, 0.03));
        // In body axes the force is (B - W) times world-up expressed in the body.
        EXPECT_NEAR((w.head<3>() - (buoyancy - kWeight) * up_in_body(roll, pitch)).norm(), 0, kTol);
        // Rotated to the world: straight up (down when heavy), no horizontal part.
        const math::Vec3 f_W = q * math::Vec3(w.head<3>());
        EXPECT_NEAR(f_W.x(), 0, kTol);
        EXPECT_NEAR(f_W.y(), 0, kTol);
        EXPECT_NEAR(f_W.z(), buoyancy - kWeight, kTol);
      }
    }
  }
}

TEST(Restoring, WeightAloneHasNoMomentAboutG) {
  // The wrench is about the centre of gravity, where the weight acts.
  const math::Vec6 w =
      restoring_wrench(math::quat_from_rpy(0.4, 0.2, 0), kWeight, 0, math::Vec3(0.1, 0.2, 0.3));
  EXPECT_NEAR(w.tail<3>().norm(), 0, kTol);
  EXPECT_NEAR(w.head<3>().norm(), kWeight, kTol);
}

}  // namespace
}  // namespace snookie::hydro
