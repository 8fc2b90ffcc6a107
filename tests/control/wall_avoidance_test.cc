#include "control/wall_avoidance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "flow/flow_model.h"
#include "sensors/thermistor.h"
#include "world/world_file.h"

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

TEST(WallDetected, TheNormCriterionAloneSeesASymmetricChange) {
  AvoidanceParams p;
  p.criterion = DetectionCriterion::kNorm;
  Eigen::VectorXd u(8);
  u.setConstant(0.9e-3);  // norm 2.5 mV, no difference: an obstacle straight ahead
  EXPECT_TRUE(wall_detected(u, p));
  u.setConstant(0.3e-3);  // norm 0.85 mV
  EXPECT_FALSE(wall_detected(u, p));
  EXPECT_FALSE(wall_detected(Eigen::VectorXd(), p));
  EXPECT_STREQ(criterion_name(p.criterion), "norm");
}

TEST(PopulationVector, WeightsSensorPositionsByFilteredVoltage) {
  const std::vector<math::Vec3> r{{0, 1, 0}, {0, -1, 0}, {1, 0, 0}};
  Eigen::VectorXd u(3);
  u << 2e-3, 1e-3, 0.5e-3;
  const math::Vec3 d = population_vector(u, r);
  EXPECT_NEAR((d - math::Vec3(0.5e-3, 1e-3, 0)).norm(), 0, 1e-18);
}

// The population vector of Snookie's eight sensors, fed with the voltage changes the mirror
// flow model gives when a wall appears at a gap from the nose (steady states with and without
// the wall: what the 2 s high-pass filter sees during an approach), heading along +x at
// 0.1 m/s. It does not point at the wall: every sensor's voltage rises and every r_i leans
// forward by the same a·cos 45°, so D_est stays within 15° of the heading for walls at 0-75°
// incidence and 5-40 cm gaps, and its angle to the true wall direction is the incidence within
// those 15° (closed loop, docs/control.md: 25.8°, 40.3°, 58.6° at 30°, 45°, 60°). Head-on it is
// the heading itself, by symmetry.
TEST(PopulationVector, StaysNearTheHeadingForWallsAtAnyIncidenceWithTheMirrorFlow) {
  const model::Model m = world::load_world(std::string(SNOOKIE_WORLDS_DIR) + "/fig9_wall45.yaml");
  const flow::MirrorSphereFlow flow;
  flow::Nose nose;
  nose.radius = m.vehicle.params.radius;
  nose.velocity = {0.1, 0, 0};
  const double T_inf = m.water.temperature;
  std::vector<math::Vec3> r;
  for (const model::Sensor& s : m.vehicle.sensors) r.push_back(s.position_N);

  auto voltages = [&](const std::vector<flow::TangentPlane>& planes) {
    Eigen::VectorXd u(static_cast<Eigen::Index>(r.size()));
    for (size_t i = 0; i < r.size(); ++i) {
      const model::Sensor& s = m.vehicle.sensors[i];
      const double vs =
          (flow.velocity(nose, planes, nose.center + r[i]) - nose.velocity).dot(s.direction);
      u[static_cast<Eigen::Index>(i)] = sensors::voltage(
          s.thermistor, sensors::steady_temperature(s.thermistor, std::abs(vs), T_inf));
    }
    return u;
  };
  const Eigen::VectorXd open = voltages({});

  for (double gap : {0.05, 0.1, 0.2, 0.4}) {
    for (double alpha_deg : {0.0, 15.0, 30.0, 45.0, 60.0, 75.0}) {
      const double alpha = math::deg_to_rad(alpha_deg);
      const math::Vec3 to_wall(std::cos(alpha), -std::sin(alpha), 0);  // ahead, to the right
      flow::TangentPlane plane;
      plane.point = nose.center + (nose.radius + gap) * to_wall;
      plane.normal = -to_wall;
      const math::Vec3 d = population_vector(voltages({plane}) - open, r);
      ASSERT_GT(d.norm(), 0) << alpha_deg;
      const double off_heading = std::acos(std::clamp(d.normalized().x(), -1.0, 1.0));
      const double to_true = std::acos(std::clamp(d.normalized().dot(to_wall), -1.0, 1.0));
      EXPECT_LT(off_heading, math::deg_to_rad(15)) << "gap " << gap << ", " << alpha_deg << "°";
      EXPECT_NEAR(to_true, alpha, math::deg_to_rad(15))
          << "gap " << gap << ", " << alpha_deg << "°";
      if (alpha_deg == 0) {
        EXPECT_LT(off_heading, 1e-6) << "gap " << gap;
      }
    }
  }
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

// Along the wall: the part of V in the plane perpendicular to d, perpendicular to d, the
// shortest turn away from it (the turn is 90° less the incidence, where the mirror's is 180°
// less twice the incidence); straight at the wall, the left of it.
TEST(AlongVelocity, KeepsThePartInTheTangentPlane) {
  const math::Vec3 V(0.1, 0, 0);
  for (double incidence_deg : {10.0, 30.0, 45.0, 60.0, 80.0}) {
    const double a = incidence_deg * M_PI / 180;
    const math::Vec3 d(std::cos(a), -std::sin(a), 0);  // the wall lies ahead and to the right
    const math::Vec3 along = along_velocity(V, d);
    EXPECT_NEAR(along.dot(d), 0, 1e-15);
    EXPECT_NEAR(along.norm(), V.norm() * std::sin(a), 1e-15);
    const double turn = std::atan2(along.y(), along.x());
    EXPECT_NEAR(turn, M_PI / 2 - a, 1e-12) << incidence_deg;
    const math::Vec3 mirrored = steer_away(Steering::kMirror, V, d);
    EXPECT_NEAR(std::atan2(mirrored.y(), mirrored.x()), M_PI - 2 * a, 1e-12) << incidence_deg;
    EXPECT_EQ(steer_away(Steering::kAlong, V, d), along);
  }
  // Head-on: nothing of V lies in the plane; the unit vector to the left.
  EXPECT_NEAR((along_velocity(V, {2, 0, 0}) - math::Vec3(0, 1, 0)).norm(), 0, 1e-15);
  // A vertical d leaves a horizontal V as it is.
  EXPECT_EQ(along_velocity(V, {0, 0, -1}), V);
}

}  // namespace
}  // namespace snookie::control
