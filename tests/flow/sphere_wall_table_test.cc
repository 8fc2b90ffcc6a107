#include "flow/sphere_wall_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flow/sphere_wall.h"

namespace snookie::flow {
namespace {

using math::Vec3;

// The five tabulated functions computed directly from a solve at h, at polar angle t.
SphereWallTable::Surface direct(double h, double t) {
  SphereWallSolution n = solve_sphere_wall(h, WallMotion::kNormal);
  SphereWallSolution p = solve_sphere_wall(h, WallMotion::kParallel);
  n.A[0] += 0.5;  // minus the mirror model's free dipole
  p.A[0] += 0.5;
  const double st = std::sin(t);
  const Vec3 at0(st, 0, std::cos(t)), t0(std::cos(t), 0, -st), at90(0, st, std::cos(t));
  const Vec3 vn = sphere_wall_velocity(n, at0), vp = sphere_wall_velocity(p, at0);
  return {vn.dot(at0), vn.dot(t0) / st, vp.dot(at0) / st, vp.dot(t0),
          -sphere_wall_velocity(p, at90).x()};
}

double max_difference(const SphereWallTable::Surface& a, const SphereWallTable::Surface& b) {
  return std::max({std::abs(a.ur_normal - b.ur_normal), std::abs(a.ut_normal - b.ut_normal),
                   std::abs(a.ur_parallel - b.ur_parallel), std::abs(a.ut_parallel - b.ut_parallel),
                   std::abs(a.up_parallel - b.up_parallel)});
}

// The interpolation error against direct solves at random points between the nodes, by range
// of h: 3e-5 |V| within 5 % of the radius from the wall (where the difference itself is up to
// 2.7 |V|), below 1e-6 |V| beyond.
TEST(SphereWallTable, InterpolatesTheDirectSolution) {
  const SphereWallTable& table = SphereWallTable::instance();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  struct Range {
    double lo, hi, tolerance;
  };
  for (const Range& r : {Range{1.01, 1.05, 5e-5}, Range{1.05, 1.2, 1e-6}, Range{1.2, 60, 1e-7}}) {
    double worst = 0;
    for (int k = 0; k < 12; ++k) {
      const double h = r.lo * std::pow(r.hi / r.lo, u(rng));
      for (int j = 0; j < 10; ++j) {
        const double t = M_PI * (0.001 + 0.998 * u(rng));  // sin(t) > 0 for direct()
        worst = std::max(worst, max_difference(table.surface(h, std::cos(t)), direct(h, t)));
      }
    }
    EXPECT_LT(worst, r.tolerance) << "h from " << r.lo << " to " << r.hi;
  }
}

// The table's premise: beyond its last row the mirror model is exact to 1e-6 |V|.
TEST(SphereWallTable, TheMirrorIsExactToAMillionthBeyondTheLastRow) {
  double worst = 0;
  for (double t = 0.01; t < M_PI; t += M_PI / 180) {
    const SphereWallTable::Surface s = direct(SphereWallTable::kMaxH, t);
    worst = std::max(worst, max_difference(s, {0, 0, 0, 0, 0}));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(worst, 1e-8);  // and not far from it: the table reaches no farther than needed
}

// The coefficients interpolated for points off the surface give the same surface values.
TEST(SphereWallTable, CoefficientsAgreeWithTheSurfaceValues) {
  const SphereWallTable& table = SphereWallTable::instance();
  for (double h : {1.013, 1.3, 7.7}) {
    SphereWallSolution n{h, WallMotion::kNormal, {}}, p{h, WallMotion::kParallel, {}};
    table.coefficients(h, n.A, p.A);
    for (double t : {0.02, 0.4, 2.0, 3.1}) {
      const Vec3 at0(std::sin(t), 0, std::cos(t)), t0(std::cos(t), 0, -std::sin(t));
      const SphereWallTable::Surface s = table.surface(h, std::cos(t));
      EXPECT_NEAR(sphere_wall_velocity(n, at0).dot(t0), s.ut_normal * std::sin(t), 5e-5)
          << h << " " << t;
      EXPECT_NEAR(sphere_wall_velocity(p, at0).dot(t0), s.ut_parallel, 5e-5) << h << " " << t;
    }
  }
}

}  // namespace
}  // namespace snookie::flow
