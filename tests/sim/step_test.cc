#include "sim/step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "world/world_file.h"

namespace snookie::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// Published numbers (§II, §V-A, §V-C): four forward thrusters of 7 N, radius a = 12.5 cm,
// c_fd = 0.3 (a sphere's), water ρ = 1000 kg/m³.
constexpr double kForwardThrust = 4 * 7.0;                // F_tot [N]
constexpr double kRadius = 0.125;                         // a [m]
constexpr double kCForward = 0.3;                         // c_fd [-]
constexpr double kRho = 1000;                             // ρ [kg/m³]
constexpr double kAreaForward = kPi * kRadius * kRadius;  // A_f = πa², eq (15) [m²]
// k = ½ρ c_fd A_f, so that eq (15) reads F_fd = -k |V| V [kg/m].
constexpr double kDragK = 0.5 * kRho * kCForward * kAreaForward;

std::string str(double x) {
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

model::Model load(const std::string& yaml) {
  return world::load_world_string(yaml, "<test>", SNOOKIE_WORLDS_DIR);
}

// Straight surge from rest under full forward thrust: μ11 V̇ = F - k V², whose solution is
// V(t) = V_T tanh(t √(F k) / μ11) with the terminal speed V_T = √(F/k) = √(2F/(ρ c_fd A_f)).
TEST(Step, TerminalSurgeSpeedUnderFullThrust) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5]}
simulation: {dt: 0.001, duration: 20}
output: {record_interval: 0.1}
schedule:
  - {t: 0, thrusters: [7, 7, 7, 7, 0, 0]}
)");
  Data d = make_data(m);
  run(m, d);
  ASSERT_EQ(d.outcome.result, Result::kOk) << d.outcome.diverged_reason;
  ASSERT_NEAR(d.t, 20.0, 1e-9);

  const double v_terminal = std::sqrt(2 * kForwardThrust / (kRho * kCForward * kAreaForward));
  // §V-E: "its maximum speed is faster than 1 m/s according to simulations": the simulated
  // speed at 20 s, against the paper's statement.
  EXPECT_GT(d.v_B.x(), 1.0);
  // At 20 s the tanh is 1 - 1.6e-7 from its limit (3e-7 m/s), and the Euler recursion
  // V += (F - kV²)/μ11·dt has V_T itself as its fixed point: 1e-5 m/s leaves a wide margin.
  EXPECT_NEAR(d.v_B.x(), v_terminal, 1e-5);
  RecordProperty("terminal_speed_m_s", str(d.v_B.x()));
  RecordProperty("terminal_speed_closed_form_m_s", str(v_terminal));
  // The four forward thrusters sit symmetrically: no sway, heave or rotation appears.
  EXPECT_NEAR(d.v_B.tail<2>().norm(), 0, 1e-9);
  EXPECT_NEAR(d.w_B.norm(), 0, 1e-9);

  // The whole speed history follows the tanh. Semi-implicit Euler lags the exact solution by
  // about ½·dt·V̇ (≤ ½·1e-3·0.8 m/s² = 4e-4 m/s); measured max 1.5e-4 m/s, tolerance 1e-3 m/s.
  const double mu11 = m.vehicle.mu(0, 0);
  const double time_scale = mu11 / std::sqrt(kForwardThrust * kDragK);  // [s]
  double worst = 0;
  for (const Sample& s : d.trajectory) {
    const double exact = v_terminal * std::tanh(s.t / time_scale);
    worst = std::max(worst, std::abs(s.v_B.x() - exact));
  }
  EXPECT_LT(worst, 1e-3);
  RecordProperty("max_speed_error_m_s", str(worst));
}

