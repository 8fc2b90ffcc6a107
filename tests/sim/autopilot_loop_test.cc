// The autopilot of §V-D in closed loop through sim::step (Bullet, hydrodynamics), against the
// linearised PD loops μ ẍ = -kd ẋ - kp (x - x_d) with the gains and virtual masses of the model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "sim/step.h"
#include "world/world_file.h"

namespace snookie::sim {
namespace {

constexpr double kPi = std::numbers::pi;

std::string str(double x) {
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

model::Model load(const std::string& yaml) {
  return world::load_world_string(yaml, "<test>", SNOOKIE_WORLDS_DIR);
}

// The second-order loop μ ẍ + kd ẋ + kp x = kp x_d, x(0) = 0, x_d = 1 (no zero: the derivative
// acts on the measurement).
struct SecondOrder {
  double zeta, wn;
  SecondOrder(double mu, double kp, double kd)
      : zeta(kd / (2 * std::sqrt(kp * mu))), wn(std::sqrt(kp / mu)) {}
  double wd() const { return wn * std::sqrt(1 - zeta * zeta); }
  // Fractional overshoot exp(-πζ/√(1-ζ²)).
  double overshoot() const { return std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta)); }
  double response(double t) const {
    const double s = std::sqrt(1 - zeta * zeta);
    return 1 - std::exp(-zeta * wn * t) * (std::cos(wd() * t) + zeta / s * std::sin(wd() * t));
  }
  // Peak rate of the unit step response, at ωd t = acos ζ.
  double peak_rate() const {
    const double t = std::acos(zeta) / wd();
    return wn / std::sqrt(1 - zeta * zeta) * std::exp(-zeta * wn * t) * std::sin(wd() * t);
  }
  // The last time |x - 1| > band, from the closed-form response (scan at 0.1 ms).
  double settling(double band) const {
    double last = 0;
    for (double t = 0; t < 20 / (zeta * wn); t += 1e-4) {
      if (std::abs(response(t) - 1) > band) last = t;
    }
    return last;
  }
  // ∫|h| dt of the impulse response h = e^{-ζωn t} sin(ωd t)/(μ ωd), times kp: the worst-case
  // gain from a bounded disturbance force to the deviation, in units of 1/kp.
  double l1_gain_times_kp() const {
    double sum = 0;
    const double dt = 1e-4;
    for (double t = 0; t < 30 / (zeta * wn); t += dt) {
      sum += std::exp(-zeta * wn * t) * std::abs(std::sin(wd() * t)) * dt;
    }
    return sum * wn * wn / wd();  // kp/μ = ωn²
  }
};

// Overshoot (fraction of the step) and 2% settling time of a sampled response.
struct Measured {
  double overshoot = 0, settling = 0;
};
Measured measure(const std::vector<double>& t, const std::vector<double>& x, double x0, double xd) {
  Measured r;
  const double step = xd - x0;
  double peak = x0;
  for (size_t i = 0; i < x.size(); ++i) {
    peak = step > 0 ? std::max(peak, x[i]) : std::min(peak, x[i]);
    if (std::abs(x[i] - xd) > 0.02 * std::abs(step)) r.settling = t[i];
  }
  r.overshoot = (peak - xd) / step;
  return r;
}

// ---------------------------------------------------------------------------------------------
// Depth step: 2 m -> 2.5 m at cruise 0.1 m/s, level, heading 0.
TEST(AutopilotLoop, DepthStepMatchesTheLinearisedLoop) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}
mission: {speed: 0.1, depth: 2.5, bearing_deg: 0, pitch_deg: 0, control_rate_hz: 100}
simulation: {duration: 25, dt: 0.001}
output: {record_interval: 25}
)");
  const control::PdGains& g = m.vehicle.params.autopilot.depth;
  const double mu33 = m.vehicle.mu(2, 2);
  const SecondOrder lin(mu33, g.kp, g.kd);
  Data d = make_data(m);
  std::vector<double> ts, zs;
  double max_rate = 0, max_pitch = 0;
  while (d.step_count < 25000) {
    step(m, d);
    ASSERT_EQ(d.outcome.result, Result::kOk) << d.outcome.diverged_reason;
    ts.push_back(d.t);
    zs.push_back(-d.p_WB.z());
    max_rate = std::max(max_rate, std::abs(d.v_B.z()));
    max_pitch = std::max(max_pitch, std::abs(math::rpy_from_quat(d.q_WB).y()));
  }
  const Measured r = measure(ts, zs, 2.0, 2.5);
  const double os_lin = lin.overshoot(), ts_lin = lin.settling(0.02);
  // Quadratic side drag F = -k_s |ż| ż, k_s = ½ρ c_sd A_s with A_s = πa² + 2a(L - 2a) (eq 16),
  // is at most a linear damping k_s·ż_max; ż_max <= the linear loop's peak rate (drag only slows).
  const model::VehicleParams& p = m.vehicle.params;
  const double a = p.radius, L = p.length;
  const double k_side = 0.5 * m.water.density * p.c_side * (kPi * a * a + 2 * a * (L - 2 * a));
  const double rate_bound = 0.5 * lin.peak_rate();
  const SecondOrder damped(mu33, g.kp, g.kd + k_side * rate_bound);
  const double os_damped = damped.overshoot(), ts_damped = damped.settling(0.02);
  // Bounds: the drag can only add damping, between none (ζ) and k_s·ż_max (ζ_hi); 10% more
  // either way for the 10 ms hold and difference (≈0.4° of phase at ωn) and the pitch coupling
  // (the Munk pitch moment of u·ż tilts the hull by up to ~6°, so u·sinθ adds to ż).
  EXPECT_LE(max_rate, rate_bound * 1.05);  // the premise of the damping bound
  EXPECT_GT(r.overshoot, 0.9 * os_damped);
  EXPECT_LT(r.overshoot, 1.1 * os_lin);
  EXPECT_GT(r.settling, 0.9 * std::min(ts_lin, ts_damped));
  EXPECT_LT(r.settling, 1.1 * std::max(ts_lin, ts_damped));
  // Settled at the end: the P loop has no steady error (neutral buoyancy, no depth force).
  EXPECT_NEAR(zs.back(), 2.5, 0.02 * 0.5);
  RecordProperty("zeta", str(lin.zeta));
  RecordProperty("overshoot_linear", str(os_lin));
  RecordProperty("overshoot_drag_bound", str(os_damped));
  RecordProperty("overshoot_measured", str(r.overshoot));
  RecordProperty("settling_linear_s", str(ts_lin));
  RecordProperty("settling_drag_bound_s", str(ts_damped));
  RecordProperty("settling_measured_s", str(r.settling));
  RecordProperty("max_pitch_rad", str(max_pitch));
  std::printf("depth: os %.4f (bounds %.4f..%.4f) ts2%% %.2f s (%.2f..%.2f s)\n", r.overshoot,
              os_damped, os_lin, r.settling, ts_lin, ts_damped);
}

