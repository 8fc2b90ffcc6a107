#include "hydro/drag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace snookie::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// Snookie's cross-sections (§V-C): A_f = πa², A_s = πa² + 2a(L - 2a), a = 0.125 m, L = 0.74 m;
// c_fd = c_sd = 0.3. The side coefficient is set apart from the forward one so that a mix-up
// of the two would show.
DragParams snookie_drag() {
  const double a = 0.125, length = 0.74;
  DragParams p;
  p.c_forward = 0.3;
  p.c_side = 0.45;
  p.area_forward = kPi * a * a;
  p.area_side = kPi * a * a + 2 * a * (length - 2 * a);
  return p;
}

constexpr double kRho = 1000;
// Tolerances: each expected value is a handful of products of the same inputs, so they agree
// to a few ulps; 1e-12 relative is ample.
constexpr double kRel = 1e-12;

TEST(Drag, ZeroAtRest) {
  const math::Vec3 f = drag_force(math::Vec3::Zero(), kRho, snookie_drag());
  EXPECT_EQ(f, math::Vec3::Zero());
}

TEST(Drag, PureSurgeGivesOnlyForwardDragOfEq15) {
  const DragParams p = snookie_drag();
  for (double u : {0.1, -0.1, 1.0, -2.5}) {
    const math::Vec3 f = drag_force(math::Vec3(u, 0, 0), kRho, p);
    const double expected = -0.5 * kRho * p.c_forward * p.area_forward * std::abs(u) * u;
    EXPECT_NEAR(f.x(), expected, kRel * std::abs(expected)) << "u = " << u;
    EXPECT_EQ(f.y(), 0);
    EXPECT_EQ(f.z(), 0);
    EXPECT_LT(f.x() * u, 0) << "drag opposes surge";
  }
  // Snookie at 0.1 m/s (the paper's avoidance speed): ½·1000·0.3·π·0.125²·0.01 = 0.0736 N.
  EXPECT_NEAR(drag_force(math::Vec3(0.1, 0, 0), kRho, p).x(), -0.0736311, 1e-7);
}

TEST(Drag, PureSwayOrHeaveGivesOnlySideDragOfEq16) {
  const DragParams p = snookie_drag();
  const double q_side = 0.5 * kRho * p.c_side * p.area_side;
  for (double angle : {0.0, 0.5 * kPi, 0.3, 2.0, -1.0, kPi}) {
    for (double speed : {0.05, 0.7}) {
      const math::Vec3 v(0, speed * std::cos(angle), speed * std::sin(angle));
      const math::Vec3 f = drag_force(v, kRho, p);
      EXPECT_EQ(f.x(), 0);
      // Magnitude ½ρ c_sd A_s |v|², direction exactly against the sideward velocity.
      EXPECT_NEAR(f.norm(), q_side * speed * speed, kRel * q_side * speed * speed);
      EXPECT_NEAR((f.normalized() + v.normalized()).norm(), 0, 1e-14);
    }
  }
}

TEST(Drag, ForwardAndSidewardPartsDecompose) {
  // Eq (15) depends on V1 alone and eq (16) on (V2, V3) alone: the drag of (u, v, w) is the
  // drag of (u, 0, 0) plus the drag of (0, v, w).
  const DragParams p = snookie_drag();
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> uni(-2, 2);
  for (int trial = 0; trial < 50; ++trial) {
    const math::Vec3 v(uni(rng), uni(rng), uni(rng));
    const math::Vec3 f = drag_force(v, kRho, p);
    const math::Vec3 f_fwd = drag_force(math::Vec3(v.x(), 0, 0), kRho, p);
    const math::Vec3 f_side = drag_force(math::Vec3(0, v.y(), v.z()), kRho, p);
    EXPECT_NEAR((f - f_fwd - f_side).norm(), 0, kRel * f.norm());
    // Each part opposes its own velocity component: the drag does negative work.
    EXPECT_LE(f.x() * v.x(), 0);
    EXPECT_LE(f.y() * v.y() + f.z() * v.z(), 0);
    EXPECT_LT(f.dot(v), 0);
  }
}

TEST(Drag, ScalesQuadraticallyWithSpeedAndLinearlyWithDensity) {
  const DragParams p = snookie_drag();
  const math::Vec3 v(0.3, -0.2, 0.1);
  const math::Vec3 f = drag_force(v, kRho, p);
  for (double k : {2.0, 0.5, 10.0}) {
    EXPECT_NEAR((drag_force(k * v, kRho, p) - k * k * f).norm(), 0, kRel * k * k * f.norm());
  }
  // Reversing the velocity reverses the force (|V|V is odd).
  EXPECT_NEAR((drag_force(-v, kRho, p) + f).norm(), 0, kRel * f.norm());
  // Sea water, ρ = 1025 kg/m³.
  EXPECT_NEAR((drag_force(v, 1025, p) - 1.025 * f).norm(), 0, kRel * f.norm());
}

TEST(Drag, SideDragMagnitudeIsIsotropicAroundTheAxis) {
  // Eq (16) uses sqrt(V2² + V3²): the hull is axisymmetric, so a sideward velocity rotated
  // about the x axis gives the same force rotated the same way.
  const DragParams p = snookie_drag();
  const math::Vec3 v(0.4, 0.3, 0.0);
  const math::Vec3 f = drag_force(v, kRho, p);
  for (double angle : {0.4, 1.3, 3.0}) {
    const math::Mat3 rx = Eigen::AngleAxisd(angle, math::Vec3::UnitX()).toRotationMatrix();
    EXPECT_NEAR((drag_force(rx * v, kRho, p) - rx * f).norm(), 0, 1e-12 * f.norm());
  }
}

