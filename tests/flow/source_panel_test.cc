#include "flow/source_panel.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snookie::flow {
namespace {

using math::Vec3;

// The integral (1/4 pi) int (x - y)/|x - y|^3 dS over the panel by midpoint rule on n^2
// sub-triangles per triangle: the brute-force reference.
Vec3 brute_force(const SourcePanel& p, const Vec3& x, int n) {
  Vec3 v = Vec3::Zero();
  auto triangle = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 e1 = (b - a) / n, e2 = (c - a) / n;
    const double area = e1.cross(e2).norm() / 2;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) {
        const Vec3 o = a + i * e1 + j * e2;
        const Vec3 g1 = o + (e1 + e2) / 3;  // the upward sub-triangle
        v += area * (x - g1) / std::pow((x - g1).norm(), 3);
        if (i + j + 1 < n) {
          const Vec3 g2 = o + 2 * (e1 + e2) / 3;  // the downward one
          v += area * (x - g2) / std::pow((x - g2).norm(), 3);
        }
      }
    }
  };
  triangle(p.vertex[0], p.vertex[1], p.vertex[2]);
  if (p.count == 4) triangle(p.vertex[0], p.vertex[2], p.vertex[3]);
  return v / (4 * M_PI);
}

// A tilted planar quadrilateral, z = 0.1 x + 0.05 y.
SourcePanel tilted_quad() {
  auto z = [](double x, double y) { return 0.1 * x + 0.05 * y; };
  return make_source_panel(Vec3(0, 0, z(0, 0)), Vec3(1, 0, z(1, 0)), Vec3(1.2, 0.8, z(1.2, 0.8)),
                           Vec3(0.1, 0.9, z(0.1, 0.9)));
}

TEST(SourcePanel, VelocityMatchesBruteForceAndIsThePotentialsGradient) {
  for (const SourcePanel& p :
       {tilted_quad(), make_source_panel(Vec3(0, 0, 0), Vec3(1, 0.2, 0), Vec3(0.3, 1, 0.4))}) {
    for (const Vec3& x : {Vec3(0.5, 0.4, 0.8), Vec3(3, 1, -1), Vec3(0.5, 0.5, 0.3),
                          Vec3(-0.5, 0.3, 0.1), Vec3(0.4, 0.3, -0.2)}) {
      const Vec3 v = source_panel_velocity(p, x);
      EXPECT_LT((v - brute_force(p, x, 300)).norm(), 2e-4 * v.norm() + 1e-7) << x.transpose();
      const double h = 1e-6;
      Vec3 g;
      for (int k = 0; k < 3; ++k) {
        const Vec3 e = h * Vec3::Unit(k);
        g[k] = (source_panel_potential(p, x + e) - source_panel_potential(p, x - e)) / (2 * h);
      }
      EXPECT_LT((v - g).norm(), 1e-7) << x.transpose();
    }
  }
}

// Gauss: the sheet's normal velocity jumps by its density, +1/2 above and -1/2 below; far away
// it is a point source of its area.
TEST(SourcePanel, JumpAcrossTheSheetAndFarField) {
  const SourcePanel p = tilted_quad();
  EXPECT_NEAR(source_panel_velocity(p, p.centroid).dot(p.normal), 0.5, 1e-12);
  EXPECT_NEAR(source_panel_velocity(p, p.centroid + 1e-7 * p.normal).dot(p.normal), 0.5, 1e-6);
  EXPECT_NEAR(source_panel_velocity(p, p.centroid - 1e-7 * p.normal).dot(p.normal), -0.5, 1e-6);
  const Vec3 x = p.centroid + Vec3(300, -200, 500);
  const Vec3 point = p.area * (x - p.centroid) / (4 * M_PI * std::pow((x - p.centroid).norm(), 3));
  EXPECT_LT((source_panel_velocity(p, x) - point).norm(), 1e-5 * point.norm());
  EXPECT_NEAR(source_panel_potential(p, x), -p.area / (4 * M_PI * (x - p.centroid).norm()),
              1e-5 * p.area / (4 * M_PI * (x - p.centroid).norm()));
}

// Anywhere on the panel's plane the normal velocity is the limit from the normal's side: 1/2
// inside the polygon, 0 outside it; a slightly twisted quadrilateral is flattened onto its mean
// plane, so that it keeps its own term of 1/2.
TEST(SourcePanel, OnItsPlaneInsideAndOutsideAndTwisted) {
  const SourcePanel p = tilted_quad();
  const Vec3 e1 = (p.vertex[1] - p.vertex[0]), e2 = (p.vertex[3] - p.vertex[0]);
  for (double s : {0.2, 0.5, 0.8}) {
    for (double t : {0.2, 0.5, 0.8}) {
      const Vec3 inside = p.vertex[0] + s * e1 + t * e2;
      EXPECT_NEAR(source_panel_velocity(p, inside).dot(p.normal), 0.5, 1e-12) << s << " " << t;
    }
  }
  const Vec3 outside = p.vertex[0] - 0.5 * e1 + 0.3 * e2;
  EXPECT_NEAR(source_panel_velocity(p, outside).dot(p.normal), 0, 1e-12);
  const SourcePanel twisted =
      make_source_panel(Vec3(0, 0, 0), Vec3(1, 0, 1e-6), Vec3(1, 1, 0), Vec3(0, 1, 1e-6));
  EXPECT_NEAR(source_panel_velocity(twisted, twisted.centroid).dot(twisted.normal), 0.5, 1e-12);
  for (const Vec3& v : twisted.vertex)
    EXPECT_NEAR((v - twisted.centroid).dot(twisted.normal), 0, 1e-15);
  EXPECT_THROW(make_source_panel(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)),
               std::invalid_argument);  // no area
}

}  // namespace
}  // namespace snookie::flow