// Heading step: 0 -> 90° at cruise 0.1 m/s, depth held.
TEST(AutopilotLoop, HeadingStepMatchesTheLinearisedLoop) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}
mission: {speed: 0.1, depth: 2, bearing_deg: 90, control_rate_hz: 100}
simulation: {duration: 20, dt: 0.001}
output: {record_interval: 20}
)");
  const control::PdGains& g = m.vehicle.params.autopilot.yaw;
  const double mu66 = m.vehicle.mu(5, 5);
  const SecondOrder lin(mu66, g.kp, g.kd);
  const double u = 0.1;
  const double munk_k = u * u * (m.vehicle.mu(1, 1) - m.vehicle.mu(0, 0));
  Data d = make_data(m);
  std::vector<double> ts, ys;
  double max_v = 0, max_munk = 0, max_n = 0;
  while (d.step_count < 20000) {
    step(m, d);
    ASSERT_EQ(d.outcome.result, Result::kOk) << d.outcome.diverged_reason;
    ts.push_back(d.t);
    ys.push_back(math::rpy_from_quat(d.q_WB).z());
    max_v = std::max(max_v, std::abs(d.v_B.y()));
    max_munk = std::max(
        max_munk, std::abs((m.vehicle.mu(1, 1) - m.vehicle.mu(0, 0)) * d.v_B.x() * d.v_B.y()));
    max_n = std::max(max_n, std::abs(d.desired_wrench[5]));
  }
  const Measured r = measure(ts, ys, 0, kPi / 2);
  // Munk moment N = -(μ22 - μ11) u v (Kirchhoff, v × P): while turning left the sway the turn
  // induces, μ22 v̇ = -μ11 u r (drag only shrinks it), is negative, so N >= 0 pushes the turn on;
  // linearised about straight motion it is a negative stiffness K = u²(μ22 - μ11).
  // Bound: |v| <= (μ11/μ22) u Δψ_max, so |N| <= D = (μ22 - μ11) u² (μ11/μ22) (π/2)(1 + OS);
  // the extra deviation is at most D·∫|h| = D·l1/kp.
  const double mu11 = m.vehicle.mu(0, 0), mu22 = m.vehicle.mu(1, 1);
  const double os_lin = lin.overshoot();
  const double v_bound = mu11 / mu22 * u * (kPi / 2) * (1 + 2 * os_lin);
  const double d_max = (mu22 - mu11) * u * v_bound;
  const double extra = d_max * lin.l1_gain_times_kp() / g.kp / (kPi / 2);
  EXPECT_LE(max_v, v_bound);
  EXPECT_LE(max_munk, d_max);
  EXPECT_LE(max_n, g.limit) << "the mixer input respects the yaw limit";
  EXPECT_EQ(max_n, g.limit) << "kp·π/2 > limit: the yaw moment saturates at first";
  // Lower: the push is >= 0 up to the peak; 10% for the brief saturation and the 10 ms delays.
  EXPECT_GT(r.overshoot, 0.9 * os_lin);
  EXPECT_LT(r.overshoot, os_lin + extra + 0.1 * os_lin);
  // The Munk bias decays only with the quadratic sway drag, so the heading does not enter the
  // 2% band (closed form 5.4 s) within 20 s; at the end the loop is quasi-static,
  // kp e = kd r + (μ22 - μ11) u v, up to μ66 ṙ (|ṙ| < 1e-3 rad/s² here: 2e-3 rad).
  const double e_end = kPi / 2 - ys.back();
  const double e_static = (g.kd * d.w_B.z() + (mu22 - mu11) * d.v_B.x() * d.v_B.y()) / g.kp;
  EXPECT_NEAR(e_end, e_static, 2e-3);
  RecordProperty("zeta", str(lin.zeta));
  RecordProperty("munk_stiffness_Nm_rad", str(munk_k));
  RecordProperty("overshoot_linear", str(os_lin));
  RecordProperty("overshoot_upper_bound", str(os_lin + extra + 0.1 * os_lin));
  RecordProperty("overshoot_measured", str(r.overshoot));
  RecordProperty("settling_linear_s", str(lin.settling(0.02)));
  RecordProperty("settling_measured_s", str(r.settling));
  RecordProperty("final_error_rad", str(e_end));
  std::printf(
      "yaw: os %.4f (linear %.4f, upper %.4f) ts2%% %.2f s (linear %.2f s) e_end %.5f"
      " static %.5f\n",
      r.overshoot, os_lin, os_lin + extra + 0.1 * os_lin, r.settling, lin.settling(0.02), e_end,
      e_static);
}