// Stopping from 0.1 m/s under full reverse (§V-E): μ11 V̇ = -F - kV² for V > 0 gives
//   t_stop = μ11/√(F k) · atan(V0 √(k/F)),   d_stop = μ11/(2k) · ln(1 + k V0²/F).
TEST(Step, StoppingTimeAndDistanceUnderFullReverse) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5], velocity: [0.1, 0, 0]}
simulation: {dt: 0.001, duration: 1}
schedule:
  - {t: 0, thrusters: [-7, -7, -7, -7, 0, 0]}
)");
  const double dt = m.sim.dt, v0 = 0.1, f = kForwardThrust;
  const double mu11 = m.vehicle.mu(0, 0);
  const double t_stop = mu11 / std::sqrt(f * kDragK) * std::atan(v0 * std::sqrt(kDragK / f));
  const double d_stop = mu11 / (2 * kDragK) * std::log(1 + kDragK * v0 * v0 / f);

  Data d = make_data(m);
  const double x0 = d.p_WB.x();
  double v_prev = d.v_B.x();
  bool stopped = false;
  while (!d.done && d.t < m.sim.duration) {
    step(m, d);
    if (v_prev > 0 && d.v_B.x() <= 0) {
      stopped = true;
      break;
    }
    v_prev = d.v_B.x();
  }
  ASSERT_TRUE(stopped);
  // The surge velocity changes sign within the step that ends at d.t: one step of tolerance.
  EXPECT_NEAR(d.t, t_stop, dt) << "t_stop = " << t_stop;
  // Within one step the hull moves at most V0·dt; the Euler position sum lags by about ½·V0·dt.
  EXPECT_NEAR(d.p_WB.x() - x0, d_stop, v0 * dt) << "d_stop = " << d_stop;
  RecordProperty("stop_time_s", str(d.t));
  RecordProperty("stop_time_closed_form_s", str(t_stop));
  RecordProperty("stop_distance_closed_form_m", str(d_stop));
  RecordProperty("stop_distance_m", str(d.p_WB.x() - x0));
}

// The trajectory holds the start and then one sample per record interval, each the state of the
// step that ended at that time.
TEST(Step, RecordsTrajectoryAtTheRecordInterval) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5]}
simulation: {dt: 0.001, duration: 2}
output: {record_interval: 0.05}
schedule:
  - {t: 0, thrusters: [7, 7, 7, 7, 0, 0]}
)");
  Data d = make_data(m);
  run(m, d);
  ASSERT_EQ(d.trajectory.size(), 41u);  // t = 0, 0.05, ..., 2.0
  for (size_t k = 0; k < d.trajectory.size(); ++k) {
    const Sample& s = d.trajectory[k];
    EXPECT_NEAR(s.t, 0.05 * static_cast<double>(k), 1e-9) << k;
    // The sampled speed is the tanh of the test above, within the 1e-3 m/s Euler lag.
    const double v_terminal = std::sqrt(kForwardThrust / kDragK);
    const double time_scale = m.vehicle.mu(0, 0) / std::sqrt(kForwardThrust * kDragK);
    EXPECT_NEAR(s.v_B.x(), v_terminal * std::tanh(s.t / time_scale), 1e-3) << s.t;
    // Position is the integral of the speed: x(t) = V_T τ ln cosh(t/τ), within dt·V_T.
    EXPECT_NEAR(s.p_WB.x(), v_terminal * time_scale * std::log(std::cosh(s.t / time_scale)),
                m.sim.dt * v_terminal)
        << s.t;
    // Roll, pitch and yaw stay zero; the recorded thrust is the schedule's (after the start).
    EXPECT_NEAR(s.rpy.norm(), 0, 1e-9);
    if (k > 0) {
      EXPECT_EQ(s.thrust, (Eigen::VectorXd(6) << 7, 7, 7, 7, 0, 0).finished());
    }
  }
  // The last sample is the final state.
  EXPECT_EQ(d.trajectory.back().p_WB, d.p_WB);
  EXPECT_EQ(d.trajectory.back().v_B, d.v_B);
}

TEST(Step, RecordIntervalZeroRecordsEveryStep) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5], velocity: [0.1, 0, 0]}
simulation: {dt: 0.002, duration: 0.1}
output: {record_interval: 0}
)");
  Data d = make_data(m);
  run(m, d);
  ASSERT_EQ(d.trajectory.size(), 51u);  // the start and each of the 50 steps
  for (size_t k = 0; k < d.trajectory.size(); ++k) {
    EXPECT_NEAR(d.trajectory[k].t, 0.002 * static_cast<double>(k), 1e-12) << k;
  }
}

