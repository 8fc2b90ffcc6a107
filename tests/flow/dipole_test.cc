#include "flow/dipole.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "tests/support/random_vectors.h"

namespace snookie::flow {
namespace {

using math::Vec3;

constexpr double kA = 0.125;       // Snookie's nose radius a [m] (§IV)
constexpr double kMaxSpeed = 2.0;  // of the random velocities [m/s]
using test::random_unit;
using test::random_velocity;

// A unit vector perpendicular to the unit vector e.
Vec3 perpendicular(const Vec3& e, std::mt19937& rng) {
  const Vec3 t = random_unit(rng);
  return (t - t.dot(e) * e).normalized();
}

TEST(Dipole, NoFluxThroughTheSphere) {
  std::mt19937 rng(1);
  for (int i = 0; i < 500; ++i) {
    const Vec3 n = random_unit(rng), V = random_velocity(rng, kMaxSpeed);
    const Vec3 v = dipole_velocity(kA * n, V, kA);
    // Euler boundary condition: fluid and sphere move alike along the normal. Closed form:
    // v(a n) = ½[3(V·n) n - V], so v·n = V·n. Rounding only: 1e-14 |V|.
    EXPECT_NEAR(v.dot(n), V.dot(n), 1e-14 * V.norm());
  }
}

// Central-difference Jacobian of the field at r, step h.
math::Mat3 fd_jacobian(const Vec3& r, const Vec3& V, double h) {
  math::Mat3 J;
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = h * Vec3::Unit(k);
    J.col(k) = (dipole_velocity(r + e, V, kA) - dipole_velocity(r - e, V, kA)) / (2 * h);
  }
  return J;  // J(i, k) = ∂v_i/∂x_k
}

TEST(Dipole, DivergenceAndCurlFree) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> radius(1.02 * kA, 6 * kA);
  for (int i = 0; i < 300; ++i) {
    const Vec3 V = random_velocity(rng, kMaxSpeed);
    const double rn = radius(rng);
    const Vec3 r = rn * random_unit(rng);
    const double h = 1e-4 * rn;
    const math::Mat3 J = fd_jacobian(r, V, h);
    // Scale of one derivative term: |∇v| ~ 3a³|V|/(2|r|⁴). Central differences err by
    // ~(h/r)²·O(10) = 1e-7 of that, rounding by eps/(h/r) ≈ 2e-12: tolerance 1e-6 of the scale.
    const double scale = 1.5 * std::pow(kA, 3) * V.norm() / std::pow(rn, 4);
    EXPECT_NEAR(J.trace(), 0, 1e-6 * scale) << "r = " << r.transpose();
    // Potential flow: the Jacobian is symmetric (curl v = 0).
    EXPECT_NEAR((J - J.transpose()).norm(), 0, 3e-6 * scale);
    // The test has teeth: the individual terms are of the size of the scale.
    EXPECT_GT(J.norm(), 0.1 * scale);
  }
}

