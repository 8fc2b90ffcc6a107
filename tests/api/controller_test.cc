// A user controller in place of the autopilot: when it is called, what it sees, and what its
// commands do.
#include "snookie/controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "snookie/error.h"
#include "snookie/simulation.h"

namespace snookie {
namespace {

constexpr double kPi = std::numbers::pi;

struct Call {
  long step = 0;  // the Simulation's step_count when it was called
  ControllerInput input;
};

// Heading of the body x axis in the world, from the quaternion (w, x, y, z) directly.
double heading_of(const Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
}

// 100 Hz at 1 ms steps: exactly every 10th step, from the first, with the IMU of the state the
// step starts from and the voltages of that step.
TEST(Controller, IsCalledAtTheControlRateWithTheImuAndVoltages) {
  for (const double rate : {100.0, 50.0}) {
    SCOPED_TRACE(rate);
    World w;
    // Turning and sinking, so that yaw and depth change between calls.
    w.set_start(Start{{0, 0, -2}, 0, 0, 0.3, {0.2, 0, -0.05}, {0, 0, 0.2}});
    std::vector<Call> calls;
    Simulation* sim = nullptr;
    SimulationOptions o;
    o.duration = 1;
    o.mission.control_rate = rate;
    o.controller = make_controller([&](const ControllerInput& in) {
      calls.push_back({sim->step_count(), in});
      return std::vector<double>(6, 0.0);
    });
    Simulation s(World(w), o);
    sim = &s;
    const long every = std::lround(1000 / rate);
    long step = 0;
    while (!s.done()) {
      const State before = s.state();
      const size_t n = calls.size();
      ASSERT_TRUE(s.step());
      if (step % every == 0) {
        ASSERT_EQ(calls.size(), n + 1) << "step " << step;
        const ControllerInput& in = calls.back().input;
        EXPECT_EQ(calls.back().step, step);
        EXPECT_EQ(in.time, before.time);
        EXPECT_NEAR(in.imu.depth, -before.position[2], 1e-12);
        EXPECT_NEAR(in.imu.yaw, heading_of(before.orientation), 1e-12);
        EXPECT_NEAR(in.imu.r, before.angular_velocity[2], 1e-12);
        EXPECT_EQ(in.sensor_voltages, s.sensor_voltages());
        EXPECT_EQ(in.sensor_voltages.size(), 8u);
      } else {
        ASSERT_EQ(calls.size(), n) << "step " << step;
      }
      ++step;
    }
    EXPECT_EQ(calls.size(), static_cast<size_t>(std::lround(rate)));
    EXPECT_GT(calls.front().input.imu.depth - calls.back().input.imu.depth, -1.0);
    EXPECT_GT(std::abs(calls.back().input.imu.yaw - 0.3), 0.1);  // it did turn
  }
}

// Four forward thrusters at full command (+1 = 7 N each, §II): μ11 V̇ = F - k V² from rest
// gives the terminal speed V_T = √(2F/(ρ c_fd A_f)) (paper eq 15, ρ = 1000, c_fd = 0.3,
// A_f = πa², a = 0.125 m).
TEST(Controller, FullForwardCommandsReachTheTerminalSpeed) {
  World w;
  w.set_start(Start{{0, 0, -5}, 0, 0, 0, {}, {}});
  SimulationOptions o;
  o.duration = 20;
  o.controller =
      make_controller([](const ControllerInput&) { return std::vector<double>{1, 1, 1, 1, 0, 0}; });
  Simulation s(w, o);
  s.run();
  ASSERT_EQ(s.outcome().result, Result::kOk);
  EXPECT_EQ(s.thrust(), (std::vector<double>{7, 7, 7, 7, 0, 0}));
  const double f = 4 * 7.0, a = 0.125;
  const double v_terminal = std::sqrt(2 * f / (1000 * 0.3 * kPi * a * a));
  EXPECT_NEAR(s.state().velocity[0], v_terminal, 1e-5);
  EXPECT_NEAR(std::abs(s.state().velocity[1]) + std::abs(s.state().velocity[2]), 0, 1e-9);
}

TEST(Controller, CommandsOutsideTheRangeAreClipped) {
  SimulationOptions o;
  o.duration = 0.01;
  o.controller = make_controller(
      [](const ControllerInput&) { return std::vector<double>{2, -3, 0.5, 0, 0, -0.25}; });
  Simulation s(World(), o);
  s.run();
  EXPECT_EQ(s.thrust(), (std::vector<double>{7, -7, 3.5, 0, 0, -1.75}));
}

TEST(Controller, TheWrongNumberOfCommandsIsAnError) {
  SimulationOptions o;
  o.controller = make_controller([](const ControllerInput&) { return std::vector<double>(4); });
  Simulation s(World(), o);
  try {
    s.step();
    FAIL() << "stepped";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "commands");
    EXPECT_NE(std::string(e.what()).find("expected 6"), std::string::npos) << e.what();
  }
}

// A controller that only drives straight on runs into the wall the autopilot would avoid.
TEST(Controller, DrivingStraightIntoTheFig9WallCollides) {
  const World w = World::load(std::string(SNOOKIE_WORLDS_DIR) + "/fig9_wall45.yaml");
  SimulationOptions o;
  o.controller = make_controller(
      [](const ControllerInput&) { return std::vector<double>{0.2, 0.2, 0.2, 0.2, 0, 0}; });
  Simulation s(w, o);
  const Outcome& out = s.run();
  EXPECT_EQ(out.result, Result::kCollision);
  ASSERT_TRUE(out.first_contact.has_value());
  EXPECT_EQ(out.first_contact->obstacle, "wall");
  EXPECT_TRUE(out.events.empty());  // the autopilot's avoidance does not run
  // Sampled at the controller's ticks while the hull is pressed against the wall.
  EXPECT_LT(out.min_clearance, 1e-6);
}

}  // namespace
}  // namespace snookie
