// The controller stage closed-loop: the paper's Fig. 9 worlds with wall avoidance on and off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "control/autopilot.h"
#include "math/arrays.h"
#include "math/rotation.h"
#include "sim/step.h"
#include "world/world_file.h"

namespace snookie::sim {
namespace {

model::Model fig9(const std::string& name) {
  std::string path = SNOOKIE_WORLDS_DIR;
  path.append("/").append(name).append(".yaml");
  return world::load_world(path);
}

// §VI in the Fig. 9 worlds at 30°, 45° and 60° incidence: the wall is detected, the hull never
// touches it, and the bearing chosen from the mirrored velocity points away from the wall
// (its angle to the wall's outward normal is below 90°).
TEST(WallAvoidance, Fig9WallsAreAvoided) {
  for (const char* name : {"fig9_wall30", "fig9_wall45", "fig9_wall60"}) {
    const model::Model m = fig9(name);
    ASSERT_TRUE(m.mission.avoidance.enabled) << name;
    Data d = make_data(m);
    run(m, d);
    EXPECT_EQ(d.outcome.result, Result::kOk) << name;
    EXPECT_FALSE(d.outcome.first_contact.has_value()) << name;
    EXPECT_GT(d.outcome.min_clearance, 0.01) << name;  // centimetres to spare
    ASSERT_GE(d.outcome.events.size(), 3u) << name;    // reverse, turn, cruise
    EXPECT_EQ(d.outcome.events[0].phase, Phase::kReverse);
    EXPECT_EQ(d.outcome.events[1].phase, Phase::kTurn);
    EXPECT_EQ(d.outcome.events[2].phase, Phase::kCruise);
    const auto& wall = std::get<geometry::Wall>(m.obstacles[0].shape);
    const double b = d.outcome.events[0].desired_bearing;
    EXPECT_GT(math::Vec3(std::cos(b), std::sin(b), 0).dot(wall.normal), 0) << name;
    // The detection saw the wall in range: its true direction is the wall's inward normal.
    EXPECT_NEAR((math::from_array(d.outcome.events[0].true_direction) + wall.normal).norm(), 0,
                1e-9)
        << name;
    // Full reverse from 0.1 m/s: the closed form μ11 V²/(2F) ln-corrected for drag is
    // 6.3 mm (Step.StoppingTimeAndDistanceUnderFullReverse); the mixer keeps depth and
    // attitude, so allow 20%.
    ASSERT_TRUE(d.outcome.stop_point.has_value()) << name;
    EXPECT_NEAR(d.outcome.path_detection_to_stop, 6.3e-3, 1.3e-3) << name;
  }
}

// A wall and a cylinder straight ahead: the paper's double criterion never fires (every sensor
// of the symmetric ring sees the same change, so the pairwise difference stays below 1 mV) and
// the hull hits; the norm criterion the two worlds use detects them, and the vehicle turns
// round (the population vector points along the nose axis, the mirrored velocity back).
TEST(WallAvoidance, ObstaclesStraightAheadNeedTheNormCriterion) {
  for (const char* name : {"fig9_wall00", "fig9_cylinder"}) {
    model::Model m = fig9(name);
    ASSERT_EQ(m.mission.avoidance.criterion, control::DetectionCriterion::kNorm) << name;
    Data d = make_data(m);
    run(m, d);
    EXPECT_EQ(d.outcome.result, Result::kOk) << name;
    EXPECT_GT(d.outcome.min_clearance, 0.1) << name;
    ASSERT_GE(d.outcome.events.size(), 3u) << name;
    EXPECT_EQ(d.outcome.events[0].phase, Phase::kReverse) << name;
    // Turned away: the desired bearing's angle to the obstacle's outward normal at the nearest
    // point (-x for both) is below 90°.
    const double b = d.outcome.events[0].desired_bearing;
    EXPECT_GT(-std::cos(b), 0.9) << name;

    m.mission.avoidance.criterion = control::DetectionCriterion::kBoth;
    Data paper = make_data(m);
    run(m, paper);
    EXPECT_EQ(paper.outcome.result, Result::kCollision) << name;
    EXPECT_TRUE(paper.outcome.events.empty()) << name;
  }
}

// With avoidance off the autopilot holds 0.1 m/s straight on along +x from G = (0, 0), and the
// nose sphere (radius a, centre x_n = 0.245 m ahead of G) first touches the obstacle in its
// path when its centre reaches x_c: for a wall through (x_w, 0) with normal n (n_z = 0)
// x_c = x_w - a/|n_x|, for the vertical cylinder of radius R on the axis at (x_0, 0)
// x_c = x_0 - R - a. Contact comes at t = (x_c - x_n)/0.1 s.
TEST(WallAvoidance, WithoutAvoidanceTheHullHitsTheWallWhenPredicted) {
  const struct {
    const char* name;
    size_t obstacle;
  } cases[] = {{"fig9_wall00", 0}, {"fig9_wall30", 0},   {"fig9_wall45", 0},
               {"fig9_wall60", 0}, {"fig9_cylinder", 0}, {"fig9_corridor", 2}};
  for (const auto& c : cases) {
    model::Model m = fig9(c.name);
    m.mission.avoidance.enabled = false;
    const double a = m.vehicle.params.radius;
    const double x_nose = m.vehicle.r_GN.x();
    const geometry::Shape& shape = m.obstacles.at(c.obstacle).shape;
    double x_contact = 0;
    if (const auto* wall = std::get_if<geometry::Wall>(&shape)) {
      ASSERT_EQ(wall->point.y(), 0) << c.name;
      x_contact = wall->point.x() - a / std::abs(wall->normal.x());
    } else {
      const auto& cyl = std::get<geometry::Cylinder>(shape);
      ASSERT_EQ(cyl.center.y(), 0) << c.name;
      x_contact = cyl.center.x() - cyl.radius - a;
    }
    Data d = make_data(m);
    run(m, d);
    EXPECT_EQ(d.outcome.result, Result::kCollision) << c.name;
    ASSERT_TRUE(d.outcome.first_contact.has_value()) << c.name;
    EXPECT_EQ(d.outcome.first_contact->obstacle_index, static_cast<int>(c.obstacle)) << c.name;
    // The speed loop holds 0.1 m/s to well under 1 mm/s: 10 ms is ample.
    EXPECT_NEAR(d.outcome.first_contact->time, (x_contact - x_nose) / 0.1, 0.01) << c.name;
    EXPECT_TRUE(d.outcome.events.empty()) << c.name;
  }
}

// The corridor (0.9 m wide, closed by a 45° wall 1.3 m ahead): the bend is detected, the
// population vector points along the nose, so Snookie turns round (the bearing points away
// from the end wall) and leaves the corridor the way it came (x < 0, where the side walls
// begin) without touching a wall and without a second detection. With the paper's reverse
// speed of 0.5 m/s the turn leaves a sideslip whose drifting voltages set off the re-armed
// detector outside the corridor, and the second manoeuvre backs the hull into a wall.
TEST(WallAvoidance, TheCorridorIsLeftByTurningRound) {
  model::Model m = fig9("fig9_corridor");
  ASSERT_DOUBLE_EQ(m.mission.avoidance.reverse_speed, 0.05);
  Data d = make_data(m);
  run(m, d);
  EXPECT_EQ(d.outcome.result, Result::kOk);
  EXPECT_FALSE(d.outcome.first_contact.has_value());
  EXPECT_GT(d.outcome.min_clearance, 0.01);
  ASSERT_EQ(d.outcome.events.size(), 3u);  // reverse, turn, cruise: one manoeuvre in 30 s
  EXPECT_EQ(d.outcome.events[0].phase, Phase::kReverse);
  EXPECT_EQ(d.outcome.events[2].phase, Phase::kCruise);
  const auto& end_wall = std::get<geometry::Wall>(m.obstacles[2].shape);
  const double b = d.outcome.events[0].desired_bearing;
  EXPECT_GT(math::Vec3(std::cos(b), std::sin(b), 0).dot(end_wall.normal), 0);
  EXPECT_GT(std::abs(b), 0.9 * std::numbers::pi);  // nearly straight back
  EXPECT_LT(d.p_WB.x(), 0);                        // out of the corridor

  m.mission.avoidance.reverse_speed = 0.5;
  Data paper = make_data(m);
  run(m, paper);
  EXPECT_EQ(paper.outcome.result, Result::kCollision);
  ASSERT_GE(paper.outcome.events.size(), 4u);
  EXPECT_EQ(paper.outcome.events[3].phase, Phase::kReverse);
  EXPECT_LT(paper.outcome.events[3].position[0],
            0);  // the second detection fires outside the corridor
}

// The compensated detector's pattern estimate with `steering: along`: at every Fig. 9 wall
// (0-60° incidence) the turn is to the wall's tangent nearest the heading (head-on: to the
// left), 90° less the incidence instead of round; with a settled cruise re-arming the detector
// Snookie then swims along the wall for the rest of two minutes without another detection.
TEST(WallAvoidance, AlongSteeringSwimsAlongTheWall) {
  for (const char* name : {"fig9_wall00", "fig9_wall30", "fig9_wall45", "fig9_wall60"}) {
    model::Model m = fig9(name);
    m.sim.duration = 120;
    control::AvoidanceParams& a = m.mission.avoidance;
    a.detector = control::Detector::kCompensated;
    a.estimator = control::Estimator::kPattern;
    a.steering = control::Steering::kAlong;
    a.rearm = control::Rearm::kSettled;
    Data d = make_data(m);
    run(m, d);
    EXPECT_EQ(d.outcome.result, Result::kOk) << name;
    EXPECT_GT(d.outcome.min_clearance, 0.01) << name;
    ASSERT_EQ(d.outcome.events.size(), 3u) << name;  // one manoeuvre in two minutes
    const math::Vec3 n = std::get<geometry::Wall>(m.obstacles[0].shape).normal;
    math::Vec3 along = math::Vec3::UnitX() - n.x() * n;  // the heading's part along the wall
    if (along.norm() < 1e-9) along = math::Vec3::UnitZ().cross(-n);
    const double expected = std::atan2(along.y(), along.x());
    const double b = d.outcome.events[0].desired_bearing;
    EXPECT_NEAR(b, expected, math::deg_to_rad(1.0)) << name;
    EXPECT_NEAR(control::heading_error(expected, d.imu.yaw), 0, math::deg_to_rad(5.0)) << name;
    std::printf("%s: along the wall at %.1f deg (tangent %.1f deg), clearance %.3f m\n", name,
                math::rad_to_deg(b), math::rad_to_deg(expected), d.outcome.min_clearance);
  }
}

// Re-armed by a clock, the paper's own detector fires at walls that are not there: the
// sideslip the turn leaves (quadratic drag alone damps it, hyperbolically) drifts its voltages.
// `rearm: settled` waits for a settled cruise instead. The compensated detector predicts the
// sideslip's flow, so its rule leaves the sway out: it re-arms while the hull still crabs, and
// makes no false detection. The paper's detector needs the sideslip itself gone, which takes
// longer than the two minutes (13.5 mm/s at 120 s): it stays blind, and so makes no false
// detection either. The rule is checked where it acts, at each re-arm.
TEST(WallAvoidance, ASettledCruiseRearmsTheDetector) {
  model::Model m = fig9("fig9_wall45");
  m.sim.duration = 120;
  auto false_detections = [](const Data& d) {
    int n = 0;
    for (const AvoidanceEvent& e : d.outcome.events)
      n += e.phase == Phase::kReverse && !std::isfinite(e.obstacle_distance);
    return n;
  };
  Data clock = make_data(m);
  run(m, clock);
  EXPECT_GE(false_detections(clock), 3);

  m.mission.avoidance.rearm = control::Rearm::kSettled;
  for (const control::Detector detector :
       {control::Detector::kCompensated, control::Detector::kPaper}) {
    m.mission.avoidance.detector = detector;
    const char* name = control::detector_name(detector);
    Data d = make_data(m);
    int rearms = 0;
    double sideslip_at_rearm = 0;
    bool armed = d.armed;
    const long steps = std::lround(m.sim.duration / m.sim.dt);
    while (!d.done && d.step_count < steps) {
      const math::Vec3 v = d.v_B;  // read at the step's start, as the controller reads it
      step(m, d);
      if (d.armed && !armed) {
        ++rearms;
        EXPECT_LT(std::abs(v.x() - m.mission.avoidance.cruise_speed), 0.005) << name << d.t;
        EXPECT_LT(std::abs(d.imu.r), m.mission.avoidance.rate_tolerance) << name << d.t;
        sideslip_at_rearm = std::max(sideslip_at_rearm, std::abs(v.y()));
      }
      armed = d.armed;
    }
    EXPECT_EQ(d.outcome.result, Result::kOk) << name;
    EXPECT_EQ(false_detections(d), 0) << name;
    if (detector == control::Detector::kCompensated) {
      EXPECT_GE(rearms, 1);
      EXPECT_GT(sideslip_at_rearm, 0.02);  // re-armed while crabbing
    } else {
      EXPECT_EQ(rearms, 0);
      EXPECT_GT(std::abs(d.v_B.y()), 0.005);  // the sideslip it waits for is still there
    }
    std::printf(
        "fig9_wall45, 120 s, %s detector re-armed by a settled cruise: %d re-arm(s) "
        "(sideslip then up to %.3f m/s), %d false detections; sideslip at the end "
        "%.4f m/s\n",
        name, rearms, sideslip_at_rearm, false_detections(d), std::abs(d.v_B.y()));
  }
  std::printf("re-armed by the clock, the paper's detector: %d false detections\n",
              false_detections(clock));
}

// A pile just off the path to a goal plane: steering along it takes Snookie past its side,
// and `resume_distance` turns it back on course once a metre clear, so the goal is reached;
// without it Snookie keeps the new bearing and times out.
TEST(WallAvoidance, ResumesTheCourseOnceClearOfAPile) {
  const std::string yaml = R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}
goal: {plane: {point: [4, 0, 0], normal: [1, 0, 0]}}
obstacles:
  - {name: pile, type: cylinder, center: [1.5, 0.05, -2], axis: [0, 0, 1], radius: 0.1, length: 4}
mission:
  speed: 0.1
  depth: 2.0
  avoidance: {criterion: norm, detector: compensated, estimator: pattern, steering: along,
              rearm: settled, resume_distance: 1.0}
simulation: {duration: 120, dt: 0.001}
output: {record_interval: 1.0e9}
)";
  model::Model m = world::load_world_string(yaml, "<test>", SNOOKIE_WORLDS_DIR);
  Data d = make_data(m);
  // The turn back on course starts only once the hull has stopped.
  int turns_back = 0;
  const long steps = std::lround(m.sim.duration / m.sim.dt);
  while (!d.done && d.step_count < steps) {
    const double bearing = d.set_points.bearing, surge = d.v_B.x();
    step(m, d);
    if (d.outcome.events.size() >= 4 && bearing < -0.1 && d.set_points.bearing == 0) {
      ++turns_back;
      EXPECT_LT(std::abs(surge), m.mission.avoidance.settle_speed_tolerance) << d.t;
    }
  }
  EXPECT_EQ(turns_back, 1);
  EXPECT_EQ(d.outcome.result, Result::kReached);
  EXPECT_GT(d.outcome.min_clearance, 0.01);
  ASSERT_EQ(d.outcome.events.size(), 5u);  // reverse, turn, cruise; turn back, cruise
  EXPECT_EQ(d.outcome.events[3].phase, Phase::kTurn);
  EXPECT_EQ(d.outcome.events[3].desired_bearing, 0);
  // ... a metre of cruise after the first turn's end (a straight line: the displacement).
  const math::Vec3 cruise_start = math::from_array(d.outcome.events[2].position);
  const math::Vec3 turn_back = math::from_array(d.outcome.events[3].position);
  EXPECT_NEAR((turn_back - cruise_start).norm(), 1.0, 0.02);
  // The pile lies left of the path: the turn is to the right, along its tangent.
  EXPECT_LT(d.outcome.events[0].desired_bearing, -math::deg_to_rad(60));
  EXPECT_NEAR(d.imu.yaw, 0, math::deg_to_rad(5.0));  // back on course