// v = ∇φ with the sphere's velocity potential φ = -(a³/2) (V·r)/|r|³ (Lamb §92).
TEST(Dipole, IsTheGradientOfTheSpherePotential) {
  auto phi = [](const Vec3& r, const Vec3& V) {
    return -0.5 * std::pow(kA, 3) * V.dot(r) / std::pow(r.norm(), 3);
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> radius(kA, 5 * kA);
  for (int i = 0; i < 200; ++i) {
    const Vec3 V = random_velocity(rng, kMaxSpeed);
    const double rn = radius(rng);
    const Vec3 r = rn * random_unit(rng);
    const double h = 1e-5 * rn;
    Vec3 grad;
    for (int k = 0; k < 3; ++k)
      grad[k] = (phi(r + h * Vec3::Unit(k), V) - phi(r - h * Vec3::Unit(k), V)) / (2 * h);
    // |v| ≤ a³|V|/|r|³; central-difference error ~(h/r)²·O(10) = 1e-9 of it, rounding of φ
    // (~1e-16·|φ|) over 2h ~ 1e-11: tolerance 1e-7 of the scale.
    const double scale = std::pow(kA / rn, 3) * V.norm();
    EXPECT_NEAR((dipole_velocity(r, V, kA) - grad).norm(), 0, 1e-7 * scale);
  }
  EXPECT_EQ(dipole_velocity(Vec3::Zero(), Vec3(1, 0, 0), kA), Vec3::Zero());
}

// Relative to the sphere the fluid slips along the surface at (v - V)·s = (3/2)|V| sin θ,
// θ the polar angle from the direction of motion and s = ∂n/∂θ along the meridian (pointing
// backwards): from v(a n) = ½[3(V·n) n - V], (v - V)·s = -(3/2) V·s = (3/2)|V| sin θ.
TEST(Dipole, FreeWaterSlipAlongTheMeridian) {
  std::mt19937 rng(4);
  for (double theta_deg : {0.0, 10.0, 30.0, 45.0, 60.0, 90.0, 120.0, 150.0, 180.0}) {
    const double theta = theta_deg * std::numbers::pi / 180;
    for (int i = 0; i < 20; ++i) {
      const Vec3 V = random_velocity(rng, kMaxSpeed);
      const Vec3 e = V.normalized(), t = perpendicular(e, rng);
      const Vec3 n = std::cos(theta) * e + std::sin(theta) * t;
      const Vec3 s = -std::sin(theta) * e + std::cos(theta) * t;
      const Vec3 rel = dipole_velocity(kA * n, V, kA) - V;
      // Rounding only: 1e-14 |V|.
      EXPECT_NEAR(rel.dot(s), 1.5 * V.norm() * std::sin(theta), 1e-14 * V.norm()) << theta_deg;
      // The relative flow is tangent to the surface (no flux) and has no azimuthal part.
      EXPECT_NEAR(rel.dot(n), 0, 1e-14 * V.norm()) << theta_deg;
      EXPECT_NEAR(rel.dot(n.cross(s)), 0, 1e-14 * V.norm()) << theta_deg;
    }
  }
  // Snookie's sensors sit at θ = 45°: at 0.1 m/s they see 1.5·0.1·sin 45° = 0.10607 m/s.
  const Vec3 V(0.1, 0, 0);
  const double theta = std::numbers::pi / 4;
  const Vec3 n(std::cos(theta), std::sin(theta), 0), s(-std::sin(theta), std::cos(theta), 0);
  const double slip = (dipole_velocity(kA * n, V, kA) - V).dot(s);
  std::printf("free-water slip at 45 deg, V = 0.1 m/s: %.8f m/s (1.5 V sin 45 = %.8f)\n", slip,
              1.5 * 0.1 * std::sin(theta));
  RecordProperty("slip_45deg_m_s", std::to_string(slip));
}

TEST(Dipole, DecaysAsTheInverseCube) {
  // Along the motion v = a³V/|r|³; across it v = -a³V/(2|r|³) (closed form).
  const Vec3 V(0.3, 0, 0);
  for (double rn : {kA, 2 * kA, 10 * kA}) {
    const double k = std::pow(kA / rn, 3);
    EXPECT_NEAR((dipole_velocity(Vec3(rn, 0, 0), V, kA) - k * V).norm(), 0, 1e-15);
    EXPECT_NEAR((dipole_velocity(Vec3(0, 0, rn), V, kA) + 0.5 * k * V).norm(), 0, 1e-15);
  }
}

// The batch form the sensor stage uses: dipole_velocity at every row, added to what the rows
// held, and zero at the centre. Same arithmetic in the same order, so rounding alone could
// differ (a compiler contracting a multiply-add): 1e-15 of the field.
TEST(Dipole, BatchIsTheScalarFormAtEveryRow) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> coord(-2, 2), reach(1, 8);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 c(coord(rng), coord(rng), coord(rng)), V = random_velocity(rng, kMaxSpeed);
    PointBatch r, v;
    for (int i = 0; i < kBatch; ++i) {
      r.row(i) = (c + reach(rng) * kA * random_unit(rng)).transpose();
      v.row(i) = random_velocity(rng, kMaxSpeed).transpose();  // the sum so far
    }
    r.row(trial % kBatch) = c.transpose();  // the centre itself
    const PointBatch before = v;
    add_dipole_velocities(r, c, V, kA, v);
    for (int i = 0; i < kBatch; ++i) {
      const Vec3 expected =
          before.row(i).transpose() + dipole_velocity(r.row(i).transpose() - c, V, kA);
      EXPECT_NEAR((v.row(i).transpose() - expected).norm(), 0, 1e-15 * expected.norm()) << i;
    }
    EXPECT_EQ(v.row(trial % kBatch), before.row(trial % kBatch));
  }
}

}  // namespace
}  // namespace snookie::flow
