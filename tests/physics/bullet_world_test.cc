#include "physics/bullet_world.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <variant>

#include "geometry/nearest_surface.h"
#include "mesh/mesh_query.h"
#include "tests/support/shapes.h"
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

// Appends to `m` the square [corner.y, corner.y + side] × [corner.z, corner.z + side] in the
// plane x = corner.x, as n × n quads of two triangles each, facing -x.
void append_sheet(mesh::TriangleMesh& m, const Vec3& corner, double side, int n) {
  const int s = static_cast<int>(m.vertices.size());
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) m.vertices.push_back(corner + Vec3(0, side * j / n, side * i / n));
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int a = s + i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  }
}

model::Model snookie_with_mesh(mesh::TriangleMesh m, const std::string& name = "mesh") {
  model::Model model = snookie_in_open_water();
  geometry::Mesh shape;
  shape.query = std::make_shared<const mesh::MeshQuery>(
      std::make_shared<const mesh::TriangleMesh>(std::move(m)));
  model.obstacles.push_back({name, shape});
  return model;
}

const mesh::MeshQuery& mesh_of(const model::Model& m, int obstacle) {
  return *std::get<geometry::Mesh>(m.obstacles[obstacle].shape).query;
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
    std::get<geometry::Wall>(m.obstacles[0].shape).point.x() = x_wall;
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
    mesh::TriangleMesh slab = mesh::box_mesh(Vec3(0.25, 1, 1));
    for (Vec3& v : slab.vertices) v.x() += x_face + 0.25;
    return snookie_with_mesh(std::move(slab), "slab");
  };
  const double tip = 0.37;  // L/2
  {
    BulletWorld w(world_with_slab(tip + 0.01));
    w.step(1e-3, Vec3::Zero(), Vec3::Zero());
    EXPECT_TRUE(w.contacts().empty());
  }
  { expect_nose_contact(world_with_slab(tip - 0.001), tip - 0.001); }
}

// Bullet keeps four contact points per manifold, and by its own rule a new point replaces the
// kept one nearest to it (within about 7 mm on the hull) however shallow it is. Against
// triangles smaller than that the deepest point was lost: a sheet of 4 mm or 1 mm triangles
// 1 mm into the nose gave no contact at all. Each sheet here (0.4 m square, its grid shifted off
// the hull's axis) gives the contact a wall gives, 1 mm deep, whatever its triangles' size.
TEST(BulletWorld, AContactWithAFineMeshIsItsDeepestPoint) {
  const double tip = 0.37, x_face = tip - 0.001;
  for (const double h : {0.02, 0.004, 0.001}) {  // the grid's spacing [m]
    SCOPED_TRACE("triangles of " + std::to_string(h) + " m");
    mesh::TriangleMesh m;
    const int n = static_cast<int>(std::lround(0.4 / h));
    append_sheet(m, Vec3(x_face, -0.2 + 0.123 * h, -0.2 + 0.0861 * h), 0.4, n);
    expect_nose_contact(snookie_with_mesh(std::move(m)), x_face);
  }
}

