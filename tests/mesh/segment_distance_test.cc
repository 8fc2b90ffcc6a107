#include "mesh/segment_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh/mesh_query.h"
#include "tests/support/shapes.h"

namespace snookie::mesh {
namespace {

using math::Vec3;

// The reference: the distance from a point moving along a segment to a convex set (a triangle,
// a box) is a convex function of the parameter, so a ternary search of the point-to-set
// distance finds its least value, independently of the feature pairs the function under test
// enumerates.
template <typename F>
double least_by_ternary_search(const F& distance2) {
  double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (distance2(m1) < distance2(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min({distance2(0.5 * (lo + hi)), distance2(0.0), distance2(1.0)});
}

double point_box_distance2(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (p - p.cwiseMax(lo).cwiseMin(hi)).squaredNorm();
}

// Random segments near random triangles: ends on both sides of the plane, segments parallel
// to it, along an edge's direction, of zero length, and through the triangle.
TEST(SegmentDistance, SegmentToTriangleIsTheLeastPointDistanceAlongIt) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  auto random_vec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  int crossing = 0, parallel = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 a = random_vec(), b = random_vec(), c = random_vec();
    Vec3 p0 = 1.5 * random_vec(), p1 = 1.5 * random_vec();
    const int kind = i % 5;
    const Vec3 n = (b - a).cross(c - a).normalized();
    if (kind == 1) p1 = p0 + (p1 - p0) - (p1 - p0).dot(n) * n;  // parallel to the plane
    if (kind == 2) p1 = p0 + 0.8 * (b - a);                     // along an edge's direction
    if (kind == 3) p1 = p0;                                     // a point
    if (kind == 4) {                                            // through a point of the triangle
      const double w1 = 0.5 * (u(rng) + 1), w2 = 0.5 * (1 - w1) * (u(rng) + 1);
      const Vec3 on = a + w1 * (b - a) + w2 * (c - a);
      p0 = on + 0.5 * (u(rng) + 1.01) * n + 0.2 * random_vec();
      p1 = on - 1.01 * (p0 - on);
    }
    const SegmentTrianglePoint r = closest_segment_triangle(p0, p1, a, b, c);
    const double want = least_by_ternary_search([&](double s) {
      const Vec3 x = p0 + s * (p1 - p0);
      return (x - closest_point_on_triangle(x, a, b, c).point).squaredNorm();
    });
    ASSERT_NEAR(std::sqrt(r.distance2), std::sqrt(want), 1e-9) << "case " << i;
    // The parameter and the point it reports give that distance.
    const Vec3 x = p0 + r.s * (p1 - p0);
    ASSERT_NEAR((x - r.on_triangle.point).squaredNorm(), r.distance2, 1e-12);
    ASSERT_GE(r.s, 0.0);
    ASSERT_LE(r.s, 1.0);
    crossing += r.distance2 == 0;
    parallel += kind == 1;
  }
  EXPECT_GT(crossing, 3000);  // segments through triangles were among them
  EXPECT_GT(parallel, 3000);
}

TEST(SegmentDistance, SegmentToBoxIsTheLeastPointDistanceAlongIt) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  auto random_vec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  int through = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 c = 0.5 * random_vec(), h = 0.5 * random_vec().cwiseAbs() + Vec3::Constant(0.01);
    const Vec3 lo = c - h, hi = c + h;
    Vec3 p0 = 2 * random_vec(), p1 = 2 * random_vec();
    if (i % 4 == 1) p1.z() = p0.z();                     // in a plane parallel to two faces
    if (i % 4 == 2) p1 = p0 + Vec3(0.7 * u(rng), 0, 0);  // along an axis
    if (i % 4 == 3) p1 = p0;
    double s = -1;
    const double got = segment_box_distance2(p0, p1, lo, hi, &s);
    const double want = least_by_ternary_search(
        [&](double t) { return point_box_distance2(p0 + t * (p1 - p0), lo, hi); });
    ASSERT_NEAR(std::sqrt(got), std::sqrt(want), 1e-9) << "case " << i;
    ASSERT_NEAR(point_box_distance2(p0 + s * (p1 - p0), lo, hi), got, 1e-12);
    through += got == 0;
  }
  EXPECT_GT(through, 300);  // segments through boxes were among them
}

}  // namespace
}  // namespace snookie::mesh