// The controller runs every round(1/(rate·dt)) steps and holds the thrust in between.
void expect_ticks_every(double rate_hz, long steps_per_tick) {
  SCOPED_TRACE(rate_hz);
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], velocity: [0.05, 0, 0]}
mission: {speed: 0.1, depth: 2.5, bearing_deg: 20, control_rate_hz: )" +
                              str(rate_hz) + R"(}
simulation: {duration: 1, dt: 0.001}
)");
  Data d = make_data(m);
  long changes = 0;
  double first_depth = 0;
  while (d.step_count < 600) {
    const long k = d.step_count;  // the step about to run; the controller sees step_count == k
    const Eigen::VectorXd before = d.thrust;
    step(m, d);
    const bool tick = k % steps_per_tick == 0;
    // Depth, heading and speed all move, so every tick gives new forces; none between ticks.
    if (tick) {
      EXPECT_NE(d.thrust, before) << "step " << k;
      ++changes;
    } else {
      EXPECT_EQ(d.thrust, before) << "step " << k;
    }
    if (k == 0) first_depth = d.imu.depth;
    if (k == steps_per_tick) {
      // Second tick: the depth rate is the difference over the real interval steps·dt.
      const control::PdGains& g = m.vehicle.params.autopilot.depth;
      const double rate = (d.imu.depth - first_depth) / (steps_per_tick * m.sim.dt);
      EXPECT_NEAR(d.desired_wrench[2], -(g.kp * (2.5 - d.imu.depth) - g.kd * rate), 1e-9);
    }
  }
  EXPECT_EQ(changes, (600 + steps_per_tick - 1) / steps_per_tick);
}

TEST(AutopilotLoop, RunsAtItsRateAndHoldsTheThrust) {
  expect_ticks_every(100, 10);
  expect_ticks_every(50, 20);
  expect_ticks_every(30, 33);  // 33.3 steps rounded: the D term divides by 33 ms, not 1/30 s
}

// Timed set-point changes apply at the first tick at or after their time, and only the fields
// they name.
TEST(AutopilotLoop, SetPointChangesTakeEffectAtTheirTimes) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}
mission:
  speed: 0.1
  depth: 2
  bearing_deg: 0
  control_rate_hz: 100
  changes:
    - {t: 0.2, depth: 2.5}
    - {t: 0.255, bearing_deg: 45, speed: 0.2}