// The hull at 0.5 m/s, pushed on at 0.5 m/s², into an icosphere of 0.5 m radius, head-on and off
// its centre, turned and not: it must stop at the mesh's surface as at a sphere primitive (where
// Bullet's speculative contacts leave a gap of under 1 µm). The penetration is measured by the
// mesh query, not by Bullet: the smallest signed distance from 41 points along the hull's axis,
// less its radius. Before the hull's box reached out by the contact threshold, a triangle came
// into Bullet's view only once the box touched it, often one step too late: 0.12–0.19 mm
// head-on into 5 mm triangles; with the deepest point lost as well, up to 5 mm at 327 680
// triangles.
TEST(BulletWorld, TheHullStopsAtAFineMeshAsAtTheSphereItModels) {
  const double a = 0.125, half_axis = 0.37 - a;
  for (const int subdivisions : {5, 6}) {  // 20 480 and 81 920 triangles, 5 and 2.5 mm edges
    const Vec3 centre(0.37 + 0.5 + 0.05, 0, 0.013);
    mesh::TriangleMesh sphere = mesh::icosphere(0.5, subdivisions);
    for (Vec3& v : sphere.vertices) v += centre;
    const model::Model model = snookie_with_mesh(std::move(sphere));
    for (const double y : {0.0, 0.3, 0.55}) {
      for (const double yaw : {0.0, 0.5}) {
        SCOPED_TRACE(std::to_string(subdivisions) + " subdivisions, y " + std::to_string(y) +
                     ", yaw " + std::to_string(yaw));
        BulletWorld w(model);
        BodyState s;
        s.p_WB = Vec3(0, -y, 0);
        s.q_WB = math::quat_from_rpy(0, 0, yaw);
        s.v_W = Vec3(0.5, 0, 0);
        w.set_state(s);
        double deepest = 1;
        int contact_steps = 0;
        for (int i = 0; i < 800 && contact_steps < 50; ++i) {
          w.step(1e-3, Vec3(0.5, 0, 0), Vec3::Zero());
          const BodyState b = w.state();
          for (int k = 0; k <= 40; ++k) {
            const Vec3 p = b.p_WB + b.q_WB * Vec3(half_axis * (k / 20.0 - 1), 0, 0);
            deepest = std::min(deepest, mesh_of(model, 0).nearest(p).distance - a);
          }
          contact_steps += !w.contacts().empty();
        }
        EXPECT_GT(contact_steps, 0);  // it did reach the mesh
        EXPECT_GT(deepest, -1e-6);
        EXPECT_LT(deepest, 1e-6);
      }
    }
  }
}

// One step from rest with the hull's axis along `dir` and its nose sphere's centre at `nose`:
// the smallest distance of the contacts reported (1 when there are none) [m].
double deepest_contact_pointing_into(const model::Model& m, const Vec3& nose, const Vec3& dir) {
  BodyState s;
  s.q_WB = math::Quat::FromTwoVectors(Vec3::UnitX(), dir);
  s.p_WB = nose - s.q_WB * Vec3(0.37 - 0.125, 0, 0);
  BulletWorld w(m);
  w.set_state(s);
  w.step(1e-3, Vec3::Zero(), Vec3::Zero());
  double deepest = 1;
  for (const ContactPoint& c : w.contacts()) deepest = std::min(deepest, c.distance);
  return deepest;
}

// The hull's nose 0.2 mm into each mesh of the rocks world at 60 random surface points, the hull
// pointing into the surface: a contact is found, as deep as the mesh query says the nose is.
// Before the deepest point was kept, 11–20 of 300 such touches on the boulders and 57–75 of 300
// on the pillars went unreported.
TEST(BulletWorld, TouchesOnTheRocksMeshesAreFoundAtTheirDepth) {
  const model::Model rocks = world::load_world(SNOOKIE_WORLDS_DIR "/rocks.yaml");
  const double a = 0.125, depth = 2e-4;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int meshes = 0;
  for (const geometry::Obstacle& o : rocks.obstacles) {
    const auto* shape = std::get_if<geometry::Mesh>(&o.shape);
    if (shape == nullptr) continue;
    ++meshes;
    model::Model m = snookie_in_open_water();
    m.obstacles.push_back(o);
    const mesh::TriangleMesh& tm = shape->query->mesh();
    int missed = 0;
    for (int t = 0; t < 60; ++t) {
      const std::array<int, 3>& tri = tm.triangles[rng() % tm.triangles.size()];
      double b1 = u(rng), b2 = u(rng);
      if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
      const Vec3& v0 = tm.vertices[tri[0]];
      const Vec3 p = v0 + b1 * (tm.vertices[tri[1]] - v0) + b2 * (tm.vertices[tri[2]] - v0);
      const Vec3 n = shape->query->nearest(p).normal;
      const Vec3 nose = p + (a - depth) * n;
      const double reported = deepest_contact_pointing_into(m, nose, -n);
      if (reported > 0) {
        ++missed;
        continue;
      }
      const double expected = shape->query->nearest(nose).distance - a;  // ≤ -0.2 mm
      EXPECT_NEAR(reported, expected, 1e-9) << o.name << " at " << p.transpose();
    }
    EXPECT_EQ(missed, 0) << o.name;
  }
  EXPECT_EQ(meshes, 5);
}

