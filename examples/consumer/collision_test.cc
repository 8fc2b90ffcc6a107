// What a user's own test suite asserts about collisions, through snookie's public API only.
#include <gtest/gtest.h>
#include <snookie/snookie.h>

#include <string>
#include <variant>
#include <vector>

namespace {

const std::string kFig9 = std::string(WORLDS_DIR) + "/fig9_wall45.yaml";

// The lateral line feels the 45° wall ahead and the vehicle turns away without touching it.
TEST(Fig9, TheWallIsAvoided) {
  snookie::Simulation sim(snookie::World::load(kFig9));
  const snookie::Outcome& outcome = sim.run();
  EXPECT_EQ(outcome.result, snookie::Result::kOk);
  EXPECT_FALSE(outcome.first_contact.has_value());
  EXPECT_GT(outcome.min_clearance, 0.0);
  ASSERT_FALSE(outcome.events.empty());
  EXPECT_EQ(outcome.events.front().phase, snookie::Phase::kReverse);  // the detection
}

// Without avoidance the autopilot cruises straight on at its speed set point. The nose sphere
// (radius a, centre n ahead of the centre of gravity G) touches the wall when its centre is a
// from the plane through P with unit normal n̂; it starts at N0 = G0 + n (heading 0) and closes
// on the plane at V·(-x̂·n̂). So contact comes at t = ((N0 - P)·n̂ - a) / (V·(-x̂·n̂)).
TEST(Fig9, WithoutAvoidanceTheWallIsHitWhenPredicted) {
  const snookie::World world = snookie::World::load(kFig9);
  const auto& wall = std::get<snookie::Wall>(world.obstacles().at(0).shape);
  const snookie::VehicleInfo vehicle = world.vehicle();
  const snookie::Vec3 g0 = world.start().position;
  ASSERT_EQ(world.start().heading, 0.0);
  double gap = -vehicle.radius;
  for (int i = 0; i < 3; ++i) {
    gap += (g0[i] + vehicle.nose_center[i] - wall.point[i]) * wall.normal[i];
  }
  const double closing_speed = world.mission().set_points.speed * -wall.normal[0];
  const double predicted = gap / closing_speed;

  snookie::SimulationOptions options;
  options.mission.avoidance = false;
  snookie::Simulation sim(world, options);
  const snookie::Outcome& outcome = sim.run();
  ASSERT_EQ(outcome.result, snookie::Result::kCollision);
  ASSERT_TRUE(outcome.first_contact.has_value());
  EXPECT_EQ(outcome.first_contact->obstacle, "wall");
  // The speed loop holds its set point to well under 1 mm/s: 50 ms is ample.
  EXPECT_NEAR(outcome.first_contact->time, predicted, 0.05);
}

// A controller of one's own in place of the autopilot: this one drives straight on at a fifth
// of full thrust, and hits the wall.
TEST(Fig9, AControllerThatDrivesStraightCollides) {
  snookie::SimulationOptions options;
  options.controller = snookie::make_controller([](const snookie::ControllerInput&) {
    return std::vector<double>{0.2, 0.2, 0.2, 0.2, 0, 0};  // four surge thrusters, two vertical
  });
  snookie::Simulation sim(snookie::World::load(kFig9), options);
  const snookie::Outcome& outcome = sim.run();
  EXPECT_EQ(outcome.result, snookie::Result::kCollision);
  ASSERT_TRUE(outcome.first_contact.has_value());
  EXPECT_EQ(outcome.first_contact->obstacle, "wall");
}

// A world built in code, stepped by hand: a pillar straight ahead is hit, and the run stops there.
TEST(World, APillarBuiltInCodeIsHit) {
  snookie::World world;
  world.set_start({{0, 0, -2}, 0, 0, 0, {0.1, 0, 0}, {}});
  world.add_cylinder("pillar", {1.5, 0, -2}, {0, 0, 1}, 0.1, 4);
  snookie::SimulationOptions options;
  options.duration = 20;
  options.stop_on_contact = true;
  options.mission.set_points = snookie::SetPoints{0.2, 2.0, 0, 0};
  snookie::Simulation sim(world, options);
  while (sim.step()) {
  }
  ASSERT_TRUE(sim.outcome().first_contact.has_value());
  EXPECT_EQ(sim.outcome().first_contact->obstacle, "pillar");
  EXPECT_LT(sim.time(), 20.0);
}

TEST(Errors, ABadWorldNamesFileLineAndKey) {
  try {
    (void)snookie::World::parse("vehicle: {file: vehicles/snookie.yaml}\nsimulation: {dt: -1}\n",
                                "bad.yaml", WORLDS_DIR);
    FAIL() << "parsed";
  } catch (const snookie::Error& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "simulation.dt");
    EXPECT_EQ(std::string(e.what()).rfind("bad.yaml:2:", 0), 0u) << e.what();
  }
}

}  // namespace
