#include "render/scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/shapes.h"

namespace snookie::render {
namespace {

using math::Vec3;

Vec3 at(const SceneVertex& v) { return {v.position[0], v.position[1], v.position[2]}; }

double area(const Scene& s) {
  double a = 0;
  auto tri = [&a](const Vec3& p, const Vec3& q, const Vec3& r) {
    a += 0.5 * (q - p).cross(r - p).norm();
  };
  for (const auto* t : {&s.triangles, &s.open_triangles}) {
    for (size_t i = 0; i + 2 < t->size(); i += 3)
      tri(at((*t)[i]), at((*t)[i + 1]), at((*t)[i + 2]));
  }
  for (const auto* ix : {&s.indices, &s.open_indices}) {
    for (size_t i = 0; i + 2 < ix->size(); i += 3) {
      tri(at(s.indexed_vertices[(*ix)[i]]), at(s.indexed_vertices[(*ix)[i + 1]]),
          at(s.indexed_vertices[(*ix)[i + 2]]));
    }
  }
  return a;
}

TEST(Scene, PlaneClippedToABoxHasTheSectionsArea) {
  // z = 0.3 through the box [-1, 1] × [-2, 2] × [0, 1]: a 2 × 4 rectangle.
  Scene s;
  add_plane_in_box(s, {0, 0, 0.3}, Vec3::UnitZ(), {-1, -2, 0}, {1, 2, 1}, {200, 200, 200, 255});
  EXPECT_NEAR(area(s), 8.0, 1e-5);
  // The diagonal plane x + y = 0 through the unit cube [-1, 1]³: a 2√2 × 2 rectangle.
  Scene d;
  add_plane_in_box(d, Vec3::Zero(), Vec3(1, 1, 0), Vec3::Constant(-1), Vec3::Constant(1),
                   {200, 200, 200, 255});
  EXPECT_NEAR(area(d), 4 * std::sqrt(2.0), 1e-5);
  // A plane that misses the box adds nothing.
  Scene m;
  add_plane_in_box(m, {0, 0, 5}, Vec3::UnitZ(), Vec3::Constant(-1), Vec3::Constant(1),
                   {200, 200, 200, 255});
  EXPECT_TRUE(m.open_triangles.empty());
}

TEST(Scene, CapsuleVerticesLieOnTheCapsule) {
  // Every vertex is one radius from the axis segment, whatever the orientation.
  const Vec3 c(1, -2, 0.5);
  const math::Quat q = math::quat_from_rpy(0.2, -0.4, 1.1);
  const double r = 0.125, L = 0.74;
  Scene s;
  add_capsule(s, c, q, r, L, {255, 0, 0, 255}, 32);
  ASSERT_FALSE(s.triangles.empty());
  const Vec3 axis = q * Vec3::UnitX();
  for (const SceneVertex& v : s.triangles) {
    const Vec3 p = at(v) - c;
    const double t = std::clamp(p.dot(axis), -(L / 2 - r), L / 2 - r);
    EXPECT_NEAR((p - t * axis).norm(), r, 1e-6);
    const Vec3 n(v.normal[0], v.normal[1], v.normal[2]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);
    EXPECT_GT(n.dot(p - t * axis), 0);  // normals point out
  }
}

TEST(Scene, SphereAreaConvergesToFourPiRSquared) {
  Scene s;
  add_sphere(s, {0, 0, 0}, 2.0, {0, 0, 255, 255}, 64);
  EXPECT_NEAR(area(s), 4 * M_PI * 4, 4 * M_PI * 4 * 2e-3);
}

// The geometric normal (b - a) × (c - a) of every closed triangle agrees with its vertex
// normals: counter-clockwise seen from outside, as back-face culling assumes.
void expect_counter_clockwise_outside(const Scene& s, const char* what) {
  ASSERT_FALSE(s.triangles.empty() && s.indices.empty()) << what;
  auto check = [&](const SceneVertex& a, const SceneVertex& b, const SceneVertex& c) {
    const Vec3 g = (at(b) - at(a)).cross(at(c) - at(a));
    if (g.norm() < 1e-12) return;  // a sliver at a pole
    Vec3 n = Vec3::Zero();
    for (const SceneVertex* v : {&a, &b, &c}) n += Vec3(v->normal[0], v->normal[1], v->normal[2]);
    EXPECT_GT(g.normalized().dot(n.normalized()), 0.5) << what;
  };
  for (size_t i = 0; i + 2 < s.triangles.size(); i += 3)
    check(s.triangles[i], s.triangles[i + 1], s.triangles[i + 2]);
  for (size_t i = 0; i + 2 < s.indices.size(); i += 3) {
    check(s.indexed_vertices[s.indices[i]], s.indexed_vertices[s.indices[i + 1]],
          s.indexed_vertices[s.indices[i + 2]]);
  }
}

TEST(Scene, ClosedSurfacesTurnCounterClockwiseSeenFromOutside) {
  const math::Quat q = math::quat_from_rpy(0.3, -0.5, 2.0);
  const Rgba c{200, 200, 200, 255};
  Scene sphere, box, cylinder, capsule, arrow, mesh;
  add_sphere(sphere, {1, 2, 3}, 0.5, c, 16);
  add_box(box, {1, 2, 3}, q, {0.1, 0.2, 0.3}, c);
  add_cylinder(cylinder, {1, 2, 3}, {0.2, -1, 0.5}, 0.3, 1.2, c, 24);
  add_capsule(capsule, {1, 2, 3}, q, 0.1, 0.8, c, 24);
  add_arrow(arrow, {1, 2, 3}, {0, 1, 1}, 0.6, 0.012, c);
  mesh::TriangleMesh ball = mesh::icosphere(0.7, 2);
  mesh::classify(ball);
  ASSERT_TRUE(ball.closed);
  add_mesh(mesh, ball, c);
  expect_counter_clockwise_outside(sphere, "sphere");
  expect_counter_clockwise_outside(box, "box");
  expect_counter_clockwise_outside(cylinder, "cylinder");
  expect_counter_clockwise_outside(capsule, "capsule");
  expect_counter_clockwise_outside(arrow, "arrow");
  expect_counter_clockwise_outside(mesh, "closed mesh");
  for (const Scene* s : {&sphere, &box, &cylinder, &capsule, &arrow, &mesh}) {
    EXPECT_TRUE(s->open_triangles.empty() && s->open_indices.empty());
  }
}

TEST(Scene, PlanesLoneTrianglesAndOpenMeshesAreTwoSided) {
  const Rgba c{200, 200, 200, 255};
  Scene s;
  add_plane_patch(s, Vec3::Zero(), Vec3::UnitZ(), 1, c);
  add_plane_in_box(s, Vec3::Zero(), Vec3::UnitX(), Vec3::Constant(-1), Vec3::Constant(1), c);
  add_triangle(s, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), c);
  mesh::TriangleMesh sheet;
  sheet.vertices = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  sheet.triangles = {{0, 1, 2}};
  mesh::classify(sheet);
  ASSERT_FALSE(sheet.closed);
  add_mesh(s, sheet, c);
  EXPECT_TRUE(s.triangles.empty());
  EXPECT_TRUE(s.indices.empty());
  EXPECT_EQ(s.open_triangles.size(), 3U * (2 + 4 + 1));
  EXPECT_EQ(s.open_indices.size(), 3U);
  EXPECT_EQ(s.triangle_count(), 8U);
}

TEST(Scene, FreezeSharesTheGeometryAndKeepsTheSettings) {
  Scene s;
  s.fog = false;
  s.lines_on_top = true;
  s.line_width_px = 5;
  add_sphere(s, Vec3::Zero(), 1, {255, 0, 0, 255}, 8);
  add_line(s, Vec3::Zero(), Vec3::UnitX(), {0, 255, 0, 255});
  const size_t triangles = s.triangle_count();
  const Scene frozen = freeze(std::move(s));
  EXPECT_FALSE(frozen.fog);
  EXPECT_TRUE(frozen.lines_on_top);
  EXPECT_EQ(frozen.line_width_px, 5);
  EXPECT_TRUE(frozen.indices.empty() && frozen.lines.empty());
  ASSERT_TRUE(frozen.base);
  EXPECT_EQ(frozen.base->lines.size(), 2U);
  Scene frame = frozen;  // what a video does at every frame
  add_box(frame, Vec3::Zero(), math::Quat::Identity(), Vec3::Constant(0.1), {0, 0, 255, 255});
  EXPECT_EQ(frame.base, frozen.base);
  EXPECT_EQ(frame.triangle_count(), triangles + 12);
  EXPECT_EQ(frozen.triangle_count(), triangles);
}

}  // namespace
}  // namespace snookie::render
