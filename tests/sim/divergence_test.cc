// A run whose state leaves the finite or the plausible ends as diverged, saying when and why.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "sim/step.h"
#include "world/world_file.h"

namespace snookie::sim {
namespace {

model::Model load(const std::string& yaml) {
  return world::load_world_string(yaml, "<test>", SNOOKIE_WORLDS_DIR);
}

// The time the message names ("diverged at t = 0.123000 s: ..."), or NaN when it names none.
double time_in(const std::string& message) {
  const size_t at = message.find("t = ");
  if (at == std::string::npos) return NAN;
  double t = NAN;
  char unit = 0;
  // std::regex is avoided: gcc 12 warns falsely inside it under the sanitizer build.
  if (std::sscanf(message.c_str() + at, "t = %lf %c", &t, &unit) != 2 || unit != 's') return NAN;
  return t;
}

void expect_diverged(const Data& d, const std::string& quantity) {
  EXPECT_EQ(d.outcome.result, Result::kDiverged);
  EXPECT_STREQ(result_name(d.outcome.result), "diverged");
  EXPECT_TRUE(d.done);
  EXPECT_NE(d.outcome.diverged_reason.find(quantity), std::string::npos)
      << d.outcome.diverged_reason;
  // The message's time is the time of the state that failed the check (printed to 1 µs).
  EXPECT_NEAR(time_in(d.outcome.diverged_reason), d.t, 1e-6) << d.outcome.diverged_reason;
}

// Full thrust from rest with a low speed limit. The speed follows V_T tanh(t/τ) (see
// Step.TerminalSurgeSpeedUnderFullThrust), so the limit is crossed at t* = τ atanh(V_max/V_T).
TEST(Divergence, SpeedLimitEndsTheRunWhenCrossed) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5]}
simulation: {dt: 0.001, duration: 10, limits: {max_speed: 0.2}}
schedule:
  - {t: 0, thrusters: [7, 7, 7, 7, 0, 0]}
)");
  Data d = make_data(m);
  run(m, d);
  expect_diverged(d, "speed");
  EXPECT_NE(d.outcome.diverged_reason.find("limit 0.2 m/s"), std::string::npos)
      << d.outcome.diverged_reason;
  // F = 4 × 7 N and k = ½ρ c_fd A_f with the paper's numbers (§II, §V-C).
  const double f = 28, k = 0.5 * 1000 * 0.3 * std::numbers::pi * 0.125 * 0.125;
  const double tau = m.vehicle.mu(0, 0) / std::sqrt(f * k), v_t = std::sqrt(f / k);
  const double t_cross = tau * std::atanh(0.2 / v_t);
  // The check runs after each step: the first step ending beyond t*, within the Euler lag
  // (≈1e-4 m/s, i.e. 0.1 ms at 0.8 m/s²) and one step.
  EXPECT_GE(d.t, t_cross - 2e-4);
  EXPECT_LE(d.t, t_cross + m.sim.dt + 2e-4);
  EXPECT_GT(d.v_B.norm(), 0.2);
  EXPECT_LT(d.t, 1.0);  // the run stopped long before its 10 s
}

// A roll couple from the two vertical thrusters, no net force: pure roll with Ω̇ = M/μ44
// (Ω ∥ μΩ, so no Kirchhoff term; the hull centre is at G, so no drag). The rate limit
// 1 rad/s is crossed at t* = μ44/M.
TEST(Divergence, RateLimitEndsTheRunWhenCrossed) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5]}
simulation: {dt: 0.001, duration: 10, limits: {max_rate: 1}}
schedule:
  - {t: 0, thrusters: [0, 0, 0, 0, 7, -7]}
)");
  Data d = make_data(m);
  run(m, d);
  expect_diverged(d, "angular rate");
  const double moment = m.vehicle.thruster_matrix(3, 4) * 7 - m.vehicle.thruster_matrix(3, 5) * 7;
  const double t_cross = m.vehicle.mu(3, 3) / moment;
  // Euler is exact for a constant acceleration: the first step ending after t*.
  EXPECT_GE(d.t, t_cross - 1e-9);
  EXPECT_LE(d.t, t_cross + m.sim.dt + 1e-9);
  EXPECT_NEAR(d.w_B.x(), moment / m.vehicle.mu(3, 3) * d.t, 1e-9);
}

// Coasting at 1 m/s without drag from the origin: the distance limit 0.5 m is passed at 0.5 s.
TEST(Divergence, DistanceLimitEndsTheRunWhenCrossed) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml, overrides: {drag: {c_forward: 0, c_side: 0}}}
start: {position: [0, 0, 0], velocity: [1, 0, 0]}
simulation: {dt: 0.001, duration: 10, limits: {max_distance: 0.5}}
)");
  Data d = make_data(m);
  run(m, d);
  expect_diverged(d, "distance from the origin");
  EXPECT_GE(d.t, 0.5 - 1e-9);
  EXPECT_LE(d.t, 0.5 + m.sim.dt + 1e-9);
}

// A NaN written into the state between steps poisons the next step's wrench and, through it,
// Bullet's state: the run ends at that step instead of integrating garbage to the end.
TEST(Divergence, NanInjectedIntoTheVelocityEndsTheRun) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5], velocity: [0.1, 0, 0]}
simulation: {dt: 0.001, duration: 1}
schedule:
  - {t: 0, surge: 2}
)");
  for (int component : {0, 1, 2, 3, 4, 5}) {
    SCOPED_TRACE(component);
    Data d = make_data(m);
    for (int k = 0; k < 100; ++k) step(m, d);
    ASSERT_EQ(d.outcome.result, Result::kOk);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (component < 3) {
      d.v_B[component] = nan;
    } else {
      d.w_B[component - 3] = nan;
    }
    run(m, d);
    expect_diverged(d, "is not finite");
    EXPECT_EQ(d.step_count, 101);
    EXPECT_NEAR(d.t, 0.101, 1e-12);
    EXPECT_NE(d.outcome.diverged_reason.find("t = 0.101000 s"), std::string::npos)
        << d.outcome.diverged_reason;
  }
}

// A healthy run is not stopped: the default limits are far from Snookie's envelope.
TEST(Divergence, DefaultLimitsLetAnOrdinaryRunFinish) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5]}
simulation: {dt: 0.001, duration: 2}
schedule:
  - {t: 0, thrusters: [7, 7, 7, 7, 7, -7]}
)");
  Data d = make_data(m);
  run(m, d);
  EXPECT_EQ(d.outcome.result, Result::kOk) << d.outcome.diverged_reason;
  EXPECT_TRUE(d.outcome.diverged_reason.empty());
  EXPECT_NEAR(d.t, 2.0, 1e-9);
}

}  // namespace
}  // namespace snookie::sim