// Step by step, the time advances by dt without summing error, and the schedule switches at
// the piece boundaries.
TEST(Step, TimeAndScheduleFollowTheStepCount) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
simulation: {dt: 0.001, duration: 1}
schedule:
  - {t: 0.25, thrusters: [1, 2, 3, 4, 5, 6]}
  - {t: 0.5, thrusters: [-1, -2, -3, -4, -5, -6]}
)");
  Data d = make_data(m);
  for (long n = 0; n < 1000; ++n) {
    const double t_start = d.t;
    step(m, d);
    ASSERT_EQ(d.step_count, n + 1);
    ASSERT_NEAR(d.t, 0.001 * static_cast<double>(n + 1), 1e-15);
    // The thrust of a step is the piece in force at the step's start time.
    const double sign = t_start < 0.25 - 1e-9 ? 0 : (t_start < 0.5 - 1e-9 ? 1 : -1);
    const Eigen::VectorXd expected = sign * (Eigen::VectorXd(6) << 1, 2, 3, 4, 5, 6).finished();
    ASSERT_EQ(d.thrust, expected) << "t = " << t_start;
  }
}

// Far obstacles cost nothing and change nothing: a forest run gives, bit for bit, the same
// outcome, detections, clearance and path with 10 000 spheres added 200 m away (far outside
// the sensors' range and the hull's reach), which the obstacle index keeps out of every
// stage and out of Bullet.
TEST(Step, TenThousandFarObstaclesChangeNothing) {
  std::string forest =
      "vehicle: {file: vehicles/snookie.yaml}\n"
      "start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}\n"
      "mission: {speed: 0.1, depth: 2, avoidance: {criterion: norm}}\n"
      "simulation: {duration: 30, dt: 0.001}\n"
      "obstacles:\n";
  const double piles[][3] = {{1.3, 0.2, 0.1},   {1.9, -0.7, 0.12}, {2.4, 0.6, 0.08},
                             {2.8, -0.2, 0.15}, {3.3, 1.1, 0.1},   {3.6, -1.2, 0.06}};
  int k = 0;
  for (const auto& p : piles) {
    forest += "  - {name: pile" + std::to_string(k++) + ", type: cylinder, center: [" + str(p[0]) +
              ", " + str(p[1]) + ", -2], axis: [0, 0, 1], radius: " + str(p[2]) + ", length: 4}\n";
  }
  std::string crowded = forest;
  for (int i = 0; i < 10000; ++i) {
    crowded.append("  - {name: far").append(std::to_string(i)).append(", type: sphere, center: [");
    crowded.append(str(200 + (i % 100) * 2.0)).append(", ").append(str((i / 100) * 2.0 - 100));
    crowded.append(", -2], radius: 0.5}\n");
  }
  const model::Model a = world::load_world_string(forest, "<forest>", SNOOKIE_WORLDS_DIR);
  const model::Model b = world::load_world_string(crowded, "<crowded>", SNOOKIE_WORLDS_DIR);
  ASSERT_EQ(b.obstacles.size(), 10006u);
  Data da = make_data(a), db = make_data(b);
  run(a, da);
  run(b, db);
  EXPECT_EQ(da.outcome.result, db.outcome.result);
  ASSERT_EQ(da.outcome.events.size(), db.outcome.events.size());
  ASSERT_GT(da.outcome.events.size(), 0u);  // it detected something
  for (size_t i = 0; i < da.outcome.events.size(); ++i) {
    EXPECT_EQ(da.outcome.events[i].time, db.outcome.events[i].time) << i;
    EXPECT_EQ(da.outcome.events[i].angle_error, db.outcome.events[i].angle_error) << i;
  }
  EXPECT_EQ(da.outcome.min_clearance, db.outcome.min_clearance);
  EXPECT_EQ(da.outcome.first_contact.has_value(), db.outcome.first_contact.has_value());
  if (da.outcome.first_contact) {
    EXPECT_EQ(da.outcome.first_contact->time, db.outcome.first_contact->time);
    EXPECT_EQ(da.outcome.first_contact->obstacle, db.outcome.first_contact->obstacle);
  }
  EXPECT_EQ(da.p_WB, db.p_WB);
  EXPECT_EQ(da.q_WB.coeffs(), db.q_WB.coeffs());
  EXPECT_EQ(da.outcome.distance_travelled, db.outcome.distance_travelled);
}

}  // namespace
}  // namespace snookie::sim