// Skin friction adds -k |V|^(1/2) V along the velocity, whatever its direction, to the form drag.
TEST(Drag, SkinFrictionAddsAlongTheVelocity) {
  DragParams p = snookie_drag();
  const math::Vec3 v(0.3, -0.1, 0.05);
  const math::Vec3 form = drag_force(v, kRho, p);
  p.skin_friction = 0.45;
  const math::Vec3 f = drag_force(v, kRho, p);
  const math::Vec3 expected = form - 0.45 * std::pow(v.squaredNorm(), 0.25) * v;
  EXPECT_NEAR((f - expected).norm(), 0, kRel * expected.norm());
  // The paper's model is unchanged: k = 0 adds nothing, bit for bit.
  p.skin_friction = 0;
  EXPECT_EQ(drag_force(v, kRho, p), form);
}

DragParams strip_drag() {
  DragParams p = snookie_drag();
  p.strip_theory = true;
  p.radius = 0.125;
  p.length = 0.74;
  return p;
}

// Without rotation every strip sees the same cross-flow, so the strips sum to eq (16) (the
// widths integrate to A_s) and make no moment about the centre.
TEST(Drag, StripTheoryWithoutRotationIsEq16) {
  const DragParams p = strip_drag();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 20; ++i) {
    const math::Vec3 v(u(rng), u(rng), u(rng));
    const math::Vec6 w = drag_wrench(v, math::Vec3::Zero(), kRho, p);
    const math::Vec3 f = drag_force(v, kRho, p);
    EXPECT_LT((w.head<3>() - f).norm(), 1e-12 * f.norm());
    EXPECT_LT(w.tail<3>().norm(), 1e-12 * f.norm());
  }
  // Off, the paper's model: no moment, whatever the rotation.
  EXPECT_EQ(
      drag_wrench(math::Vec3(0.1, 0.2, 0), math::Vec3(0, 0.3, 0.4), kRho, snookie_drag()).tail<3>(),
      math::Vec3::Zero());
}

// Turning on the spot about the centre with rate w: each strip's cross-flow is w xi, so
// M = -1/2 rho c_sd w|w| (integral of b |xi|^3), in closed form a c^4 + 4 I with c = L/2 - a and
// I = integral_0^a sqrt(a^2 - s^2) (c + s)^3 ds = c^3 pi a^2/4 + c^2 a^3 + 3 c pi a^4/16 + 2
// a^5/15.
TEST(Drag, StripTheoryDampsATurnOnTheSpotAsTheClosedForm) {
  const DragParams p = strip_drag();
  const double a = 0.125, c = 0.74 / 2 - a, pi = std::numbers::pi;
  const double I = c * c * c * pi * a * a / 4 + c * c * a * a * a +
                   3 * c * pi * std::pow(a, 4) / 16 + 2 * std::pow(a, 5) / 15;
  const double K = 0.5 * kRho * p.c_side * (a * std::pow(c, 4) + 4 * I);
  for (double w : {0.5, -2.0}) {
    const math::Vec6 yaw = drag_wrench(math::Vec3::Zero(), math::Vec3(0, 0, w), kRho, p);
    EXPECT_NEAR(yaw[5], -K * w * std::abs(w), 1e-10 * K * w * w);  // 8-point Gauss on the caps
    EXPECT_LT(yaw.head<5>().norm(), 1e-12 * K * w * w);
    const math::Vec6 pitch = drag_wrench(math::Vec3::Zero(), math::Vec3(0, w, 0), kRho, p);
    EXPECT_NEAR(pitch[4], -K * w * std::abs(w), 1e-10 * K * w * w);
  }
}

// Turning while moving: against a brute-force sum of 200 000 strips.
TEST(Drag, StripTheoryAgainstManyStrips) {
  const DragParams p = strip_drag();
  const double a = 0.125, L = 0.74, c = L / 2 - a;
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 10; ++i) {
    const math::Vec3 v(u(rng), 0.3 * u(rng), 0.3 * u(rng)), w(u(rng), u(rng), u(rng));
    math::Vec3 f = math::Vec3::Zero(), m = math::Vec3::Zero();
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
      const double xi = -L / 2 + L * (k + 0.5) / n, s = std::abs(xi) - c;
      const double b = s <= 0 ? 2 * a : 2 * std::sqrt(std::max(0.0, a * a - s * s));
      const math::Vec3 cross(0, v.y() + w.z() * xi, v.z() - w.y() * xi);
      const math::Vec3 df = -0.5 * kRho * p.c_side * b * cross.norm() * cross * (L / n);
      f += df;
      m += math::Vec3(xi, 0, 0).cross(df);
    }
    const math::Vec6 got = drag_wrench(v, w, kRho, p);
    const math::Vec3 f16 = drag_force(v, kRho, snookie_drag());
    EXPECT_NEAR(got[0], f16[0], 1e-15);  // eq (15) stays
    EXPECT_LT((got.segment<2>(1) - f.tail<2>()).norm(), 2e-4 * f.tail<2>().norm() + 1e-9);
    EXPECT_LT((got.tail<3>() - m).norm(), 2e-4 * m.norm() + 1e-9);
  }
}

}  // namespace
}  // namespace snookie::hydro
