// The meshes made in code against their closed forms.
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace snookie::mesh {
namespace {

TEST(Shapes, IcosphereHasItsCountsAndItsVerticesOnTheSphere) {
  for (int s = 0; s <= 3; ++s) {
    const TriangleMesh m = icosphere(2.0, s);
    const std::size_t f = 20 * (std::size_t{1} << (2 * s));
    EXPECT_EQ(m.triangles.size(), f);
    EXPECT_EQ(m.vertices.size(), f / 2 + 2);  // Euler: V - E + F = 2 with E = 3F/2
    for (const math::Vec3& v : m.vertices) EXPECT_NEAR(v.norm(), 2.0, 1e-14);
    EXPECT_TRUE(is_closed(m));
    // Inscribed in the sphere, and closer to it the finer it is.
    const double sphere = 4.0 / 3.0 * std::numbers::pi * 8;
    EXPECT_GT(signed_volume(m), 0);
    EXPECT_LT(signed_volume(m), sphere);
  }
  const double ball = 4.0 / 3.0 * std::numbers::pi * 8;
  EXPECT_NEAR(signed_volume(icosphere(2.0, 5)), ball, 1e-3 * ball);
}

TEST(Shapes, BoxHasEightCornersAndFacesOutwards) {
  const TriangleMesh m = box_mesh({0.5, 1, 2});
  EXPECT_EQ(m.vertices.size(), 8U);
  EXPECT_EQ(m.triangles.size(), 12U);
  EXPECT_NEAR(signed_volume(m), 8.0, 1e-12);
}

// Closed, facing outwards, and enclosing the prism's volume: n/2 · r² sin(2π/n) · height.
TEST(Shapes, CylinderIsAClosedPrismOfItsSectors) {
  for (const int n : {3, 16, 2000}) {
    const TriangleMesh m = cylinder_mesh(0.5, 0.25, n);
    EXPECT_EQ(m.triangles.size(), 4U * static_cast<unsigned>(n));
    EXPECT_TRUE(is_closed(m));
    const double area = n / 2.0 * 0.25 * std::sin(2 * std::numbers::pi / n);
    EXPECT_NEAR(signed_volume(m), area * 0.5, 1e-12) << n;
  }
}

}  // namespace
}  // namespace snookie::mesh
