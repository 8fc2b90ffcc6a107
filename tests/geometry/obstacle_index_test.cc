// The obstacle index answers exactly what a scan of every bounding sphere answers, for points
// and segments among 10 000 obstacles of every kind (walls included, always in the answer).
#include "geometry/obstacle_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "mesh/mesh_query.h"
#include "tests/support/shapes.h"

namespace snookie::geometry {
namespace {

using math::Vec3;

std::vector<Shape> random_field(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> pos(-50, 50), size(0.01, 2), unit(-1, 1);
  auto ball = std::make_shared<const mesh::MeshQuery>(
      std::make_shared<const mesh::TriangleMesh>(mesh::icosphere(0.5, 1)));
  std::vector<Shape> shapes;
  for (int i = 0; i < n; ++i) {
    const Vec3 c(pos(rng), pos(rng), pos(rng) / 5);
    switch (i % 5) {
      case 0:
        shapes.push_back(Sphere{c, size(rng)});
        break;
      case 1: {
        Box b;
        b.center = c;
        b.half_extents = Vec3(size(rng), size(rng), size(rng));
        b.rotation = math::Quat(Eigen::AngleAxisd(unit(rng) * 3, Vec3::UnitZ()));
        shapes.push_back(b);
        break;
      }
      case 2:
        shapes.push_back(
            Cylinder{c, Vec3(unit(rng), unit(rng), 1).normalized(), size(rng), 4 * size(rng)});
        break;
      case 3: {
        Mesh m;
        m.query = ball;  // bounds of a shared ball: the index sees only spheres
        shapes.push_back(m);
        break;
      }
      default:
        if (i % 2000 == 4) {
          shapes.push_back(Wall{c, Vec3(unit(rng), unit(rng), unit(rng)).normalized()});
        } else {
          shapes.push_back(Sphere{c, 0.1});
        }
    }
  }
  return shapes;
}

double to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + s * ab - p).norm();
}

TEST(ObstacleIndex, AnswersExactlyWhatAScanOfEveryBoundAnswers) {
  std::mt19937_64 rng(20261222);
  const std::vector<Shape> shapes = random_field(rng, 10000);
  std::vector<BoundingSphere> bounds;
  for (const Shape& s : shapes) bounds.push_back(bounding_sphere(s));
  const ObstacleIndex index(bounds);
  ASSERT_EQ(index.size(), 10000u);
  std::uniform_real_distribution<double> pos(-60, 60), reach(0, 8), unit(-1, 1);
  long found = 0;
  for (int q = 0; q < 2000; ++q) {
    const Vec3 p(pos(rng), pos(rng), pos(rng) / 5);
    const double r = q % 100 == 0 ? 200 : reach(rng);  // now and then, everything
    std::vector<int> scan, got;
    for (size_t i = 0; i < bounds.size(); ++i) {
      if (!std::isfinite(bounds[i].radius) || (p - bounds[i].center).norm() <= r + bounds[i].radius)
        scan.push_back(static_cast<int>(i));
    }
    index.near_point(p, r, got);
    ASSERT_EQ(got, scan) << "point query " << q;
    found += static_cast<long>(got.size());

    const Vec3 b = p + 3 * Vec3(unit(rng), unit(rng), unit(rng));
    std::vector<int> seg_scan, seg_got = {-7};  // appended to, not replaced
    for (size_t i = 0; i < bounds.size(); ++i) {
      if (!std::isfinite(bounds[i].radius) ||
          to_segment(bounds[i].center, p, b) <= r + bounds[i].radius)
        seg_scan.push_back(static_cast<int>(i));
    }
    index.near_segment(p, b, r, seg_got);
    ASSERT_EQ(seg_got.front(), -7);
    seg_got.erase(seg_got.begin());
    ASSERT_EQ(seg_got, seg_scan) << "segment query " << q;
  }
  EXPECT_GT(found, 2000 * 5);  // the queries found something: walls, and more
}

TEST(ObstacleIndex, EmptyAndWallsOnly) {
  const ObstacleIndex empty(std::vector<BoundingSphere>{});
  std::vector<int> out;
  empty.near_point(Vec3::Zero(), 1, out);
  EXPECT_TRUE(out.empty());
  const ObstacleIndex walls({bounding_sphere(Wall{}), bounding_sphere(Wall{})});
  walls.near_segment(Vec3::Zero(), Vec3::UnitX(), 0, out);
  EXPECT_EQ(out, (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace snookie::geometry