// The nose 0.2 mm into a box near its edges and corners, and into a cylinder near its rims,
// from directions between the faces' normals, 100 poses each: a contact is found, as deep as
// the nearest-surface query says the nose is (within 1e-9 m). With Bullet's edges rounded by a
// 1 mm margin, 297 of 300 such box touches and 224 of 300 cylinder touches went unreported.
TEST(BulletWorld, TouchesAtBoxEdgesAndCylinderRimsAreFoundAtTheirDepth) {
  const double a = 0.125, depth = 2e-4;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const Vec3 c(2, 1, -1);
  const math::Quat rot = math::quat_from_rpy(0.3, 0.2, 0.7);
  for (const bool box : {true, false}) {
    SCOPED_TRACE(box ? "box" : "cylinder");
    int missed = 0;
    for (int t = 0; t < 100; ++t) {
      model::Model m = snookie_in_open_water();
      Vec3 p, n;
      if (box) {
        geometry::Box b;
        b.center = c, b.rotation = rot, b.half_extents = Vec3(0.3, 0.2, 0.4);
        // On an edge (two coordinates at their faces) or a corner (three), the direction a
        // random blend of those faces' normals.
        Vec3 l(u(rng), u(rng), u(rng)), nl = Vec3::Zero();
        const int ax1 = static_cast<int>(rng() % 3),
                  ax2 = (ax1 + 1 + static_cast<int>(rng() % 2)) % 3;
        const bool corner = rng() % 3 == 0;
        for (int ax = 0; ax < 3; ++ax) {
          if (ax != ax1 && ax != ax2 && !corner) continue;
          const double side = u(rng) > 0 ? 1 : -1;
          l[ax] = side, nl[ax] = side * (0.2 + std::abs(u(rng)));
        }
        p = c + rot * l.cwiseProduct(b.half_extents);
        n = rot * nl.normalized();
        m.obstacles.push_back({"box", b});
      } else {
        geometry::Cylinder cyl;
        cyl.center = c, cyl.axis = rot * Vec3::UnitZ(), cyl.radius = 0.3, cyl.length = 0.8;
        const double angle = 3.14159 * u(rng), side = u(rng) > 0 ? 1 : -1,
                     w = 0.2 + std::abs(u(rng));
        const Vec3 radial(std::cos(angle), std::sin(angle), 0);
        p = c + rot * (0.3 * radial + Vec3(0, 0, 0.4 * side));
        n = rot * (w * radial + (1.2 - w) * side * Vec3::UnitZ()).normalized();
        m.obstacles.push_back({"cylinder", cyl});
      }
      const Vec3 nose = p + (a - depth) * n;
      const double reported = deepest_contact_pointing_into(m, nose, -n);
      if (reported > 0) {
        ++missed;
        continue;
      }
      EXPECT_NEAR(reported, geometry::nearest_surface(m.obstacles[0].shape, nose).distance - a,
                  1e-9)
          << t;
    }
    EXPECT_EQ(missed, 0);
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
  const double tip = 0.37, x_face = tip - 0.001;
  mesh::TriangleMesh m;
  append_sheet(m, Vec3(0, 5, 0), 1, 1025);  // 2·1025² triangles out of the way
  append_sheet(m, Vec3(x_face, -0.5, -0.5), 1, 1);
  ASSERT_GT(m.triangles.size(), std::size_t{1} << 21);
  const model::Model model = snookie_with_mesh(std::move(m), "sheets");
  ASSERT_GE(mesh_of(model, 0).nearest(Vec3(tip, 0, 0)).triangle, 1 << 21);
  expect_nose_contact(model, x_face);
}

}  // namespace
}  // namespace snookie::physics