simulation: {duration: 1, dt: 0.001}
)");
  Data d = make_data(m);
  auto run_until = [&](long step_count) {
    while (d.step_count < step_count) step(m, d);
  };
  run_until(200);  // the tick at t = 0.2 has not run yet
  EXPECT_EQ(d.set_points.depth, 2.0);
  step(m, d);  // the tick at step 200, t = 0.2
  EXPECT_EQ(d.set_points.depth, 2.5);
  EXPECT_EQ(d.set_points.speed, 0.1);
  EXPECT_EQ(d.set_points.bearing, 0.0);
  // 0.255 s falls between ticks: the tick at 0.26 s applies it, not the one at 0.25 s.
  run_until(251);
  EXPECT_EQ(d.set_points.bearing, 0.0);
  EXPECT_EQ(d.set_points.speed, 0.1);
  run_until(261);
  EXPECT_NEAR(d.set_points.bearing, kPi / 4, 1e-15);
  EXPECT_EQ(d.set_points.speed, 0.2);
  EXPECT_EQ(d.set_points.depth, 2.5);
  EXPECT_EQ(d.next_change, 2U);
}

// Cruise from rest: μ11 u̇ = k V_d|V_d| + kp (V_d - u) - k u|u| has its only fixed point at
// u = V_d (the feed-forward cancels the drag), reached with the time constant
// μ11/(kp + 2kV_d) = 0.68 s. Without the feed-forward the P loop would settle
// k V_d²/kp = 1.5e-3 m/s low.
TEST(AutopilotLoop, CruiseSpeedSettlesAtTheSetPoint) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2]}
mission: {speed: 0.1, depth: 2, bearing_deg: 0, control_rate_hz: 100}
simulation: {duration: 12, dt: 0.001}
output: {record_interval: 12}
)");
  Data d = make_data(m);
  while (d.step_count < 12000) {
    step(m, d);
    ASSERT_EQ(d.outcome.result, Result::kOk) << d.outcome.diverged_reason;
  }
  const double k = 0.5 * m.water.density * m.vehicle.params.c_forward * kPi *
                   m.vehicle.params.radius * m.vehicle.params.radius;
  const double kp = m.vehicle.params.autopilot.speed.kp, vd = 0.1;
  const double tau = m.vehicle.mu(0, 0) / (kp + 2 * k * vd);
  const double offset_without_ff = k * vd * vd / kp;
  // Residual e^{-12/τ}·0.1 m/s ≈ 2e-9 m/s: 1e-6 m/s is far below the 1.5e-3 m/s offset that a
  // missing or wrong feed-forward would leave.
  EXPECT_LT(std::exp(-12 / tau) * vd, 1e-7);
  EXPECT_GT(offset_without_ff, 1e-3);
  EXPECT_NEAR(d.v_B.x(), vd, 1e-6);
  // Level and straight: nothing else moves.
  EXPECT_NEAR(d.v_B.tail<2>().norm(), 0, 1e-9);
  EXPECT_NEAR(-d.p_WB.z(), 2.0, 1e-6);
  RecordProperty("cruise_speed_m_s", str(d.v_B.x()));
}

// A biased depth gauge: the autopilot holds the reading at the set point, so the true depth
// settles one bias short of it. Noise drawn from a seeded generator makes runs reproducible,
// and a different seed a different run.
TEST(AutopilotLoop, ImuBiasAndNoiseFromTheWorldFile) {
  auto make = [](double bias, double stddev_deg, int seed) {
    return load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], heading_deg: 0}
simulation: {duration: 40, dt: 0.001}
output: {record_interval: 1}
mission:
  speed: 0
  depth: 2
  bearing_deg: 0
  imu:
    depth: {bias: )" +
                str(bias) + R"(, stddev: 0}
    yaw_deg: {bias: 0, stddev: )" +
                str(stddev_deg) + R"(}
    seed: )" + std::to_string(seed) +
                "\n");
  };
  const model::Model m = make(0.1, 0, 0);
  EXPECT_DOUBLE_EQ(m.mission.imu_noise.depth.bias, 0.1);
  sim::Data d = sim::make_data(m);
  sim::run(m, d);
  EXPECT_NEAR(-d.p_WB.z(), 1.9, 0.005);

  // The resolved world keeps the error model.
  const model::Model again =
      world::load_world_string(world::resolved_world_yaml(m), "<resolved>", SNOOKIE_WORLDS_DIR);
  EXPECT_DOUBLE_EQ(again.mission.imu_noise.depth.bias, 0.1);

  auto final_yaw = [](const model::Model& mm) {
    sim::Data dd = sim::make_data(mm);
    sim::run(mm, dd);
    return math::rpy_from_quat(dd.q_WB).z();
  };
  const model::Model noisy = make(0, 2.0, 7), same = make(0, 2.0, 7), other = make(0, 2.0, 8);
  EXPECT_DOUBLE_EQ(noisy.mission.imu_noise.yaw.stddev, math::deg_to_rad(2.0));
  const double a = final_yaw(noisy), b = final_yaw(same), c = final_yaw(other);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(a, 0.0);                              // 2° of noise moves the heading
  EXPECT_LT(std::abs(a), math::deg_to_rad(2.0));  // but the PD loop averages it out
}

}  // namespace
}  // namespace snookie::sim
