// The direction estimates of a detection against the true direction to a wall, for incidences
// 0-80°: the paper's population vector and the pattern fit of the compensated detector.
#include "sim/wall_direction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "sensors/thermistor.h"
#include "sim/step.h"
#include "world/world_file.h"

namespace snookie::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// Snookie cruising at 0.1 m/s towards a wall 1 m ahead at `incidence_deg` (the angle between
// the heading and the wall's normal), as the Fig. 9 worlds, with the norm criterion (the
// double one cannot see a wall straight ahead).
model::Model wall_world(double incidence_deg, const std::string& avoidance) {
  const double i = incidence_deg * kPi / 180;
  char normal[96];
  std::snprintf(normal, sizeof normal, "[%.17g, %.17g, 0]", -std::cos(i), std::sin(i));
  return world::load_world_string(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}
obstacles:
  - {name: wall, type: wall, point: [1.0, 0, 0], normal: )" +
                                      std::string(normal) + R"(}
mission: {speed: 0.1, depth: 2, avoidance: {criterion: norm, )" +
                                      avoidance + R"(}}
simulation: {duration: 60, dt: 0.001, stop_on_contact: true}
)",
                                  "<test>", SNOOKIE_WORLDS_DIR);
}

// The angle between the first detection's estimated and true directions [rad]; NaN if none.
double first_detection_error(const model::Model& m, double* time) {
  Data d = make_data(m);
  run(m, d);
  for (const AvoidanceEvent& e : d.outcome.events) {
    if (e.phase != Phase::kReverse) continue;
    *time = e.time;
    return e.angle_error;
  }
  return NAN;
}

TEST(WallDirection, PatternFitIsWithinTenDegreesForIncidencesUpTo80) {
  double worst_pattern = 0, worst_population = 0;
  for (int incidence = 0; incidence <= 80; incidence += 10) {
    double t_pop = NAN, t_pat = NAN;
    const double population = first_detection_error(wall_world(incidence, ""), &t_pop);
    const double pattern = first_detection_error(
        wall_world(incidence, "detector: compensated, estimator: pattern"), &t_pat);
    ASSERT_TRUE(std::isfinite(pattern)) << incidence << "°: no detection";
    EXPECT_LT(pattern, 10 * kPi / 180) << incidence << "°";
    worst_pattern = std::max(worst_pattern, pattern);
    if (std::isfinite(population)) worst_population = std::max(worst_population, population);
    std::printf("incidence %2d°: population %5.1f° (at %.2f s), pattern %5.1f° (at %.2f s)\n",
                incidence, population * 180 / kPi, t_pop, pattern * 180 / kPi, t_pat);
  }
  RecordProperty("worst_pattern_deg", std::to_string(worst_pattern * 180 / kPi));
  RecordProperty("worst_population_deg", std::to_string(worst_population * 180 / kPi));
}

// The fit inverts the flow model: a residual made from the change a plane makes to the sensors'
// flow speeds (times their steady sensitivity) gives back the plane's direction and distance,
// for planes ahead, to either side, tilted, near and far, on and off the fit's grid. (This checks
// the solver; that the model's residual is what the thermistors give is the closed-loop test
// above.)
TEST(WallDirection, RecoversAPlaneFromTheFlowChangeItMakes) {
  const model::Model m = wall_world(0, "detector: compensated, estimator: pattern");
  const model::Vehicle& v = m.vehicle;
  SelfMotion s;
  s.v_B = math::Vec3(0.1, 0, 0);
  auto speeds = [&](const std::vector<flow::TangentPlane>& planes) {
    const flow::Nose nose{math::Vec3::Zero(), s.v_B, v.params.radius};
    flow::PointBatch f;
    m.sensors.flow->velocities(nose, planes, v.sensor_batches[0].position_N, f);
    Eigen::VectorXd out(8);
    for (int i = 0; i < 8; ++i) {
      out[i] = std::abs(
          (f.row(i).transpose() - s.v_B).dot(v.sensor_batches[0].direction.row(i).transpose()));
    }
    return out;
  };
  ASSERT_EQ(v.sensors.size(), 8u);
  const Eigen::VectorXd free_speed = speeds({});
  for (const double alpha_deg : {0.0, 20.0, 40.0, 60.0}) {
    for (const double side : {-1.0, 1.0}) {
      for (const double gap : {0.1, 0.3}) {
        // Off the fit's grid too: 7° more in polar angle and an azimuth of 35° from the side,
        // so that the plane also leans up or down.
        const double a = (alpha_deg + (gap < 0.2 ? 0 : 7)) * kPi / 180;
        const double b = gap < 0.2 ? 0 : 35 * kPi / 180;
        const math::Vec3 d(std::cos(a), side * std::sin(a) * std::cos(b),
                           std::sin(a) * std::sin(b));
        const Eigen::VectorXd change = speeds({{0, (v.params.radius + gap) * d, -d}}) - free_speed;
        Eigen::VectorXd residual(8);
        for (int i = 0; i < 8; ++i) {
          residual[i] =
              change[i] * sensors::steady_sensitivity(v.sensors[static_cast<size_t>(i)].thermistor,
                                                      free_speed[i], m.water.temperature);
        }
        const WallEstimate w = estimate_wall_direction(m, s, residual);
        EXPECT_LT(std::acos(std::min(1.0, w.direction_B.dot(d))), 1e-3)
            << alpha_deg << "° side " << side << " gap " << gap;
        EXPECT_NEAR(w.gap, gap, 1e-3) << alpha_deg << "° side " << side << " gap " << gap;
        EXPECT_GT(w.score, 0.999);
      }
    }
  }
}

}  // namespace
}  // namespace snookie::sim
