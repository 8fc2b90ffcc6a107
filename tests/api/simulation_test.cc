// snookie::Simulation: stepping, running, set points and the outcome, against the simulator's
// own run loop and against closed forms.
#include "snookie/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "sim/step.h"
#include "world/world_file.h"

namespace snookie {
namespace {

std::string world_file(const std::string& name) {
  return std::string(SNOOKIE_WORLDS_DIR) + "/" + name + ".yaml";
}

void expect_same_run(const Simulation& a, const Simulation& b) {
  EXPECT_EQ(a.step_count(), b.step_count());
  EXPECT_EQ(a.time(), b.time());
  const State sa = a.state(), sb = b.state();
  EXPECT_EQ(sa.position, sb.position);
  EXPECT_EQ(sa.orientation, sb.orientation);
  EXPECT_EQ(sa.velocity, sb.velocity);
  EXPECT_EQ(sa.angular_velocity, sb.angular_velocity);
  EXPECT_EQ(a.sensor_voltages(), b.sensor_voltages());
  EXPECT_EQ(a.thrust(), b.thrust());
  EXPECT_EQ(a.phase(), b.phase());
  ASSERT_EQ(a.outcome().events.size(), b.outcome().events.size());
  for (size_t i = 0; i < a.outcome().events.size(); ++i) {
    EXPECT_EQ(a.outcome().events[i].time, b.outcome().events[i].time);
  }
}

// The closed-loop Fig. 9 run (autopilot, lateral line, avoidance manoeuvre) stepped one step at
// a time, run for N steps at once, and run by the simulator's own loop: bit for bit the same.
TEST(Simulation, SteppingNTimesEqualsRunningForNSteps) {
  const World w = World::load(world_file("fig9_wall45"));
  constexpr long kSteps = 9000;  // past the detection, into the turn
  Simulation stepped(w), ran(w);
  for (long k = 0; k < kSteps; ++k) ASSERT_TRUE(stepped.step());
  ran.run_for(static_cast<double>(kSteps) * w.dt());
  expect_same_run(stepped, ran);
  ASSERT_FALSE(stepped.outcome().events.empty());  // the manoeuvre began within N steps

  // The simulator's loop over the same model, independent of the API.
  model::Model m = world::load_world(world_file("fig9_wall45"));
  m.sim.duration = static_cast<double>(kSteps) * m.sim.dt;
  sim::Data d = sim::make_data(m);
  sim::run(m, d);
  EXPECT_EQ(d.step_count, kSteps);
  const State s = stepped.state();
  EXPECT_EQ(s.position, (Vec3{d.p_WB.x(), d.p_WB.y(), d.p_WB.z()}));
  EXPECT_EQ(s.velocity, (Vec3{d.v_B.x(), d.v_B.y(), d.v_B.z()}));
  EXPECT_EQ(s.orientation, (Quat{d.q_WB.w(), d.q_WB.x(), d.q_WB.y(), d.q_WB.z()}));
  const std::vector<double> u = stepped.sensor_voltages();
  ASSERT_EQ(u.size(), static_cast<size_t>(d.sensor_voltage.size()));
  for (size_t i = 0; i < u.size(); ++i) EXPECT_EQ(u[i], d.sensor_voltage[static_cast<long>(i)]);
}

TEST(Simulation, RunStopsAtTheDurationAndStepThenRefuses) {
  SimulationOptions o;
  o.duration = 0.25;
  Simulation s(World(), o);
  EXPECT_FALSE(s.done());
  s.run_for(0.1);
  EXPECT_EQ(s.step_count(), 100);
  const Outcome& out = s.run();
  EXPECT_TRUE(s.done());
  EXPECT_EQ(s.step_count(), 250);
  EXPECT_NEAR(out.time, 0.25, 1e-12);
  EXPECT_FALSE(s.step());
  EXPECT_EQ(s.step_count(), 250);
}

// With avoidance off the autopilot holds 0.1 m/s straight on; the nose sphere (radius a, centre
// n ahead of G) touches the 45° wall when its centre is a from the plane. From the world's
// geometry: t = ((N0 - P)·n̂ - a) / (-(ê_x·n̂) V).
TEST(Simulation, WithoutAvoidanceTheWallIsHitWhenPredicted) {
  const World w = World::load(world_file("fig9_wall45"));
  SimulationOptions o;
  o.mission.avoidance = false;
  Simulation s(w, o);
  const Outcome& out = s.run();
  ASSERT_EQ(out.result, Result::kCollision);
  ASSERT_TRUE(out.first_contact.has_value());
  EXPECT_EQ(out.first_contact->obstacle, "wall");
  EXPECT_TRUE(out.events.empty());
  const std::vector<Obstacle> obstacles = w.obstacles();  // a copy: keep it alive
  const Wall& wall = std::get<Wall>(obstacles[0].shape);
  const VehicleInfo v = w.vehicle();
  const Vec3 p0 = w.start().position;  // heading 0: body x is world x
  const double gap = (p0[0] + v.nose_center[0] - wall.point[0]) * wall.normal[0] +
                     (p0[1] - wall.point[1]) * wall.normal[1] - v.radius;
  const double predicted = gap / (-wall.normal[0] * w.mission().set_points.speed);
  EXPECT_NEAR(out.first_contact->time, predicted, 0.01);
  // The contact point lies on the wall's plane.
  const Vec3& c = out.first_contact->point;
  EXPECT_NEAR((c[0] - wall.point[0]) * wall.normal[0] + (c[1] - wall.point[1]) * wall.normal[1], 0,
              2e-3);
}

TEST(Simulation, Fig9OutcomeReportsTheDetectionAndClearance) {
  Simulation s(World::load(world_file("fig9_wall45")));
  const Outcome& out = s.run();
  EXPECT_EQ(out.result, Result::kOk);
  EXPECT_FALSE(out.first_contact.has_value());
  EXPECT_GT(out.min_clearance, 0.01);
  ASSERT_GE(out.events.size(), 3u);
  EXPECT_EQ(out.events[0].phase, Phase::kReverse);
  EXPECT_EQ(out.events[1].phase, Phase::kTurn);
  EXPECT_EQ(out.events[2].phase, Phase::kCruise);
  EXPECT_STREQ(result_name(out.result), "ok");
  EXPECT_STREQ(phase_name(out.events[0].phase), "reverse");
}

// A bearing set between steps is flown: the heading settles on it.
TEST(Simulation, SetPointsSetBetweenStepsAreFlown) {
  World w;
  w.set_start(Start{{0, 0, -2}, 0, 0, 0, {0.1, 0, 0}, {}});
  SimulationOptions o;
  o.duration = 30;
  o.mission.set_points = SetPoints{0.1, 2.0, 0, 0};
  Simulation s(w, o);
  s.run_for(2);
  SetPoints sp = s.set_points();
  sp.bearing = 0.5;
  s.set_set_points(sp);
  EXPECT_EQ(s.set_points().bearing, 0.5);
  s.run();
  // Snookie has no sway thruster: the sideslip the turn leaves (v ≈ -0.024 m/s at t = 30 s)
  // decays slowly under quadratic drag, and its Munk moment (μ22 - μ11)·u·v ≈ 16 kg · 0.1 m/s ·
  // 0.024 m/s ≈ 0.04 N m holds the heading about 0.02 rad off against kp = 2 N m/rad.
  EXPECT_NEAR(s.state().yaw, 0.5, 0.03);
  EXPECT_GT(s.state().yaw, 0.5);
  EXPECT_NEAR(-s.state().position[2], 2.0, 0.01);
  EXPECT_NEAR(s.state().velocity[0], 0.1, 0.005);
}

}  // namespace
}  // namespace snookie

