// The winding number counted along a ray against the sum of solid angles (an independent
// formula: Jacobson et al.'s generalised winding number) on closed meshes of every kind, at
// random points, at points near the surface and at points whose rays run exactly through
// vertices and edges; and no answer on the surface itself.
#include "mesh/ray_winding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "tests/support/shapes.h"

namespace snookie::mesh {
namespace {

using math::Vec3;

std::vector<int> all_triangles(const TriangleMesh& m) {
  std::vector<int> tris(m.triangles.size());
  for (std::size_t t = 0; t < tris.size(); ++t) tris[t] = static_cast<int>(t);
  return tris;
}

// Outwards whichever way the triangles were written.
TriangleMesh outwards(TriangleMesh m) {
  if (signed_volume(m) < 0) {
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  }
  return m;
}

// A torus (R = 1, r = 0.4): not convex, and with a hole the rays pass through.
TriangleMesh torus(int nu, int nv) {
  TriangleMesh m;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      m.vertices.emplace_back((1 + 0.4 * std::cos(v)) * std::cos(u),
                              (1 + 0.4 * std::cos(v)) * std::sin(u), 0.4 * std::sin(v));
    }
  }
  auto at = [&](int i, int j) { return ((i % nu) * nv) + (j % nv); };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return outwards(m);
}

struct Case {
  std::string name;
  TriangleMesh mesh;
};
std::vector<Case> cases() {
  TriangleMesh lumpy = icosphere(1.0, 3);
  for (Vec3& v : lumpy.vertices)
    v *= 1 + 0.25 * std::sin(3 * v.x()) * std::cos(4 * v.y()) + 0.15 * std::sin(5 * v.z());
  return {{"cube", box_mesh({1, 1, 1})},
          {"icosphere", icosphere(1.0, 3)},
          {"lumpy", lumpy},
          {"torus", torus(48, 24)},
          // A flat disc: caps of triangles from the centre to the rim, each far longer than
          // wide, whose boxes cross many cells of a fine grid.
          {"pie", cylinder_mesh(1.0, 0.05, 2000)}};
}

// Points of four kinds: in the mesh's box and around it; 1e-9 off random vertices; with two
// coordinates of a vertex, so that the ray along the third runs exactly through it; and on the
// segment between two vertices of a triangle, in its projection along an axis, so that the ray
// runs exactly through an edge.
std::vector<Vec3> probes(const TriangleMesh& m, std::mt19937_64& rng) {
  Vec3 lo = m.vertices[0], hi = lo;
  for (const Vec3& v : m.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const Vec3 pad = 0.3 * (hi - lo);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<std::size_t> vertex(0, m.vertices.size() - 1),
      tri(0, m.triangles.size() - 1);
  std::vector<Vec3> points;
  for (int i = 0; i < 3000; ++i) {
    points.push_back(lo - pad + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(hi - lo + 2 * pad));
  }
  for (int i = 0; i < 1000; ++i)
    points.push_back(m.vertices[vertex(rng)] +
                     1e-9 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
  for (int i = 0; i < 1000; ++i) {
    Vec3 p = m.vertices[vertex(rng)];
    p[static_cast<int>(i % 3)] = lo[static_cast<int>(i % 3)] - pad[0] +
                                 u(rng) * (hi - lo + 2 * pad)[static_cast<int>(i % 3)];
    points.push_back(p);
  }
  for (int i = 0; i < 1000; ++i) {
    const auto& t = m.triangles[tri(rng)];
    Vec3 p = m.vertices[static_cast<std::size_t>(t[0])] +
             0.5 * (m.vertices[static_cast<std::size_t>(t[1])] -
                    m.vertices[static_cast<std::size_t>(t[0])]);
    p[static_cast<int>(i % 3)] += (u(rng) - 0.5) * 4;
    points.push_back(p);
  }
  return points;
}

TEST(RayWinding, EqualsTheSumOfSolidAnglesWhereverItAnswers) {
  std::mt19937_64 rng(5);
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    ASSERT_TRUE(is_closed(c.mesh));
    const RayWinding ray(c.mesh, all_triangles(c.mesh));
    int answered = 0, off_surface_answered = 0, compared = 0;
    const std::vector<Vec3> points = probes(c.mesh, rng);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::optional<int> w = ray(points[i]);
      if (!w) continue;
      ++answered;
      off_surface_answered += i < 4000;
      const double reference = winding_number(c.mesh, points[i]);
      // The sum of solid angles is an integer to rounding away from the surface; 1e-9 off a
      // vertex it still is to far better than a half.
      if (std::abs(reference - std::round(reference)) > 1e-3) continue;
      ++compared;
      ASSERT_EQ(*w, std::lround(reference))
          << "point " << i << " (" << points[i].transpose() << ")";
    }
    // Random points and points 1e-9 off vertices all get a certain count. Of the others,
    // those on the surface (a fraction: many, on the cube's and the disc's flat faces) get
    // none, and so do those whose rays along all three axes meet an edge or a vertex (a
    // handful: the caller sums solid angles there); the rest are counted along another axis.
    EXPECT_EQ(off_surface_answered, 4000);
    EXPECT_GT(answered, 4500);
    EXPECT_EQ(compared, answered);
  }
}

// On a face, an edge or a vertex the winding number is a fraction: no certain count.
TEST(RayWinding, PointsOnTheSurfaceHaveNoCount) {
  const TriangleMesh cube = box_mesh({1, 1, 1});
  const RayWinding ray(cube, all_triangles(cube));
  for (const Vec3& p : {Vec3(1, 0.3, -0.2), Vec3(-0.25, -1, 0.5), Vec3(0.1, 0.7, 1),
                        Vec3(1, 1, 0.4), Vec3(1, 1, 1), Vec3(-1, 0.5, -1), Vec3(0.5, 0.5, 1)}) {
    EXPECT_FALSE(ray(p).has_value()) << p.transpose();
  }
  const TriangleMesh ball = icosphere(1.0, 2);
  const RayWinding ball_ray(ball, all_triangles(ball));
  for (const Vec3& v : ball.vertices) EXPECT_FALSE(ball_ray(v).has_value()) << v.transpose();
}

// A part of a larger mesh counts only its own triangles: the inner cube of a hollow holds
// its centre, the outer one holds it too, and the pair (the hollow's wall inwards) does not.
TEST(RayWinding, CountsOnlyThePartsTriangles) {
  TriangleMesh m = box_mesh({1, 1, 1});
  const TriangleMesh inner = box_mesh(Vec3::Constant(0.5));
  const int base = static_cast<int>(m.vertices.size());
  for (const Vec3& v : inner.vertices) m.vertices.push_back(v);
  for (auto t : inner.triangles) m.triangles.push_back({t[0] + base, t[2] + base, t[1] + base});
  std::vector<int> outer_tris, inner_tris;
  for (int t = 0; t < 12; ++t) outer_tris.push_back(t), inner_tris.push_back(t + 12);
  const Vec3 centre(0.1, 0.2, 0.3), wall(0.75, 0.1, 0);
  EXPECT_EQ(RayWinding(m, outer_tris)(centre), 1);
  EXPECT_EQ(RayWinding(m, inner_tris)(centre), -1);
  EXPECT_EQ(RayWinding(m, all_triangles(m))(centre), 0);
  EXPECT_EQ(RayWinding(m, all_triangles(m))(wall), 1);
}

}  // namespace
}  // namespace snookie::mesh
