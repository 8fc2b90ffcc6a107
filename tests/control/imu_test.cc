#include "control/imu.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace snookie::control {
namespace {

using math::Quat;
using math::Vec3;

// Angles go through a rotation matrix and atan2/asin: a few ulps.
constexpr double kTol = 1e-12;

Quat axis_angle(double angle, const Vec3& axis) { return Quat(Eigen::AngleAxisd(angle, axis)); }

TEST(Imu, ExactReadingOfALevelPoseIsDepthAndRates) {
  Rng rng(1);
  const ImuReading m =
      read_imu(Vec3(1.0, -2.0, -3.5), Quat::Identity(), Vec3(0.1, -0.2, 0.3), ImuNoise{}, rng);
  EXPECT_EQ(m.depth, 3.5);  // depth = -z with z up
  EXPECT_EQ(m.roll, 0.0);
  EXPECT_EQ(m.pitch, 0.0);
  EXPECT_EQ(m.yaw, 0.0);
  EXPECT_EQ(m.p, 0.1);
  EXPECT_EQ(m.q, -0.2);
  EXPECT_EQ(m.r, 0.3);
  // Above the surface the depth is negative, as a pressure sensor would report it.
  EXPECT_EQ(read_imu(Vec3(0, 0, 0.25), Quat::Identity(), Vec3::Zero(), ImuNoise{}, rng).depth,
            -0.25);
}

TEST(Imu, ExactReadingOfSingleAxisRotations) {
  Rng rng(1);
  const ImuNoise exact;
  // Pitch about body y (left): +0.3 rad turns the nose (body x) down to (cos, 0, -sin).
  const Quat nose_down = axis_angle(0.3, Vec3::UnitY());
  ASSERT_NEAR((nose_down * Vec3::UnitX() - Vec3(std::cos(0.3), 0, -std::sin(0.3))).norm(), 0, kTol);
  ImuReading m = read_imu(Vec3::Zero(), nose_down, Vec3::Zero(), exact, rng);
  EXPECT_NEAR(m.pitch, 0.3, kTol);
  EXPECT_NEAR(m.roll, 0.0, kTol);
  EXPECT_NEAR(m.yaw, 0.0, kTol);
  // Roll about body x: right side (−y) goes down for positive roll.
  m = read_imu(Vec3::Zero(), axis_angle(-0.7, Vec3::UnitX()), Vec3::Zero(), exact, rng);
  EXPECT_NEAR(m.roll, -0.7, kTol);
  // Yaw about world z, counter-clockwise from above.
  m = read_imu(Vec3::Zero(), axis_angle(2.0, Vec3::UnitZ()), Vec3::Zero(), exact, rng);
  EXPECT_NEAR(m.yaw, 2.0, kTol);
}

TEST(Imu, ExactReadingOfACombinedPoseIsTheZyxAngles) {
  Rng rng(1);
  // R_WB = Rz(yaw) Ry(pitch) Rx(roll), built from axis-angle products, not from quat_from_rpy.
  const double roll = 0.4, pitch = -0.6, yaw = -2.5;
  const Quat q = axis_angle(yaw, Vec3::UnitZ()) * axis_angle(pitch, Vec3::UnitY()) *
                 axis_angle(roll, Vec3::UnitX());
  const ImuReading m = read_imu(Vec3(0, 0, -1.25), q, Vec3(-0.05, 0.02, 0.5), ImuNoise{}, rng);
  EXPECT_NEAR(m.roll, roll, kTol);
  EXPECT_NEAR(m.pitch, pitch, kTol);
  EXPECT_NEAR(m.yaw, yaw, kTol);
  EXPECT_EQ(m.depth, 1.25);
  EXPECT_EQ(m.p, -0.05);
  EXPECT_EQ(m.q, 0.02);
  EXPECT_EQ(m.r, 0.5);
  // A quaternion that is not unit (as after a drifting integration) reads the same rotation.
  const Quat scaled(2.0 * q.w(), 2.0 * q.x(), 2.0 * q.y(), 2.0 * q.z());
  EXPECT_NEAR(read_imu(Vec3::Zero(), scaled, Vec3::Zero(), ImuNoise{}, rng).yaw, yaw, kTol);
}

TEST(Imu, YawIsWrappedToTheHalfOpenInterval) {
  Rng rng(1);
  // Headings past ±π come back on the other side.
  ImuReading m = read_imu(Vec3::Zero(), axis_angle(3.5, Vec3::UnitZ()), Vec3::Zero(), {}, rng);
  EXPECT_NEAR(m.yaw, 3.5 - 2 * M_PI, kTol);
  m = read_imu(Vec3::Zero(), axis_angle(-3.5, Vec3::UnitZ()), Vec3::Zero(), {}, rng);
  EXPECT_NEAR(m.yaw, 2 * M_PI - 3.5, kTol);
  m = read_imu(Vec3::Zero(), axis_angle(7.0, Vec3::UnitZ()), Vec3::Zero(), {}, rng);
  EXPECT_NEAR(m.yaw, 7.0 - 2 * M_PI, kTol);
  // Facing exactly -x, with signed zeros that make atan2 return -π: the unit reports +π.
  const Quat facing_back(-0.0, -0.0, 0.0, 1.0);  // w, x, y, z: half a turn about z
  m = read_imu(Vec3::Zero(), facing_back, Vec3::Zero(), {}, rng);
  EXPECT_EQ(m.yaw, M_PI);
  EXPECT_NEAR(m.roll, 0.0, kTol);
  // Upside down (roll π) reads roll in (−π, π] as well.
  m = read_imu(Vec3::Zero(), axis_angle(M_PI, Vec3::UnitX()), Vec3::Zero(), {}, rng);
  EXPECT_NEAR(std::abs(m.roll), M_PI, kTol);
  EXPECT_GT(m.roll, -M_PI);
}

TEST(Imu, ExactReadingDrawsNothingFromTheEngine) {
  Rng rng(7), untouched(7);
  read_imu(Vec3(0, 0, -1), Quat::Identity(), Vec3::Zero(), ImuNoise{}, rng);
  EXPECT_TRUE(rng == untouched);
  // A bias alone is deterministic too.
  ImuNoise biased;
  biased.depth.bias = 0.1;
  biased.r.bias = -0.01;
  const ImuReading m = read_imu(Vec3(0, 0, -1), Quat::Identity(), Vec3::Zero(), biased, rng);
  EXPECT_TRUE(rng == untouched);
  EXPECT_DOUBLE_EQ(m.depth, 1.1);
  EXPECT_DOUBLE_EQ(m.r, -0.01);
}

TEST(Imu, NoiseHasTheConfiguredBiasAndStandardDeviation) {
  // Distinct bias and σ per channel, so a channel mix-up shows.
  ImuNoise noise;
  noise.depth = {0.05, 0.02};
  noise.roll = {-0.01, 0.003};
  noise.pitch = {0.02, 0.004};
  noise.yaw = {-0.03, 0.005};
  noise.p = {0.001, 0.01};
  noise.q = {-0.002, 0.02};
  noise.r = {0.003, 0.03};
  const std::array<ImuChannelNoise, 7> ch{noise.depth, noise.roll, noise.pitch, noise.yaw,
                                          noise.p,     noise.q,    noise.r};
  // True state: away from the wrap points so the small noise never wraps.
  const double roll = 0.1, pitch = -0.2, yaw = 1.0;
  const Vec3 p_WB(0, 0, -2.0), w_B(0.1, -0.05, 0.2);
  const Quat q = axis_angle(yaw, Vec3::UnitZ()) * axis_angle(pitch, Vec3::UnitY()) *
                 axis_angle(roll, Vec3::UnitX());
  const std::array<double, 7> truth{2.0, roll, pitch, yaw, w_B.x(), w_B.y(), w_B.z()};

  Rng rng(2024);
  const int n = 20000;
  std::array<double, 7> sum{}, sum_sq{};
  double sum_cross = 0;  // depth error x roll error, for independence
  for (int k = 0; k < n; ++k) {
    const ImuReading m = read_imu(p_WB, q, w_B, noise, rng);
    const std::array<double, 7> v{m.depth, m.roll, m.pitch, m.yaw, m.p, m.q, m.r};
    for (int c = 0; c < 7; ++c) {
      const double e = v[c] - truth[c] - ch[c].bias;  // zero-mean part
      sum[c] += e;
      sum_sq[c] += e * e;
    }
    sum_cross += (v[0] - truth[0] - ch[0].bias) / ch[0].stddev *
                 ((v[1] - truth[1] - ch[1].bias) / ch[1].stddev);
  }
  for (int c = 0; c < 7; ++c) {
    const double mean = sum[c] / n;
    const double sd = std::sqrt(sum_sq[c] / n - mean * mean);
    // 5 standard errors (σ/√n for the mean, σ/√(2n) for σ): a correct generator fails with
    // probability ~1e-6 per check for a random seed; this seed is fixed anyway.
    EXPECT_NEAR(mean, 0.0, 5 * ch[c].stddev / std::sqrt(n)) << "channel " << c;
    EXPECT_NEAR(sd, ch[c].stddev, 5 * ch[c].stddev / std::sqrt(2.0 * n)) << "channel " << c;
  }
  // Channels draw independent normals: correlation within 5/√n of zero.
  EXPECT_NEAR(sum_cross / n, 0.0, 5 / std::sqrt(n));
}

TEST(Imu, NoisyYawStaysInTheHalfOpenInterval) {
  ImuNoise noise;
  noise.yaw = {0.0, 0.1};
  Rng rng(5);
  int above = 0, below = 0;  // samples that came out on either side of ±π
  for (int k = 0; k < 2000; ++k) {
    const ImuReading m =
        read_imu(Vec3::Zero(), axis_angle(M_PI - 0.01, Vec3::UnitZ()), Vec3::Zero(), noise, rng);
    EXPECT_GT(m.yaw, -M_PI);
    EXPECT_LE(m.yaw, M_PI);
    (m.yaw > 0 ? above : below) += 1;
  }
  // σ = 0.1 rad about π - 0.01: P(cross π) = P(N > 0.1σ) ≈ 0.46, so both sides occur.
  EXPECT_GT(above, 500);
  EXPECT_GT(below, 500);
}

TEST(Imu, SameSeedGivesTheSameReadings) {
  ImuNoise noise;
  noise.depth.stddev = 0.01;
  noise.yaw.stddev = 0.02;
  noise.q = {0.001, 0.005};
  const Quat q = axis_angle(0.5, Vec3::UnitZ());
  auto run = [&](unsigned seed) {
    Rng rng(seed);
    std::vector<double> out;
    for (int k = 0; k < 100; ++k) {
      const ImuReading m = read_imu(Vec3(0, 0, -1), q, Vec3(0, 0.1, 0), noise, rng);
      out.insert(out.end(), {m.depth, m.roll, m.pitch, m.yaw, m.p, m.q, m.r});
    }
    return out;
  };
  EXPECT_EQ(run(42), run(42));  // bit for bit
  EXPECT_NE(run(42), run(43));
}

}  // namespace
}  // namespace snookie::control
