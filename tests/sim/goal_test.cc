// Navigation goals: a run ends at the first step whose centre of gravity is at the goal (a
// sphere entered, a plane crossed), as `reached` when nothing was touched; it is a `timeout`
// when the goal is not reached in time, and a contact first keeps it a collision.
#include <gtest/gtest.h>

#include <string>

#include "sim/step.h"
#include "world/world_file.h"

namespace snookie::sim {
namespace {

// Cruising along +x at 0.1 m/s from (0, 0, -2), held by the autopilot from the start.
model::Model cruise(const std::string& extra, double duration = 20) {
  return world::load_world_string(
      "vehicle: {file: vehicles/snookie.yaml}\n"
      "start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}\n"
      "mission: {speed: 0.1, depth: 2}\n"
      "simulation: {duration: " +
          std::to_string(duration) + ", dt: 0.001}\n" + extra,
      "<test>", SNOOKIE_WORLDS_DIR);
}

// Steps to the end, checking the goal itself at every step: returns the number of steps at
// which it held (the run must end at the first).
long step_checking(const model::Model& m, Data& d,
                   const std::function<bool(const Data&)>& at_goal) {
  long held = 0;
  while (!d.done && d.step_count < std::lround(m.sim.duration / m.sim.dt)) {
    step(m, d);
    held += at_goal(d) ? 1 : 0;
  }
  return held;
}

TEST(Goal, APlaneCrossedEndsTheRunAtTheFirstStepBeyondIt) {
  const model::Model m = cruise("goal: {plane: {point: [1, 5, 0], normal: [2, 0, 0]}}\n");
  ASSERT_TRUE(m.goal);
  EXPECT_DOUBLE_EQ(m.goal->normal.norm(), 1.0);
  Data d = make_data(m);
  const long held = step_checking(m, d, [](const Data& s) { return s.p_WB.x() >= 1; });
  EXPECT_EQ(held, 1);  // stopped at the first step beyond the plane
  EXPECT_EQ(d.outcome.result, Result::kReached);
  EXPECT_STREQ(result_name(d.outcome.result), "reached");
  ASSERT_TRUE(d.outcome.goal_time);
  EXPECT_DOUBLE_EQ(*d.outcome.goal_time, d.t);
  EXPECT_TRUE(d.done);
  // 1 m at the held 0.1 m/s: 10 s, to the few per cent the autopilot's speed error allows.
  EXPECT_NEAR(d.t, 10.0, 0.3);
}

TEST(Goal, ASphereEnteredEndsTheRun) {
  const model::Model m = cruise("goal: {point: [1.5, 0, -2], radius: 0.2}\n");
  Data d = make_data(m);
  const math::Vec3 centre(1.5, 0, -2);
  const long held =
      step_checking(m, d, [&](const Data& s) { return (s.p_WB - centre).norm() <= 0.2; });
  EXPECT_EQ(held, 1);
  EXPECT_EQ(d.outcome.result, Result::kReached);
  EXPECT_NEAR(d.t, 13.0, 0.4);  // 1.3 m to the sphere's surface at 0.1 m/s
}

TEST(Goal, AGoalNotReachedInTimeIsATimeout) {
  const model::Model m = cruise("goal: {point: [1, 3, -2], radius: 0.2}\n", 5);
  Data d = make_data(m);
  run(m, d);
  EXPECT_EQ(d.outcome.result, Result::kTimeout);
  EXPECT_STREQ(result_name(d.outcome.result), "timeout");
  EXPECT_FALSE(d.outcome.goal_time);
  EXPECT_DOUBLE_EQ(d.t, 5.0);
  // Without a goal the same run is ok.
  Data plain = make_data(cruise("", 5));
  run(cruise("", 5), plain);
  EXPECT_EQ(plain.outcome.result, Result::kOk);
}

TEST(Goal, AContactBeforeTheGoalKeepsTheRunACollision) {
  const model::Model m = cruise(
      "obstacles: [{name: w, type: wall, point: [0.6, 0, 0], normal: [-1, 0, 0]}]\n"
      "goal: {plane: {point: [2, 0, 0], normal: [1, 0, 0]}}\n",
      10);
  Data d = make_data(m);
  run(m, d);
  EXPECT_EQ(d.outcome.result, Result::kCollision);
  EXPECT_FALSE(d.outcome.goal_time);
}

TEST(Goal, TheResolvedWorldKeepsTheGoal) {
  for (const std::string g : {"goal: {plane: {point: [1, 5, 0], normal: [0, 3, 4]}}\n",
                              "goal: {point: [1.5, 0, -2], radius: 0.2}\n"}) {
    const model::Model m = cruise(g);
    const model::Model again =
        world::load_world_string(world::resolved_world_yaml(m), "resolved", SNOOKIE_WORLDS_DIR);
    ASSERT_TRUE(again.goal);
    EXPECT_EQ(again.goal->kind, m.goal->kind);
    EXPECT_EQ(again.goal->point, m.goal->point);
    EXPECT_EQ(again.goal->radius, m.goal->radius);
    EXPECT_NEAR((again.goal->normal - m.goal->normal).norm(), 0, 1e-15);
  }
}

}  // namespace
}  // namespace snookie::sim
