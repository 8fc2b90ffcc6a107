#include "physics/bullet_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <variant>

#include "mesh/mesh_query.h"
#include "mesh/shapes.h"
#include "world/world_file.h"

namespace snookie::physics {
namespace {

using math::Quat;
using math::Vec3;

model::Model snookie_in_open_water() {
  return world::load_world_string("vehicle: {file: vehicles/snookie.yaml}\n", "<test>",
                                  SNOOKIE_WORLDS_DIR);
}

// A rotated hull spinning about an axis that is no principal axis of its (far from spherical)
// inertia: a gyroscopic term would change ω here.
BodyState tumbling_start() {
  BodyState s;
  s.p_WB = Vec3(0.4, -1.2, -3.0);
  s.q_WB = math::quat_from_rpy(0.3, -0.4, 1.1);
  s.v_W = Vec3(0.25, -0.1, 0.05);
  s.w_W = Vec3(0.5, -1.2, 2.0);
  return s;
}

// Semi-implicit (symplectic) Euler as Bullet integrates a free body: velocities first,
//   v' = v + a dt,  ω' = ω + α dt,
// then the pose with the new velocities: p' = p + v' dt, and q' = exp(ω' dt) q with the
// rotation vector ω' dt in world axes.
BodyState semi_implicit_euler(const BodyState& s, double dt, const Vec3& a, const Vec3& alpha) {
  BodyState n;
  n.v_W = s.v_W + a * dt;
  n.w_W = s.w_W + alpha * dt;
  n.p_WB = s.p_WB + n.v_W * dt;
  const double angle = n.w_W.norm() * dt;
  const Quat turn =
      angle > 0 ? Quat(Eigen::AngleAxisd(angle, n.w_W.normalized())) : Quat::Identity();
  n.q_WB = (turn * s.q_WB).normalized();
  return n;
}

// Rounding of a handful of double operations on O(1) numbers; 1e-12 is far below any physical
// effect (a gyroscopic term or a doubled force would show at 1e-4 here).
constexpr double kTol = 1e-12;

void expect_state_near(const BodyState& got, const BodyState& want, double tol) {
  EXPECT_NEAR((got.v_W - want.v_W).norm(), 0, tol);
  EXPECT_NEAR((got.w_W - want.w_W).norm(), 0, tol);
  EXPECT_NEAR((got.p_WB - want.p_WB).norm(), 0, tol);
  EXPECT_NEAR(got.q_WB.angularDistance(want.q_WB), 0, tol);
}

TEST(BulletWorld, SetStateRoundTrips) {
  const model::Model m = snookie_in_open_water();
  BulletWorld w(m);
  const BodyState s = tumbling_start();
  w.set_state(s);
  expect_state_near(w.state(), s, kTol);
  EXPECT_TRUE(w.contacts().empty());
}

TEST(BulletWorld, OneStepGivesExactlyTheRequestedAccelerations) {
  const model::Model m = snookie_in_open_water();
  BulletWorld w(m);
  const BodyState s0 = tumbling_start();
  w.set_state(s0);
  const double dt = 1e-3;
  const Vec3 a(0.3, -0.2, 0.5), alpha(1.0, 2.0, -0.5);  // [m/s²], [rad/s²]
  w.step(dt, a, alpha);
  const BodyState s1 = w.state();
  EXPECT_NEAR((s1.v_W - s0.v_W - a * dt).norm(), 0, kTol);
  EXPECT_NEAR((s1.w_W - s0.w_W - alpha * dt).norm(), 0, kTol);
  expect_state_near(s1, semi_implicit_euler(s0, dt, a, alpha), kTol);
}

TEST(BulletWorld, ForcesDoNotPileUpAcrossSteps) {
  // 200 steps with accelerations that change every step, then 100 with none: each step's
  // velocity change is that step's a·dt and α·dt, nothing carried over.
  const model::Model m = snookie_in_open_water();
  BulletWorld w(m);
  BodyState expected = tumbling_start();
  w.set_state(expected);
  const double dt = 2e-3;
  double worst_v = 0, worst_pose = 0;
  for (int k = 0; k < 300; ++k) {
    const double s = k < 200 ? 1.0 : 0.0;
    const Vec3 a = s * Vec3(std::sin(0.1 * k), 0.5 * std::cos(0.07 * k), -0.3);
    const Vec3 alpha = s * Vec3(2 * std::cos(0.05 * k), -1.0, std::sin(0.2 * k));
    const BodyState before = w.state();
    w.step(dt, a, alpha);
    const BodyState after = w.state();
    worst_v = std::max(worst_v, (after.v_W - before.v_W - a * dt).norm());
    worst_v = std::max(worst_v, (after.w_W - before.w_W - alpha * dt).norm());
    expected = semi_implicit_euler(expected, dt, a, alpha);
    worst_pose = std::max(worst_pose, (after.p_WB - expected.p_WB).norm());
    worst_pose = std::max(worst_pose, after.q_WB.angularDistance(expected.q_WB));
  }
  EXPECT_LT(worst_v, kTol);
  // 300 steps of the same recursion accumulate rounding: still ~1e-13.
  EXPECT_LT(worst_pose, 1e-11);
}

TEST(BulletWorld, NoGyroscopicTermForAFreeSpinningHull) {
  // With no applied acceleration the world angular velocity must stay exactly constant, though
  // the hull turns through 4.8 rad and ω is no principal axis. (A free rigid body
  // would keep its angular momentum instead and ω would wander: Bullet's gyroscopic term.)
  const model::Model m = snookie_in_open_water();
  BulletWorld w(m);
  const BodyState s0 = tumbling_start();
  w.set_state(s0);
  BodyState expected = s0;
  for (int k = 0; k < 2000; ++k) {
    w.step(1e-3, Vec3::Zero(), Vec3::Zero());
    expected = semi_implicit_euler(expected, 1e-3, Vec3::Zero(), Vec3::Zero());
  }
  const BodyState s = w.state();
  EXPECT_NEAR((s.w_W - s0.w_W).norm(), 0, kTol);
  EXPECT_NEAR((s.v_W - s0.v_W).norm(), 0, kTol);
  EXPECT_GT(s.q_WB.angularDistance(s0.q_WB), 1.0);  // it did turn
  EXPECT_NEAR(s.q_WB.angularDistance(expected.q_WB), 0, 1e-10);
  EXPECT_NEAR((s.p_WB - (s0.p_WB + 2.0 * s0.v_W)).norm(), 0, 1e-10);
}

// One step from rest, the hull's nose 1 mm into obstacle 0's face, a plane x = x_face facing
// -x: the contact is there, 1 mm deep.
void expect_nose_contact(const model::Model& m, double x_face) {
  BulletWorld w(m);
  w.step(1e-3, Vec3::Zero(), Vec3::Zero());
  ASSERT_FALSE(w.contacts().empty());
  const ContactPoint& c = w.contacts().front();
  EXPECT_EQ(c.obstacle, 0);
  EXPECT_NEAR(c.distance, -0.001, 1e-9);
  EXPECT_NEAR(c.point_W.x(), x_face, 1e-9);
  EXPECT_NEAR((c.normal_W - Vec3(-1, 0, 0)).norm(), 0, 1e-9);
}

TEST(BulletWorld, ContactsWithAWallAreReportedOnlyWhenTouching) {
  // A wall 1 cm beyond the nose tip: no contact (Bullet's manifold already holds points there);
  // moved into the nose by 1 mm, one contact with the wall's index, the point on the wall, the
  // normal towards the hull and distance -1 mm.
  // (A world file may not start the hull touching a wall, so the wall is moved in afterwards.)
  auto world_with_wall = [](double x_wall) {
    model::Model m = world::load_world_string(
        "vehicle: {file: vehicles/snookie.yaml}\nobstacles:\n"
        "  - {name: w, type: wall, point: [1, 0, 0], normal: [-1, 0, 0]}\n",
        "<test>", SNOOKIE_WORLDS_DIR);
    std::get<world::Wall>(m.obstacles[0].shape).point.x() = x_wall;
    return m;
  };
  const double tip = 0.37;  // L/2
  {
    const model::Model m = world_with_wall(tip + 0.01);
    BulletWorld w(m);
    w.step(1e-3, Vec3::Zero(), Vec3::Zero());
    EXPECT_TRUE(w.contacts().empty());
  }
  {
    const model::Model m = world_with_wall(tip - 0.001);
    expect_nose_contact(m, tip - 0.001);
  }
}


TEST(BulletWorld, ContactsWithAMeshAreReportedOnlyWhenTouching) {
  // The same as for the wall, with a closed slab mesh whose face is the wall's plane; Bullet
  // collides the hull with the mesh's own triangles (no margin), so the numbers are the wall's.
  auto world_with_slab = [](double x_face) {
    model::Model m = world::load_world_string("vehicle: {file: vehicles/snookie.yaml}\n", "<test>",
                                              SNOOKIE_WORLDS_DIR);
    mesh::TriangleMesh slab = mesh::box_mesh(Vec3(0.25, 1, 1));
    for (Vec3& v : slab.vertices) v.x() += x_face + 0.25;
    world::Mesh shape;
    shape.query = std::make_shared<const mesh::MeshQuery>(
        std::make_shared<const mesh::TriangleMesh>(std::move(slab)));
    m.obstacles.push_back({"slab", shape});
    return m;
  };
  const double tip = 0.37;  // L/2
  {
    BulletWorld w(world_with_slab(tip + 0.01));
    w.step(1e-3, Vec3::Zero(), Vec3::Zero());
    EXPECT_TRUE(w.contacts().empty());
  }
  {
    expect_nose_contact(world_with_slab(tip - 0.001), tip - 0.001);
  }
}

// Bullet's quantized mesh tree holds 2^21 triangles; a mesh with more (the loader allows 5
// million) gets the plain tree. A mesh of 2 101 252 triangles: a fine sheet of 2 101 250 out of
// the way, then a 1 m square in the wall's plane, 1 mm into the hull's nose, as triangles
// 2 101 250 and 2 101 251. The contact is found (with the quantized tree Bullet read a mesh
// part that does not exist, and crashed). Not in a sanitizer build, where the 1.2 GB and the
// build time of such a mesh would dominate the suite.
TEST(BulletWorld, MeshesPastTwoMillionTrianglesCollide) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "a 2-million-triangle mesh is too heavy for a sanitizer build";
#endif
  const int n = 1025;  // the sheet's quads per side: 2·1025² triangles, 5 m aside
  mesh::TriangleMesh m;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) m.vertices.emplace_back(0, 5 + 1.0 * j / n, 1.0 * i / n);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  }
  const double tip = 0.37, x_face = tip - 0.001;
  const int s = static_cast<int>(m.vertices.size());
  for (const double y : {-0.5, 0.5}) {
    for (const double z : {-0.5, 0.5}) m.vertices.emplace_back(x_face, y, z);
  }
  m.triangles.push_back({s, s + 1, s + 3});
  m.triangles.push_back({s, s + 3, s + 2});
  ASSERT_GT(m.triangles.size(), std::size_t{1} << 21);
  model::Model model = world::load_world_string("vehicle: {file: vehicles/snookie.yaml}\n", "<test>", SNOOKIE_WORLDS_DIR);
  world::Mesh shape;
  shape.query = std::make_shared<const mesh::MeshQuery>(std::make_shared<const mesh::TriangleMesh>(std::move(m)));
  ASSERT_GE(shape.query->nearest(Vec3(tip, 0, 0)).triangle, 1 << 21);
  model.obstacles.push_back({"sheets", shape});
  expect_nose_contact(model, x_face);
}

}  // namespace
}  // namespace snookie::physics
