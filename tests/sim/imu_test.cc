// The IMU stage: read at the controller's ticks, 1/rate rounded to whole physics steps, and at
// the pose of the step it is read in.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "math/rotation.h"
#include "sim/stages.h"
#include "world/world_file.h"

namespace snookie::sim {
namespace {

// A 30 Hz controller at 1 ms steps ticks every round(1000/30) = 33 steps, 0.033 s; the exact IMU
// then reads the depth and yaw of the pose at each tick (a slow turn while sinking).
TEST(ImuStage, ReadsAtTheControllersTicksThePoseOfTheTick) {
  const std::string world = R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -1], heading_deg: 10, velocity: [0, 0, -0.05], angular_velocity_deg_s: [0, 0, 11]}
mission: {speed: 0, depth: 1, bearing_deg: 10, control_rate_hz: 30}
simulation: {duration: 1, dt: 0.001}
)";
  const model::Model m = world::load_world_string(world, "<test>", SNOOKIE_WORLDS_DIR);
  Data d = make_data(m);
  long ticks = 0;
  for (long k = 0; k < 200; ++k) {
    const math::Vec3 p = d.p_WB;
    const double yaw = math::rpy_from_quat(d.q_WB).z();
    read_imu(m, d);
    if (k % 33 == 0) {
      ++ticks;
      EXPECT_DOUBLE_EQ(d.tick, 0.033) << "step " << k;
      EXPECT_DOUBLE_EQ(d.imu.depth, -p.z()) << "step " << k;
      EXPECT_NEAR(d.imu.yaw, yaw, 1e-15) << "step " << k;
    } else {
      EXPECT_EQ(d.tick, 0) << "step " << k;
    }
    // The rest of the step, so that the pose moves on between ticks.
    control(m, d);
    compute_wrench(m, d);
    integrate(m, d);
  }
  EXPECT_EQ(ticks, 7);  // steps 0, 33, ..., 198
}

}  // namespace
}  // namespace snookie::sim