namespace snookie {
namespace {

double distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

TEST(Simulation, TrajectoryHoldsARowPerRecordInterval) {
  SimulationOptions o;
  o.duration = 2;
  o.record_interval = 0.1;
  Simulation s(World::load(world_file("fig9_wall45")), o);
  s.run();
  const std::vector<Sample> rows = s.trajectory();
  ASSERT_EQ(rows.size(), 21u);
  const Start start = s.world().start();
  EXPECT_EQ(rows.front().time, 0);
  EXPECT_EQ(rows.front().position, start.position);
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_NEAR(rows[k].time, 0.1 * static_cast<double>(k), 1e-9);
    EXPECT_EQ(rows[k].sensor_voltage.size(), 8u);
    EXPECT_EQ(rows[k].thrust.size(), 6u);
  }
  // The last row is the final state; cruising at 0.1 m/s it is about 0.2 m ahead.
  EXPECT_EQ(rows.back().position, s.state().position);
  EXPECT_EQ(rows.back().sensor_voltage, s.sensor_voltages());
  EXPECT_EQ(rows.back().sensor_filtered.size(), 8u);  // the wall-avoidance filter runs
  EXPECT_NEAR(rows.back().position[0], 0.2, 0.01);
}

TEST(Simulation, WritesTheRunFolderItsTrajectoryAndWorld) {
  const std::string dir = ::testing::TempDir() + "/snookie_api_run_folder";
  std::filesystem::remove_all(dir);
  SimulationOptions o;
  o.duration = 1;
  Simulation s(World::load(world_file("fig9_wall45"), {{"mission.speed", "0.15"}}), o);
  s.run();
  s.write_run_folder(dir, 0.5);
  std::ifstream csv(dir + "/trajectory.csv");
  size_t lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, s.trajectory().size() + 1);  // a header row
  std::ifstream summary(dir + "/summary.json");
  const std::string text((std::istreambuf_iterator<char>(summary)),
                         std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"outcome\": \"ok\""), std::string::npos) << text;
  // The resolved world is the run's: the override and the duration option in it.
  const World again = World::load(dir + "/world.resolved.yaml");
  EXPECT_DOUBLE_EQ(again.mission().set_points.speed, 0.15);
  EXPECT_DOUBLE_EQ(again.duration(), 1);
  std::filesystem::remove_all(dir);
}

// The full stop after the detection: where the reverse brought the forward speed to zero, seen
// in the trajectory recorded at every step, and the path lengths to it.
TEST(Simulation, Fig9StopPointIsWhereTheForwardSpeedReachedZero) {
  SimulationOptions o;
  o.record_interval = 0;
  Simulation s(World::load(world_file("fig9_wall45")), o);
  const Outcome& out = s.run();
  ASSERT_TRUE(out.stop_point.has_value());
  ASSERT_FALSE(out.events.empty());
  const std::vector<Sample> rows = s.trajectory();
  size_t at = rows.size();
  for (size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].position == *out.stop_point) at = k;
  }
  ASSERT_LT(at, rows.size()) << "no recorded row at the stop point";
  EXPECT_LE(rows[at].velocity[0], 0);
  EXPECT_GT(rows[at].time, out.events[0].time);
  // A controller tick (10 ms) earlier the vehicle still moved forward.
  ASSERT_GE(at, 10u);
  EXPECT_GT(rows[at - 10].velocity[0], 0);
  // Cruise and reverse run along nearly straight lines.
  const Vec3 start = s.world().start().position;
  EXPECT_NEAR(out.path_to_detection, distance(start, out.events[0].position), 2e-3);
  EXPECT_NEAR(out.path_detection_to_stop, distance(out.events[0].position, *out.stop_point), 2e-3);
}

}  // namespace
}  // namespace snookie
