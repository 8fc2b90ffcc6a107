#include "flow/sphere_wall.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace snookie::flow {
namespace {

using math::Vec3;

constexpr WallMotion kMotions[] = {WallMotion::kNormal, WallMotion::kParallel};
Vec3 motion_vector(WallMotion m) {
  return m == WallMotion::kNormal ? Vec3::UnitZ() : Vec3::UnitX();
}

// A random point on the unit sphere.
Vec3 on_sphere(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return Vec3(n(rng), n(rng), n(rng)).normalized();
}

// The sphere's no-flux condition, dphi/dr = V.r on r = 1, at random points (the truncation's
// residual between the projection's nodes), to 1e-8 |V| from h = 1.02 on.
TEST(SphereWall, NoFluxOnTheSphere) {
  std::mt19937 rng(1);
  for (double h : {1.02, 1.05, 1.25, 2.0, 5.0}) {
    for (WallMotion m : kMotions) {
      const SphereWallSolution s = solve_sphere_wall(h, m);
      double worst = 0;
      for (int i = 0; i < 400; ++i) {
        const Vec3 p = on_sphere(rng);
        worst =
            std::max(worst, std::abs(sphere_wall_velocity(s, p).dot(p) - motion_vector(m).dot(p)));
      }
      EXPECT_LT(worst, 1e-8) << "h " << h << " order " << s.A.size();
    }
  }
}

// The velocity is the potential's gradient (central differences), for random coefficients up to
// order 40 and both motions: the harmonics' gradients, their images and the reflection of the
// gradient, independently of the solve.
TEST(SphereWall, VelocityIsThePotentialsGradient) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  for (WallMotion m : kMotions) {
    SphereWallSolution s{1.4, m, Eigen::VectorXd(40)};
    for (int l = 0; l < 40; ++l) s.A[l] = u(rng) * std::pow(0.8, l);
    for (int i = 0; i < 50; ++i) {
      const Vec3 p = on_sphere(rng) * (1.02 + 0.5 * std::abs(u(rng)));
      if (p.z() < -1.3) continue;  // the water side, clear of the wall
      const double e = 1e-6;
      Vec3 g;
      for (int k = 0; k < 3; ++k) {
        const Vec3 d = e * Vec3::Unit(k);
        g[k] = (sphere_wall_potential(s, p + d) - sphere_wall_potential(s, p - d)) / (2 * e);
      }
      EXPECT_LT((sphere_wall_velocity(s, p) - g).norm(), 1e-7 * (1 + g.norm())) << p.transpose();
    }
  }
}

// Moving normal to the wall, the added mass has the image series of the sphere's successive
// reflections in closed form: C_m = 1/2 + (3/2) sum_n>=1 [sinh(a) / sinh((n+1) a)]^3 with
// cosh(a) = h (Milne-Thomson, Theoretical Hydrodynamics, 17.43).
TEST(SphereWall, NormalAddedMassIsTheImageSeries) {
  for (double h : {1.002, 1.01, 1.05, 1.2, 2.0, 4.0}) {
    const double a = std::acosh(h);
    double series = 0.5;
    for (int n = 1; n < 5000; ++n)
      series += 1.5 * std::pow(std::sinh(a) / std::sinh((n + 1) * a), 3);
    EXPECT_NEAR(sphere_wall_added_mass(solve_sphere_wall(h, WallMotion::kNormal)), series, 1e-10)
        << h;
  }
}

// Far from the wall the solution is the free sphere's: A_1 = -1/2 and nothing else.
TEST(SphereWall, FarFromTheWallItIsTheFreeSphere) {
  for (WallMotion m : kMotions) {
    const SphereWallSolution s = solve_sphere_wall(1e4, m);
    EXPECT_NEAR(s.A[0], -0.5, 1e-12);
    for (int l = 1; l < s.A.size(); ++l) EXPECT_LT(std::abs(s.A[l]), 1e-12);
    EXPECT_NEAR(sphere_wall_added_mass(s), 0.5, 1e-11);
  }
}

// The paper's dipole (§IV) written out: v = a³/(2|r|⁵) [3(V·r) r - |r|² V], a = 1.
Vec3 dipole(const Vec3& r, const Vec3& V) {
  const double rn = r.norm();
  return (3 * V.dot(r) * r - rn * rn * V) / (2 * std::pow(rn, 5));
}

