#include "control/autopilot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace snookie::control {
namespace {

constexpr double kPi = std::numbers::pi;
// One multiply-add per term in double: a few ulps of outputs of order 1-10.
constexpr double kTol = 1e-12;
constexpr double kDt = 0.01;  // one 100 Hz tick [s]

// Gains without saturation, so that each output is the plain PD sum.
AutopilotGains unlimited() {
  AutopilotGains g;
  for (PdGains* p : {&g.roll, &g.pitch, &g.yaw, &g.depth, &g.speed}) {
    p->limit = std::numeric_limits<double>::infinity();
  }
  g.speed.kd = 3.0;  // exercise the speed derivative too
  return g;
}

TEST(Autopilot, DeeperSetPointPushesDown) {
  const AutopilotGains g = unlimited();
  SetPoints sp;
  sp.depth = 2.5;
  ImuReading imu;
  imu.depth = 2.0;
  AutopilotState s;
  const math::Vec6 w = autopilot(g, sp, imu, sp.speed, 0, kDt, s);
  // Body z is up: going deeper needs Z < 0, here Z = -kp·(2.5 - 2.0).
  EXPECT_LT(w[2], 0);
  EXPECT_NEAR(w[2], -g.depth.kp * 0.5, kTol);
  // Shallower set point: upwards.
  sp.depth = 1.0;
  AutopilotState s2;
  EXPECT_NEAR(autopilot(g, sp, imu, sp.speed, 0, kDt, s2)[2], g.depth.kp * 1.0, kTol);
}

TEST(Autopilot, YawAndPitchErrorsGiveMomentsOfTheirSign) {
  const AutopilotGains g = unlimited();
  SetPoints sp;
  sp.bearing = 0.3;
  sp.pitch = -0.1;
  ImuReading imu;  // level, heading 0
  AutopilotState s;
  const math::Vec6 w = autopilot(g, sp, imu, sp.speed, 0, kDt, s);
  // Positive yaw error (turn counter-clockwise) -> positive yaw moment N = kp·0.3.
  EXPECT_NEAR(w[5], g.yaw.kp * 0.3, kTol);
  EXPECT_NEAR(w[4], g.pitch.kp * -0.1, kTol);
  // Across ±π the shortest way: desired 170°, at -170° is -20°, a negative moment.
  sp.bearing = 170 * kPi / 180;
  imu.yaw = -170 * kPi / 180;
  AutopilotState s2;
  EXPECT_NEAR(autopilot(g, sp, imu, sp.speed, 0, kDt, s2)[5], g.yaw.kp * (-20 * kPi / 180), 1e-12);
}

TEST(Autopilot, RollAndRatesAreOpposed) {
  const AutopilotGains g = unlimited();
  SetPoints sp;
  ImuReading imu;
  imu.roll = 0.2;
  imu.p = 0.5;
  imu.q = -0.4;
  imu.r = 0.7;
  AutopilotState s;
  const math::Vec6 w = autopilot(g, sp, imu, sp.speed, 0, kDt, s);
  // Roll moment opposes the roll and its rate: K = -kp·φ - kd·p.
  EXPECT_NEAR(w[3], -g.roll.kp * 0.2 - g.roll.kd * 0.5, kTol);
  EXPECT_LT(w[3], 0);
  // The body rates damp pitch and yaw at the first tick already (they are measured).
  EXPECT_NEAR(w[4], -g.pitch.kd * -0.4, kTol);
  EXPECT_NEAR(w[5], -g.yaw.kd * 0.7, kTol);
  EXPECT_EQ(w[1], 0.0) << "Snookie has no sway actuator: no sway is asked for";
}

TEST(Autopilot, SpeedBelowSetPointAddsExactDragFeedForward) {
  AutopilotGains g = unlimited();
  g.speed.kd = 0;
  SetPoints sp;
  sp.speed = 0.3;
  ImuReading imu;
  // ½ρ c_fd A_f for ρ = 1000, c_fd = 0.3, A_f = π·0.125² [N s²/m²].
  const double k = 0.5 * 1000 * 0.3 * kPi * 0.125 * 0.125;
  AutopilotState s;
  const math::Vec6 w = autopilot(g, sp, imu, 0.1, k, kDt, s);
  EXPECT_NEAR(w[0], k * 0.3 * 0.3 + g.speed.kp * (0.3 - 0.1), kTol);
  EXPECT_GT(w[0], 0);
  // At the set point the surge force is the drag k·V_d|V_d| alone, so steady cruise holds.
  AutopilotState s2;
  EXPECT_NEAR(autopilot(g, sp, imu, 0.3, k, kDt, s2)[0], k * 0.09, kTol);
  // Backwards set point: the feed-forward keeps the sign of V_d (V_d|V_d|, not V_d²).
  sp.speed = -0.2;
  AutopilotState s3;
  EXPECT_NEAR(autopilot(g, sp, imu, -0.2, k, kDt, s3)[0], -k * 0.04, kTol);
}

TEST(Autopilot, FirstTickHasNoDifferenceRates) {
  const AutopilotGains g = unlimited();
  SetPoints sp;
  sp.depth = 3;
  sp.speed = 0.5;
  ImuReading imu;
  imu.depth = 1;
  AutopilotState s;
  ASSERT_TRUE(std::isnan(s.last_depth));
  const math::Vec6 w = autopilot(g, sp, imu, 0.2, 0, kDt, s);
  // Only the P terms: no derivative from the NaN "previous" values.
  EXPECT_NEAR(w[2], -g.depth.kp * 2, kTol);
  EXPECT_NEAR(w[0], g.speed.kp * 0.3, kTol);
  EXPECT_EQ(s.last_depth, 1.0);
  EXPECT_EQ(s.last_speed, 0.2);
}

TEST(Autopilot, DerivativeActsOnTheMeasurement) {
  const AutopilotGains g = unlimited();
  SetPoints sp;
  sp.depth = 2;
  sp.speed = 0.1;
  ImuReading imu;
  imu.depth = 2;
  AutopilotState s;
  (void)autopilot(g, sp, imu, 0.1, 0, kDt, s);
  // Second tick: the depth grew 1 cm and the speed 2 mm/s in one tick.
  imu.depth = 2.01;
  AutopilotState before = s;
  const math::Vec6 w = autopilot(g, sp, imu, 0.102, 0, kDt, s);
  const double depth_rate = 0.01 / kDt, accel = 0.002 / kDt;
  EXPECT_NEAR(w[2], -(g.depth.kp * (2 - 2.01) - g.depth.kd * depth_rate), 1e-9);
  EXPECT_NEAR(w[0], g.speed.kp * (0.1 - 0.102) - g.speed.kd * accel, 1e-9);
  // The same measurements with stepped set points: only the P terms change, by kp·Δ.
  SetPoints stepped = sp;
  stepped.depth = 2.5;
  stepped.speed = 0.3;
  const math::Vec6 w2 = autopilot(g, stepped, imu, 0.102, 0, kDt, before);
  EXPECT_NEAR(w2[2] - w[2], -g.depth.kp * 0.5, 1e-9);
  EXPECT_NEAR(w2[0] - w[0], g.speed.kp * 0.2, 1e-9);
}

TEST(Autopilot, OutputsRespectTheLimits) {
  const AutopilotGains g;  // the defaults, all limited
  SetPoints sp;
  sp.depth = 100;
  sp.speed = 10;
  sp.bearing = 3;
  sp.pitch = 1.5;
  ImuReading imu;
  imu.roll = -3;
  AutopilotState s;
  const math::Vec6 w = autopilot(g, sp, imu, 0, 0, kDt, s);
  EXPECT_EQ(w[0], g.speed.limit);  // feed-forward 0 here: the PD term alone saturates
  EXPECT_EQ(w[2], -g.depth.limit);
  EXPECT_EQ(w[3], g.roll.limit);
  EXPECT_EQ(w[4], g.pitch.limit);
  EXPECT_EQ(w[5], g.yaw.limit);
  // The other way, and the feed-forward is added outside the PD limit.
  sp.depth = -100;
  sp.speed = -10;
  sp.bearing = -3;
  sp.pitch = -1.5;
  imu.roll = 3;
  AutopilotState s2;
  const double k = 2.0;
  const math::Vec6 v = autopilot(g, sp, imu, 0, k, kDt, s2);
  EXPECT_EQ(v[0], -k * 100 - g.speed.limit);
  EXPECT_EQ(v[2], g.depth.limit);
  EXPECT_EQ(v[3], -g.roll.limit);
  EXPECT_EQ(v[4], -g.pitch.limit);
  EXPECT_EQ(v[5], -g.yaw.limit);
}

}  // namespace
}  // namespace snookie::control
