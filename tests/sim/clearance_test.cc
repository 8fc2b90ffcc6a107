// The clearance stage: the run's least hull clearance, measured at the controller's ticks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "geometry/nearest_surface.h"
#include "sim/step.h"
#include "world/world_file.h"

namespace snookie::sim {
namespace {

// The reported minimum hull clearance skips obstacles by their bounding spheres; it must equal,
// bit for bit, the minimum over every obstacle of the least distance from the hull's axis minus
// the hull radius, taken at each controller tick (hull_clearance's definition),
// here among primitives and a mesh, near the path and far from it.
TEST(Clearance, TheMinimumIsTheMinimumOverEveryObstacleAtEachTick) {
  const std::string yaml = R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
obstacles:
  - {name: floor, type: wall, point: [0, 0, -4], normal: [0, 0, 1]}
  - {name: near_box, type: box, center: [1.2, 0.6, -2], size: [0.4, 0.4, 2], rotation_deg: [0, 0, 30]}
  - {name: far_box, type: box, center: [20, 5, -2], size: [1, 1, 1]}
  - {name: post, type: cylinder, center: [0.8, -0.45, -2], axis: [0, 0, 1], radius: 0.05, length: 3}
  - {name: ball, type: sphere, center: [1.6, -0.4, -1.7], radius: 0.2}
  - {name: far_ball, type: sphere, center: [-6, 0, -2], radius: 0.5}
  - {name: rock, type: mesh, file: ../assets/boulder.obj, position: [2.6, 0.2, -2.2], scale: 0.6}
mission: {speed: 0.1, depth: 2.0, bearing_deg: 0, avoidance: {}}
simulation: {duration: 12, dt: 0.001}
)";
  const model::Model m = world::load_world_string(yaml, "<test>", SNOOKIE_WORLDS_DIR);
  const model::Vehicle& v = m.vehicle;
  Data d = make_data(m);
  double expected = std::numeric_limits<double>::infinity();
  const long steps = std::lround(m.sim.duration / m.sim.dt);
  long ticks = 0;
  for (long k = 0; k < steps && !d.done; ++k) {
    if (d.step_count >= d.next_control_step) {  // the controller runs in this step, at this pose
      ++ticks;
      const double half = 0.5 * v.params.length - v.params.radius;
      const math::Vec3 centre = d.p_WB + d.q_WB * v.r_GB, axis = d.q_WB * math::Vec3::UnitX();
      for (const geometry::Obstacle& o : m.obstacles) {
        int hint = -1;
        const double a = geometry::nearest_surface_to_segment(o.shape, centre - half * axis,
                                                              centre + half * axis, hint)
                             .distance;
        expected = std::min(expected, a - v.params.radius);
      }
    }
    step(m, d);
    ASSERT_EQ(d.outcome.min_clearance, expected) << "t = " << d.t;
  }
  EXPECT_GT(ticks, 1000);
  EXPECT_LT(d.outcome.min_clearance, 0.5);  // the near obstacles, not the floor, set it
}

}  // namespace
}  // namespace snookie::sim
