#include "control/pd.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>

namespace snookie::control {
namespace {

// Multiples of 2π are rounded; a few ulps of 2π·n for |n| <= 20.
constexpr double kAngleTol = 1e-12;

TEST(WrapAngle, MapsIntoTheHalfOpenInterval) {
  EXPECT_EQ(wrap_angle(0.0), 0.0);
  EXPECT_EQ(wrap_angle(M_PI), M_PI);
  EXPECT_EQ(wrap_angle(-M_PI), M_PI) << "the lower end -π belongs to +π";
  EXPECT_NEAR(wrap_angle(1.5 * M_PI), -0.5 * M_PI, kAngleTol);
  EXPECT_NEAR(wrap_angle(-1.5 * M_PI), 0.5 * M_PI, kAngleTol);
  EXPECT_NEAR(wrap_angle(2 * M_PI), 0.0, kAngleTol);
  EXPECT_NEAR(wrap_angle(3 * M_PI), M_PI, kAngleTol);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2 * M_PI, kAngleTol);
  EXPECT_NEAR(wrap_angle(100.0), 100.0 - 32 * M_PI, kAngleTol);  // 100/2π = 15.9 -> n = 16
  EXPECT_NEAR(wrap_angle(-100.0), -100.0 + 32 * M_PI, kAngleTol);
  for (double a = -20.0; a <= 20.0; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_GT(w, -M_PI) << a;
    EXPECT_LE(w, M_PI) << a;
    const double turns = (a - w) / (2 * M_PI);  // a whole number of turns removed
    EXPECT_NEAR(turns, std::round(turns), 1e-12) << a;
  }
}

TEST(HeadingError, CrossingPlusMinusPiTakesTheShortWay) {
  const double deg = M_PI / 180;
  // Desired 179°, at -179°: 2° clockwise (negative), not 358° counter-clockwise.
  EXPECT_NEAR(heading_error(179 * deg, -179 * deg), -2 * deg, kAngleTol);
  EXPECT_NEAR(heading_error(-179 * deg, 179 * deg), 2 * deg, kAngleTol);
  EXPECT_NEAR(heading_error(10 * deg, 350 * deg), 20 * deg, kAngleTol);
  EXPECT_NEAR(heading_error(350 * deg, 10 * deg), -20 * deg, kAngleTol);
  EXPECT_NEAR(heading_error(0.3, 0.1), 0.2, kAngleTol);              // no wrap needed
  EXPECT_NEAR(heading_error(M_PI / 2, -M_PI / 2), M_PI, kAngleTol);  // exactly opposite
  // Headings that differ by whole turns are the same heading.
  EXPECT_NEAR(heading_error(0.4 + 4 * M_PI, 0.4), 0.0, kAngleTol);
}

TEST(Pd, ProportionalPlusDerivativeWithSymmetricSaturation) {
  const PdGains g{3.0, 0.5, 2.0};
  EXPECT_DOUBLE_EQ(pd(0.2, 0.4, g), 3.0 * 0.2 + 0.5 * 0.4);
  EXPECT_DOUBLE_EQ(pd(-0.1, 0.2, g), -0.3 + 0.1);
  EXPECT_EQ(pd(5.0, 0.0, g), 2.0);
  EXPECT_EQ(pd(-5.0, 0.0, g), -2.0);
  EXPECT_EQ(pd(0.0, -10.0, g), -2.0);
  // Default limit: none.
  EXPECT_DOUBLE_EQ(pd(1e6, 0.0, PdGains{3.0, 0.0}), 3e6);
  EXPECT_EQ(pd(0.0, 0.0, PdGains{}), 0.0);
}

// Classical RK4 for the closed loop of a double integrator, state (x, ẋ).
using State = std::array<double, 2>;
State rk4_step(const State& s, double dt, const std::function<State(const State&)>& f) {
  auto add = [](const State& a, const State& b, double h) {
    return State{a[0] + h * b[0], a[1] + h * b[1]};
  };
  const State k1 = f(s);
  const State k2 = f(add(s, k1, dt / 2));
  const State k3 = f(add(s, k2, dt / 2));
  const State k4 = f(add(s, k3, dt));
  return State{s[0] + dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
               s[1] + dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])};
}

