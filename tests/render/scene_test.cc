#include "render/scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snookie::render {
namespace {

using math::Vec3;

Vec3 at(const SceneVertex& v) { return {v.position[0], v.position[1], v.position[2]}; }

double area(const Scene& s) {
  double a = 0;
  auto tri = [&a](const Vec3& p, const Vec3& q, const Vec3& r) { a += 0.5 * (q - p).cross(r - p).norm(); };
  for (size_t i = 0; i + 2 < s.triangles.size(); i += 3) tri(at(s.triangles[i]), at(s.triangles[i + 1]), at(s.triangles[i + 2]));
  for (size_t i = 0; i + 2 < s.indices.size(); i += 3) {
    tri(at(s.indexed_vertices[s.indices[i]]), at(s.indexed_vertices[s.indices[i + 1]]), at(s.indexed_vertices[s.indices[i + 2]]));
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
  add_plane_in_box(d, Vec3::Zero(), Vec3(1, 1, 0), Vec3::Constant(-1), Vec3::Constant(1), {200, 200, 200, 255});
  EXPECT_NEAR(area(d), 4 * std::sqrt(2.0), 1e-5);
  // A plane that misses the box adds nothing.
  Scene m;
  add_plane_in_box(m, {0, 0, 5}, Vec3::UnitZ(), Vec3::Constant(-1), Vec3::Constant(1), {200, 200, 200, 255});
  EXPECT_TRUE(m.triangles.empty());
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

}  // namespace
}  // namespace snookie::render
