// Self-motion compensation: the observer against the true motion, and the compensated detector
// in open water and in the Fig. 9 worlds over two minutes.
#include "sim/self_motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "sim/step.h"
#include "world/world_file.h"

namespace snookie::sim {
namespace {

model::Model load(const std::string& yaml) {
  return world::load_world_string(yaml, "<test>", SNOOKIE_WORLDS_DIR);
}

// Open water, 120 s: turns of 90°, 150° and 180°, speed changes between 0.1 and 0.2 m/s and a
// depth change, each leaving a sideslip that decays for tens of seconds (nothing but quadratic
// drag damps it in the paper's model).
model::Model open_water(const std::string& detector, const std::string& imu = "{}") {
  return load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}
mission:
  speed: 0.1
  depth: 2
  avoidance: {detector: )" +
              detector + R"(}
  imu: )" + imu +
              R"(
  changes:
    - {t: 10, bearing_deg: 90}
    - {t: 25, speed: 0.2}
    - {t: 40, bearing_deg: -60}
    - {t: 60, speed: 0.1, depth: 3}
    - {t: 80, bearing_deg: 120}
    - {t: 100, speed: 0.15, bearing_deg: -60}
simulation: {duration: 120, dt: 0.001}
output: {record_interval: 1.0e9}
)");
}

struct Observed {
  double velocity_error = 0;  // largest |V̂ - V| at the ticks [m/s]
  double residual = 0;        // largest |U - U_pred| at the ticks [V]
  double sideslip = 0;        // largest |v|, for scale [m/s]
};

Observed run_observed(const model::Model& m, Data& d) {
  Observed o;
  const long steps = std::lround(m.sim.duration / m.sim.dt);
  while (!d.done && d.step_count < steps) {
    const math::Vec3 v_tick = d.v_B;  // the state at the step's start, when the IMU is read
    step(m, d);
    if (d.tick == 0 || !d.self_motion.started) continue;
    o.velocity_error = std::max(o.velocity_error, (d.self_motion.v_B - v_tick).norm());
    o.residual = std::max(o.residual, d.self_motion.residual.cwiseAbs().maxCoeff());
    o.sideslip = std::max(o.sideslip, std::abs(d.v_B.y()));
  }
  return o;
}

TEST(SelfMotion, CompensatedDetectorStaysQuietInOpenWater) {
  const model::Model paper = open_water("paper"), compensated = open_water("compensated");
  Data dp = make_data(paper);
  run(paper, dp);
  // The paper's detector fires in open water (the behaviour that is compensated for).
  EXPECT_FALSE(dp.outcome.events.empty());
  Data dc = make_data(compensated);
  const Observed o = run_observed(compensated, dc);
  EXPECT_TRUE(dc.outcome.events.empty()) << "first at " << dc.outcome.events.front().time;
  EXPECT_EQ(dc.outcome.result, Result::kOk);
  EXPECT_GT(o.sideslip, 0.02);  // the turns do leave a sideslip
  // The vehicle's model is the simulator's and the IMU exact: rounding is all that is left.
  EXPECT_LT(o.velocity_error, 1e-12);
  std::printf(
      "open water, 120 s: paper %zu events (first at %.2f s); compensated: observer error "
      "%.3g m/s, residual %.3g mV, sideslip up to %.3g m/s\n",
      dp.outcome.events.size(), dp.outcome.events.empty() ? NAN : dp.outcome.events[0].time,
      o.velocity_error, 1e3 * o.residual, o.sideslip);
  RecordProperty("observer_error_m_s", std::to_string(o.velocity_error));
  RecordProperty("residual_mV", std::to_string(1e3 * o.residual));
}

// The depth gauge's noise reaches the velocity only through the alpha-beta filter's slow
// correction: with σ = 1 mm per reading the estimate stays within a millimetre per second over
// the two minutes of turns and a dive (a correction of the wrong sign, or in the wrong frame,
// feeds the noise back and diverges).
TEST(SelfMotion, DepthNoiseReachesTheVelocityEstimateOnlyFaintly) {
  const model::Model m = open_water("compensated", "{depth: {stddev: 0.001}, seed: 5}");
  Data d = make_data(m);
  const Observed o = run_observed(m, d);
  EXPECT_LT(o.velocity_error, 1e-3);
  EXPECT_GT(o.velocity_error, 0);  // the noise did reach it
  std::printf("depth noise 1 mm: observer error %.3g m/s, residual %.3g mV, %zu events\n",
              o.velocity_error, 1e3 * o.residual, d.outcome.events.size());
  RecordProperty("observer_error_m_s", std::to_string(o.velocity_error));
}

// Every Fig. 9 world for two minutes: with the compensated detector no collision and no false
// detection (none without an obstacle in range), the first detection within 0.2 s of the
// paper's detector, and the observer on the true velocity. The paper's detector, for contrast,
// keeps firing after every re-arm and ends four of the six runs against a wall.
TEST(SelfMotion, Fig9WorldsForTwoMinutes) {
  int paper_collisions = 0;
  for (const char* name : {"fig9_wall00", "fig9_wall30", "fig9_wall45", "fig9_wall60",
                           "fig9_cylinder", "fig9_corridor"}) {
    model::Model paper = world::load_world(std::string(SNOOKIE_WORLDS_DIR) + "/" + name + ".yaml");
    paper.sim.duration = 120;
    model::Model compensated = paper;
    compensated.mission.avoidance.detector = control::Detector::kCompensated;
    Data dp = make_data(paper), dc = make_data(compensated);
    run(paper, dp);
    paper_collisions += dp.outcome.result == Result::kCollision;
    const Observed o = run_observed(compensated, dc);
    EXPECT_EQ(dc.outcome.result, Result::kOk) << name;
    int detections = 0;
    for (const AvoidanceEvent& e : dc.outcome.events) {
      if (e.phase != Phase::kReverse) continue;
      EXPECT_TRUE(std::isfinite(e.obstacle_distance)) << name << ": false detection at " << e.time;
      if (detections++ == 0) {
        ASSERT_FALSE(dp.outcome.events.empty()) << name;
        EXPECT_NEAR(e.time, dp.outcome.events.front().time, 0.2) << name;
      }
    }
    EXPECT_GE(detections, 1) << name;
    // The vehicle's model is the simulator's and the IMU exact: rounding is all that is left.
    EXPECT_LT(o.velocity_error, 1e-12) << name;
    std::printf(
        "%s, 120 s: paper %s with %zu events; compensated %s, %d detection(s), min "
        "clearance %.3f m, observer error %.2g m/s\n",
        name, result_name(dp.outcome.result), dp.outcome.events.size(),
        result_name(dc.outcome.result), detections, dc.outcome.min_clearance, o.velocity_error);
  }
  EXPECT_GE(paper_collisions, 3);
}

}  // namespace
}  // namespace snookie::sim