  m.mission.avoidance.resume_distance.reset();
  Data kept = make_data(m);
  run(m, kept);
  EXPECT_EQ(kept.outcome.result, Result::kTimeout);
}

// Issue requirement for the thermistor integrators: `fast` agrees with the paper's 0.01 ms
// Euler within 0.01 mV over a whole closed-loop run. In the Fig. 9 run the voltages feed the
// detection, so both runs also take the same decisions at the same ticks.
TEST(WallAvoidance, FastAndPaperSensorsAgreeOverTheClosedLoopRun) {
  model::Model fast = fig9("fig9_wall45"), paper = fig9("fig9_wall45");
  fast.sensors.integrator = SensorIntegrator::kFast;
  paper.sensors.integrator = SensorIntegrator::kPaper;
  Data df = make_data(fast), dp = make_data(paper);
  double worst = 0;
  const long steps = std::lround(fast.sim.duration / fast.sim.dt);
  for (long k = 0; k < steps; ++k) {
    step(fast, df);
    step(paper, dp);
    worst = std::max(worst, (df.sensor_voltage - dp.sensor_voltage).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-5);  // 0.01 mV
  ASSERT_EQ(df.outcome.events.size(), dp.outcome.events.size());
  for (size_t i = 0; i < df.outcome.events.size(); ++i)
    EXPECT_EQ(df.outcome.events[i].time, dp.outcome.events[i].time);
  std::printf("fast vs paper over the closed-loop fig9 run: max |dU| = %.3g uV\n", worst * 1e6);
}

// An open-loop wrench beyond what the thrusters give goes through the autopilot's mixer: heave
// and yaw are delivered exactly, surge gets what is left (a thruster at its limit), where the
// clipped pseudo-inverse would lose heave and yaw as well.
TEST(OpenLoop, AnInfeasibleWrenchKeepsHeaveAndAttitudeAndScalesSurge) {
  const model::Model m = world::load_world_string(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2]}
schedule:
  - {t: 0, surge: 40, heave: 3, yaw: 0.2}
simulation: {duration: 1, dt: 0.001}
)",
                                                  "open_loop.yaml", SNOOKIE_WORLDS_DIR);
  Data d = make_data(m);
  step(m, d);
  const math::Vec6 w = m.vehicle.thruster_matrix * d.thrust;
  EXPECT_NEAR(w(2), 3.0, 1e-12);  // heave [N]
  EXPECT_NEAR(w(5), 0.2, 1e-12);  // yaw [N m]
  EXPECT_NEAR(w(3), 0.0, 1e-12);  // roll
  EXPECT_NEAR(w(4), 0.0, 1e-12);  // pitch
  EXPECT_LT(w(0), 40.0);
  EXPECT_GT(w(0), 20.0);  // four forward thrusters of 7 N, less the yaw's share
  EXPECT_NEAR(d.thrust.cwiseAbs().maxCoeff(), 7.0, 1e-12);
  EXPECT_LE(d.thrust.cwiseAbs().maxCoeff(), 7.0);
}

}  // namespace
}  // namespace snookie::sim