TEST(Pd, StepResponseOfAMassMatchesTheSecondOrderClosedForm) {
  // Depth step of a 32 kg body (Snookie's mass, §V-A), m ẍ = u, derivative on the measurement:
  // m ẍ + kd ẋ + kp x = kp x_d, so ωn = √(kp/m), ζ = kd/(2√(kp m)) and no zero in the loop.
  const double m = 32.0;    // [kg]
  const double kp = 128.0;  // [N/m] -> ωn = 2 rad/s
  const double kd = 64.0;   // [N s/m] -> ζ = 0.5, underdamped
  const double x_d = 0.5;   // set-point step [m]
  const PdGains g{kp, kd};
  const double wn = std::sqrt(kp / m);
  const double zeta = kd / (2 * std::sqrt(kp * m));
  ASSERT_NEAR(wn, 2.0, 1e-15);
  ASSERT_NEAR(zeta, 0.5, 1e-15);
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  const double overshoot_cf = std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta));
  const double settling_rule = 4 / (zeta * wn);
  // The 2% envelope time: e^{-ζωn t}/√(1-ζ²) = 0.02. The response stays inside the envelope
  // and touches it once per half damped period, so the true settling time lies in
  // [t_env - π/ωd, t_env].
  const double t_env = -std::log(0.02 * std::sqrt(1 - zeta * zeta)) / (zeta * wn);

  auto closed_loop = [&](const State& s) {
    const double u = pd(x_d - s[0], -s[1], g);
    return State{s[1], u / m};
  };
  // Exact response from rest: x/x_d = 1 - e^{-ζωn t}(cos ωd t + ζ/√(1-ζ²) sin ωd t).
  auto exact = [&](double t) {
    return x_d *
           (1 - std::exp(-zeta * wn * t) *
                    (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
  };

  const double dt = 1e-3, t_end = 12.0;  // 3x the settling time
  State s{0.0, 0.0};
  double peak = 0, t_settle = 0, max_dev = 0;
  double prev_err = 1.0;  // |x - x_d| / x_d at the previous sample
  for (int k = 1; k * dt <= t_end + 1e-12; ++k) {
    s = rk4_step(s, dt, closed_loop);
    const double t = k * dt;
    peak = std::max(peak, s[0]);
    max_dev = std::max(max_dev, std::abs(s[0] - exact(t)));
    const double err = std::abs(s[0] - x_d) / x_d;
    // Last exit from the 2% band, interpolated between the samples.
    if (prev_err > 0.02 && err <= 0.02) t_settle = t - dt * (0.02 - err) / (prev_err - err);
    if (err > 0.02) t_settle = t;
    prev_err = err;
  }
  const double overshoot = (peak - x_d) / x_d;
  std::printf(
      "zeta %.3f wn %.3f rad/s: overshoot sim %.6f closed form %.6f; 2%% settling sim "
      "%.4f s, 4/(zeta wn) %.4f s, envelope bracket [%.4f, %.4f] s\n",
      zeta, wn, overshoot, overshoot_cf, t_settle, settling_rule, t_env - M_PI / wd, t_env);

  // RK4 at ωn·dt = 2e-3 has a global error ~ (ωn dt)⁴ x_d: far below 1e-9 m.
  EXPECT_LT(max_dev, 1e-9);
  // The peak is sampled every 1 ms near a maximum where x - x_peak ~ ½ ẍ δt² < 1e-6 x_d.
  EXPECT_NEAR(overshoot, overshoot_cf, 1e-5);
  // The settling time is a crossing time, interpolated between 1 ms samples.
  EXPECT_GE(t_settle, t_env - M_PI / wd - dt);
  EXPECT_LE(t_settle, t_env + dt);
  // 4/(ζωn) is the rule of thumb (it drops √(1-ζ²) and rounds -ln 0.02 = 3.91 up); at ζ = 0.5
  // the true time is within a few per cent of it.
  EXPECT_NEAR(t_settle, settling_rule, 0.05 * settling_rule);
}

TEST(Pd, YawLoopAcrossPiTurnsTheShortWayWithinItsTorqueLimit) {
  // 1-DOF rotation I θ̈ = u with the heading wrapped for the error and rate feedback on the
  // measurement; θ is integrated unwrapped. From 3.0 rad to -3.0 rad the short way is +0.283 rad
  // through π; the long way would be -6 rad.
  const double inertia = 1.5;      // [kg m²]
  const PdGains g{6.0, 4.2, 0.3};  // ωn = 2 rad/s, ζ = 0.7, |u| <= 0.3 N m
  const double desired = -3.0, start = 3.0;
  double max_u = 0;
  auto closed_loop = [&](const State& s) {
    const double u = pd(heading_error(desired, s[0]), -s[1], g);
    max_u = std::max(max_u, std::abs(u));
    return State{s[1], u / inertia};
  };
  State s{start, 0.0};
  double lowest = start;
  const double dt = 1e-3;
  for (int k = 0; k < 10000; ++k) {  // 10 s
    s = rk4_step(s, dt, closed_loop);
    lowest = std::min(lowest, s[0]);
  }
  EXPECT_GE(lowest, start - 1e-12) << "never turned the long way";
  EXPECT_NEAR(s[0], desired + 2 * M_PI, 1e-3);  // settled after 10 s at ζωn = 1.4/s: e^-14
  EXPECT_NEAR(wrap_angle(s[0]), desired, 1e-3);
  EXPECT_LE(max_u, g.limit);
  EXPECT_EQ(max_u, g.limit) << "kp·0.283 rad = 1.7 N m: the start must saturate";
}

}  // namespace
}  // namespace snookie::control