// Zero reflections is eq (6): the free dipole plus its mirror sphere's at -2h moving with the
// mirrored velocity.
TEST(SphereWall, ZeroReflectionsIsThePapersMirrorSphere) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (double h : {1.05, 1.6}) {
    for (WallMotion m : kMotions) {
      const SphereWallSolution s = reflect_sphere_wall(h, m, 12, 0);
      const Vec3 V = motion_vector(m), V_image(V.x(), V.y(), -V.z());
      for (int i = 0; i < 50; ++i) {
        Vec3 p = on_sphere(rng) * (1 + std::abs(u(rng)) / 4);
        if (p.z() < -h) continue;
        const Vec3 expected = dipole(p, V) + dipole(p - Vec3(0, 0, -2 * h), V_image);
        EXPECT_LT((sphere_wall_velocity(s, p) - expected).norm(), 1e-14);
      }
    }
  }
}

// The successive reflections converge to the direct solution.
TEST(SphereWall, ReflectionsConvergeToTheDirectSolve) {
  for (double h : {1.1, 1.5, 3.0}) {
    for (WallMotion m : kMotions) {
      const int L = sphere_wall_order(h);
      const SphereWallSolution direct = solve_sphere_wall(h, m, L);
      double last = 1;
      for (int n : {1, 4, 16, 200}) {
        const SphereWallSolution r = reflect_sphere_wall(h, m, L, n);
        const double err = (r.A - direct.A).norm();
        EXPECT_TRUE(err < last || err < 1e-15) << h << " after " << n << ": " << err;
        last = err;
      }
      EXPECT_LT(last, 1e-10) << h;
    }
  }
}

// Convergence in the truncation order: the surface velocity's change from order L to order
// L + 10 falls geometrically with L, at the rate the image system's limit point sets.
TEST(SphereWall, ConvergesGeometricallyInTheOrder) {
  for (double h : {1.05, 1.25}) {
    const SphereWallSolution best = solve_sphere_wall(h, WallMotion::kNormal, 300);
    const double rate = h - std::sqrt(h * h - 1);
    double previous = 0;
    for (int L : {10, 20, 40, 80}) {
      const SphereWallSolution s = solve_sphere_wall(h, WallMotion::kNormal, L);
      double err = 0;
      for (double t = 0; t <= M_PI; t += M_PI / 90) {
        const Vec3 p(std::sin(t), 0, std::cos(t));
        err = std::max(err, (sphere_wall_velocity(s, p) - sphere_wall_velocity(best, p)).norm());
      }
      if (previous > 0 && err > 1e-11) {  // above the solves' rounding
        const double observed = std::pow(err / previous, 1.0 / (L / 2.0));
        EXPECT_LT(observed, rate * 1.15) << "h " << h << " L " << L;
      }
      previous = err;
    }
  }
}

// The added mass near a wall against its known series in the distance h (centre to wall, over
// a) at large h: C_m = 1/2 [1 + (3/8) h^-3 + ...] moving towards or away from the wall,
// 1/2 [1 + (3/16) h^-3 + ...] along it; the next terms are O(h^-6).
TEST(SphereWall, AddedMassMatchesTheSeriesFarFromTheWall) {
  for (double h : {4.0, 8.0, 16.0}) {
    const double normal = sphere_wall_added_mass(solve_sphere_wall(h, WallMotion::kNormal));
    const double parallel = sphere_wall_added_mass(solve_sphere_wall(h, WallMotion::kParallel));
    EXPECT_NEAR(normal, 0.5 * (1 + 3.0 / 8 / std::pow(h, 3)), 0.5 / std::pow(h, 6)) << h;
    EXPECT_NEAR(parallel, 0.5 * (1 + 3.0 / 16 / std::pow(h, 3)), 0.5 / std::pow(h, 6)) << h;
  }
}

TEST(SphereWall, RejectsASphereThroughTheWall) {
  EXPECT_THROW(solve_sphere_wall(1.0, WallMotion::kNormal), std::invalid_argument);
  EXPECT_THROW(solve_sphere_wall(std::nan(""), WallMotion::kNormal), std::invalid_argument);
}

}  // namespace
}  // namespace snookie::flow
