#include "control/wall_avoidance.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snookie::control {
namespace {

// A unit step of the input: the output at the following samples is exp(-t/τ), t from the step.
TEST(HighPass, StepResponseIsExponentialDecay) {
  const double h = 0.01, tau = 2.0;
  double y = 0, u_prev = 0;
  for (int k = 0; k <= 1000; ++k) {
    const double u = 1.0;  // the step happens at k = 0
    y = high_pass(y, u, u_prev, h, tau);
    u_prev = u;
    EXPECT_NEAR(y, std::exp(-k * h / tau), 1e-12) << k;
  }
}

// A constant input is forgotten; a ramp of slope s settles at s·h/(1 - exp(-h/τ)) ≈ s·τ,
// the continuous filter's steady response to a ramp.
TEST(HighPass, RampSettlesAtSlopeTimesTau) {
  const double h = 0.01, tau = 2.0, slope = 1e-3;
  double y = 0;
  for (int k = 1; k <= 5000; ++k) y = high_pass(y, slope * k * h, slope * (k - 1) * h, h, tau);
  EXPECT_NEAR(y, slope * h / (1 - std::exp(-h / tau)), 1e-12);
  EXPECT_NEAR(y, slope * tau, slope * h);  // the discrete value differs from s·τ by ~s·h/2
}

// §VI: both the largest pairwise difference and the Euclidean norm must exceed 1 mV.
TEST(WallDetected, NeedsBothCriteria) {
  AvoidanceParams p;
  Eigen::VectorXd u(8);
  u.setConstant(0.9e-3);  // norm 2.5 mV, but no difference
  EXPECT_FALSE(wall_detected(u, p));
  u.setZero();
  u[0] = 0.6e-3;
  u[1] = -0.6e-3;  // difference 1.2 mV, norm 0.85 mV
  EXPECT_FALSE(wall_detected(u, p));
  u[0] = 0.8e-3;
  u[1] = -0.8e-3;  // difference 1.6 mV, norm 1.13 mV
  EXPECT_TRUE(wall_detected(u, p));
  EXPECT_FALSE(wall_detected(Eigen::VectorXd(), p));
}

TEST(PopulationVector, WeightsSensorPositionsByFilteredVoltage) {
  const std::vector<math::Vec3> r{{0, 1, 0}, {0, -1, 0}, {1, 0, 0}};
  Eigen::VectorXd u(3);
  u << 2e-3, 1e-3, 0.5e-3;
  const math::Vec3 d = population_vector(u, r);
  EXPECT_NEAR((d - math::Vec3(0.5e-3, 1e-3, 0)).norm(), 0, 1e-18);
}

// Mirroring at the plane perpendicular to d keeps the part along the plane and flips the rest;
// speed is kept, mirroring twice gives V back.
TEST(MirrorVelocity, ReflectsTheComponentAlongD) {
  const math::Vec3 V(0.1, 0.02, -0.01), d(1, 1, 0);
  const math::Vec3 m = mirror_velocity(V, d);
  const math::Vec3 n = d.normalized();
  EXPECT_NEAR(m.dot(n), -V.dot(n), 1e-15);
  EXPECT_NEAR((m - m.dot(n) * n - (V - V.dot(n) * n)).norm(), 0, 1e-15);
  EXPECT_NEAR(m.norm(), V.norm(), 1e-15);
  EXPECT_NEAR((mirror_velocity(m, d) - V).norm(), 0, 1e-15);
  // Head-on at a wall straight ahead: the velocity turns back.
  EXPECT_NEAR((mirror_velocity({0.1, 0, 0}, {1, 0, 0}) - math::Vec3(-0.1, 0, 0)).norm(), 0, 1e-15);
}

}  // namespace
}  // namespace snookie::control
