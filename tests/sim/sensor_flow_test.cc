// The lateral line inside the vehicle simulation (stages 1-3 of sim::step): obstacles near the
// nose, the flow at Snookie's eight sensors (eqs 6-7), the thermistors (eqs 1-5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "geometry/nearest_surface.h"
#include "mesh/mesh_query.h"
#include "sim/step.h"
#include "tests/support/mesh_writer.h"
#include "tests/support/shapes.h"
#include "world/world_file.h"

namespace snookie::sim {
namespace {

using math::Vec3;

constexpr double kPi = std::numbers::pi;
// Snookie (§II, §IV, vehicle file): a = 12.5 cm, L = 74 cm; the nose centre N sits L/2 - a ahead
// of the hull centre (= G, cg_offset 0); eight sensors at polar 45°, azimuths 22.5° + k·45°.
constexpr double kA = 0.125;
constexpr double kNoseAhead = 0.37 - 0.125;
constexpr double kPolar = kPi / 4;

model::Model load(const std::string& yaml) {
  return world::load_world_string(yaml, "<test>", SNOOKIE_WORLDS_DIR);
}

// Sensor geometry written out from the vehicle file's angles: position relative to N and the
// backward meridian direction s = ∂n/∂θ, body axes.
Vec3 sensor_normal(double azimuth) {
  return {std::cos(kPolar), std::sin(kPolar) * std::cos(azimuth),
          std::sin(kPolar) * std::sin(azimuth)};
}
Vec3 sensor_direction(double azimuth) {
  return {-std::sin(kPolar), std::cos(kPolar) * std::cos(azimuth),
          std::cos(kPolar) * std::sin(azimuth)};
}
double sensor_azimuth(int i) { return (22.5 + 45.0 * i) * kPi / 180; }

// The steady voltage U = R(T)·I at the root of I²R(T) = (A + B|v|ⁿ)(T - T∞), by bisection here.
double steady_voltage(const Thermistor& p, double speed, double T_inf) {
  auto balance = [&](double T) {
    const double R = p.R0 * std::exp(p.beta * (1 / p.T0 - 1 / T));
    return p.current * p.current * R - (p.A + p.B * std::pow(std::abs(speed), p.n)) * (T - T_inf);
  };
  double lo = T_inf, hi = T_inf + 500;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (balance(mid) > 0 ? lo : hi) = mid;
  }
  const double T = 0.5 * (lo + hi);
  return p.R0 * std::exp(p.beta * (1 / p.T0 - 1 / T)) * p.current;
}

int sensor_index(const model::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.vehicle.sensors.size(); ++i)
    if (m.vehicle.sensors[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no sensor " << name;
  return 0;
}

TEST(LateralLine, VehicleFileHasThePapersSensors) {
  const model::Model m = load("vehicle: {file: vehicles/snookie.yaml}\n");
  ASSERT_EQ(m.vehicle.sensors.size(), 8u);
  for (size_t i = 0; i < 8; ++i) {
    const model::Sensor& s = m.vehicle.sensors[i];
    const double az = sensor_azimuth(static_cast<int>(i));
    // Placement is trigonometry of ~1: rounding only.
    EXPECT_NEAR((s.position_N - kA * sensor_normal(az)).norm(), 0, 1e-15) << s.name;
    EXPECT_NEAR((s.direction - sensor_direction(az)).norm(), 0, 1e-15) << s.name;
    const Thermistor& p = s.thermistor;  // §III's numbers
    EXPECT_EQ(p.A, 1.03e-3);
    EXPECT_EQ(p.B, 0.74e-3);
    EXPECT_EQ(p.n, 0.34);
    EXPECT_EQ(p.C, 9e-5);
    EXPECT_EQ(p.beta, -3090);
    EXPECT_EQ(p.R0, 2000);
    EXPECT_NEAR(p.T0, 293.15, 1e-12);
    EXPECT_EQ(p.current, 0.019);
  }
  EXPECT_NEAR((m.vehicle.r_GN - Vec3(kNoseAhead, 0, 0)).norm(), 0, 1e-15);
}

// Open water: every sensor sits at polar 45° from the direction of motion, so each reads the
// free slip (3/2)V sin 45° and the thermistors stay at the matching steady state.
TEST(LateralLine, OpenWaterStraightRun) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [1, -2, -5], heading_deg: 30, velocity: [0.1, 0, 0]}
)");
  Data d = make_data(m);
  step(m, d);  // stage 2 uses the start velocity, before integration
  const double expected_speed = 1.5 * 0.1 * std::sin(kPolar);
  ASSERT_EQ(d.sensor_speed.size(), 8);
  for (Eigen::Index i = 0; i < 8; ++i) {
    // Closed form; rounding of the frame rotation only.
    EXPECT_NEAR(d.sensor_speed[i], expected_speed, 1e-14) << i;
    // The thermistor started at the steady state for this speed and the speed did not change:
    // Euler keeps the exact root, so only the bisections' ~1e-12 K (1e-13 V) remain.
    const double u = steady_voltage(m.vehicle.sensors[static_cast<size_t>(i)].thermistor,
                                    expected_speed, m.water.temperature);
    EXPECT_NEAR(d.sensor_voltage[i], u, 1e-9) << i;
    EXPECT_TRUE(std::isinf(d.sensor_plane_distance[i])) << i;  // no obstacle, no plane
  }
  std::printf("open water at 0.1 m/s: v_s = %.8f m/s, U = %.6f V\n", d.sensor_speed[0],
              d.sensor_voltage[0]);
  RecordProperty("open_water_slip_m_s", std::to_string(d.sensor_speed[0]));
}

// The flow stage reads the sensors a batch of eight at a time; with 3 or 11 sensors (a partial
// batch, a full one and a partial one) every sensor still reads its own free slip
// (3/2)|V| sin θ, θ between its own normal and V, and its own direction's share of it.
TEST(LateralLine, SensorCountsThatAreNotABatchReadEachSensorsOwnSlip) {
  const model::Model base = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5], heading_deg: 20, velocity: [0.1, 0.02, -0.01]}
)");
  for (const int count : {3, 11}) {
    model::Model m = base;
    model::VehicleParams params = base.vehicle.params;
    params.sensors.clear();
    for (int i = 0; i < count; ++i) {
      model::SensorSpec spec = base.vehicle.params.sensors[static_cast<size_t>(i % 8)];
      spec.name = std::to_string(i);
      spec.polar = (20.0 + 6.0 * i) * kPi / 180;
      spec.azimuth = (10.0 + 33.0 * i) * kPi / 180;
      params.sensors.push_back(spec);
    }
    model::finalize(m, params);
    Data d = make_data(m);
    const math::Quat q_WB = d.q_WB;
    step(m, d);
    const Vec3 V = d.v_WN;
    ASSERT_EQ(d.sensor_speed.size(), count);
    for (int i = 0; i < count; ++i) {
      const double th = (20.0 + 6.0 * i) * kPi / 180, ph = (10.0 + 33.0 * i) * kPi / 180;
      const Vec3 n =
          q_WB * Vec3(std::cos(th), std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph));
      const Vec3 s =
          q_WB * Vec3(-std::sin(th), std::cos(th) * std::cos(ph), std::cos(th) * std::sin(ph));
      // Potential flow past a sphere: the surface velocity relative to the sphere is
      // (3/2)(n × V) × n; the sensor reads its component along s (eq 7), here -(3/2) V·s.
      const double expected = -1.5 * V.dot(s);
      EXPECT_NEAR(d.sensor_speed[i], expected, 1e-13) << count << " sensors, sensor " << i;
      EXPECT_LE(std::abs(d.sensor_speed[i]),
                1.5 * V.norm() * n.cross(V.normalized()).norm() + 1e-13);
    }
  }
}

// Under thrust the speed changes, and each step's reading is the free slip (3/2)|V| sin θ_i for
// the nose velocity V of that step, θ_i the angle between the sensor's normal and V.
TEST(LateralLine, OpenWaterSlipFollowsTheNoseSpeed) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5], heading_deg: -60, velocity: [0.1, 0, 0]}
schedule:
  - {t: 0, surge: 4}
)");
  Data d = make_data(m);
  for (int k = 0; k < 500; ++k) {
    const math::Quat q_WB = d.q_WB;
    step(m, d);
    const Vec3 V = d.v_WN;  // the nose velocity stage 1 used
    for (int i = 0; i < 8; ++i) {
      const Vec3 n = q_WB * sensor_normal(sensor_azimuth(i));
      const double sin_theta = n.cross(V.normalized()).norm();
      EXPECT_NEAR(d.sensor_speed[i], 1.5 * V.norm() * sin_theta, 1e-13)
          << "step " << k;  // rounding
    }
  }
  EXPECT_GT(d.v_WN.norm(), 0.15);  // the speed did change
}

TEST(LateralLine, WallBeyondObstacleRangeHasNoEffect) {
  const std::string head = R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5], velocity: [0.1, 0, 0]}
sensors: {integrator: fast, obstacle_range: 1.0}
)";
  const model::Model open = load(head);
  // N is at y = 0; the wall 1.625 m away is 1.5 m from the nose surface, beyond the 1 m range.
  const model::Model far = load(
      head + "obstacles:\n  - {name: w, type: wall, point: [0, 1.625, 0], normal: [0, -1, 0]}\n");
  // 0.8 m from N (0.675 m from the nose surface): within range.
  const double y_near = 0.8;
  const model::Model near = load(
      head + "obstacles:\n  - {name: w, type: wall, point: [0, 0.8, 0], normal: [0, -1, 0]}\n");
  Data d_open = make_data(open), d_far = make_data(far), d_near = make_data(near);
  for (int k = 0; k < 200; ++k) {
    step(open, d_open);
    step(far, d_far);
    EXPECT_TRUE(d_far.nearby.empty());
    EXPECT_EQ(d_far.sensor_speed, d_open.sensor_speed);  // exactly: nothing was added
    EXPECT_EQ(d_far.sensor_voltage, d_open.sensor_voltage);
  }
  // The near wall is seen, and its effect is eq (6)-(7) written out: with N at the origin of its
  // own frame, D = (0, -y_near, 0) from the wall to N, V' = V - 2D(D·V)/|D|².
  auto dipole = [](const Vec3& r, const Vec3& V) {
    const double rn = r.norm();
    return Vec3(std::pow(kA, 3) / (2 * std::pow(rn, 5)) * (3 * V.dot(r) * r - rn * rn * V));
  };
  const Vec3 V(0.1, 0, 0), D(0, -y_near, 0);
  const Vec3 Vm = V - 2 * D * D.dot(V) / D.squaredNorm();
  step(near, d_near);
  ASSERT_EQ(d_near.nearby.size(), 1u);
  for (int i = 0; i < 8; ++i) {
    const Vec3 r = kA * sensor_normal(sensor_azimuth(i));
    const double vs =
        (dipole(r, V) + dipole(2 * D + r, Vm) - V).dot(sensor_direction(sensor_azimuth(i)));
    EXPECT_NEAR(d_near.sensor_speed[i], vs, 1e-14) << i;  // closed form; rounding only
    EXPECT_GT(std::abs(d_near.sensor_speed[i] - 1.5 * 0.1 * std::sin(kPolar)), 1e-6) << i;
  }
}

// The glide past a box on the left (+y), the mirror world (y -> -y: box on the right, yaw
// commands negated), and the sensor pairs the mirror swaps.
std::string pass_world(double side) {
  const std::string y =
      std::to_string(side * 0.26);  // near face at |y| = 0.21: 8.5 cm from the hull
  const std::string yaw = std::to_string(side * 0.02);
  return R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5], velocity: [0.2, 0, 0]}
sensors: {integrator: fast, obstacle_range: 1.0}
simulation: {dt: 0.001, duration: 5}
obstacles:
  - {name: block, type: box, center: [0.9, )" +
         y + R"(, -5], size: [0.6, 0.1, 1.0]}
schedule:
  - {t: 0, surge: 0.3}
  - {t: 1, surge: 0.3, yaw: )" +
         yaw + R"(}
  - {t: 2, surge: 0.3, yaw: )" +
         std::to_string(-side * 0.02) + R"(}
  - {t: 3, surge: 0.3}
)";
}

TEST(LateralLine, MirroredPassesSwapLeftAndRight) {
  const model::Model left = load(pass_world(+1)), right = load(pass_world(-1));
  const std::vector<std::pair<std::string, std::string>> pairs = {{"left_up", "right_up"},
                                                                  {"up_left", "up_right"},
                                                                  {"left_down", "right_down"},
                                                                  {"down_left", "down_right"}};
  Data dl = make_data(left), dr = make_data(right);
  double worst = 0, largest_asymmetry = 0, largest_change = 0;
  const double u0 = dl.sensor_voltage[0];
  const long steps = std::lround(left.sim.duration / left.sim.dt);
  for (long k = 0; k < steps; ++k) {
    step(left, dl);
    step(right, dr);
    ASSERT_EQ(dl.outcome.result, Result::kOk);
    ASSERT_EQ(dr.outcome.result, Result::kOk);
    for (const auto& [a, b] : pairs) {
      const int la = sensor_index(left, a), lb = sensor_index(left, b);
      worst = std::max({worst, std::abs(dl.sensor_voltage[la] - dr.sensor_voltage[lb]),
                        std::abs(dl.sensor_voltage[lb] - dr.sensor_voltage[la])});
      largest_asymmetry =
          std::max(largest_asymmetry, std::abs(dl.sensor_voltage[la] - dl.sensor_voltage[lb]));
    }
    largest_change = std::max(largest_change, (dl.sensor_voltage.array() - u0).abs().maxCoeff());
  }
  // The mirror world is the same computation with y negated; the sensor positions come from
  // cos/sin of mirrored angles that differ in the last bit, and Bullet integrates two mirrored
  // states: differences stay at rounding, far below a µV. 1e-9 V.
  EXPECT_LT(worst, 1e-9);
  // The test has teeth: the wall side and the far side do read differently (by far more than
  // the swap error), and the pass changes the signals.
  EXPECT_GT(largest_asymmetry, 1e-4);
  EXPECT_GT(largest_change, 1e-4);
  EXPECT_FALSE(dl.outcome.first_contact.has_value());
  std::printf("mirrored passes: max swap difference %.3g V, left-right asymmetry %.3g V\n", worst,
              largest_asymmetry);
}

// A run of several seconds along a wall a few cm from the hull, turning open-loop towards and
// away from it; once with each thermistor integrator. The dynamics do not depend on the
// sensors, so both runs follow the same path.
std::string turning_run(const std::string& integrator) {
  return R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5], velocity: [0.2, 0, 0]}
sensors: {integrator: )" +
         integrator + R"(, obstacle_range: 1.0}
simulation: {dt: 0.001, duration: 4}
obstacles:
  - {name: wall, type: wall, point: [0, 0.16, 0], normal: [0, -1, 0]}
schedule:
  - {t: 0, surge: 0.3, yaw: 0.3}
  - {t: 1, surge: 0.3, yaw: -0.6}
  - {t: 2, surge: 0.3, yaw: 0.3}
  - {t: 3, surge: 0.3}
)";
}

TEST(LateralLine, FastAndPaperIntegratorsAgreeAlongAWall) {
  const model::Model fast = load(turning_run("fast")), paper = load(turning_run("paper"));
  ASSERT_EQ(fast.sensors.integrator, SensorIntegrator::kFast);
  ASSERT_EQ(paper.sensors.integrator, SensorIntegrator::kPaper);
  Data df = make_data(fast), dp = make_data(paper);
  double worst = 0, min_gap = 1e9, span_lo = 1e9, span_hi = -1e9;
  const long steps = std::lround(fast.sim.duration / fast.sim.dt);
  for (long k = 0; k < steps; ++k) {
    step(fast, df);
    step(paper, dp);
    ASSERT_EQ(df.p_WB, dp.p_WB);  // same path, bit for bit
    worst = std::max(worst, (df.sensor_voltage - dp.sensor_voltage).cwiseAbs().maxCoeff());
    min_gap = std::min(min_gap, df.sensor_plane_distance.minCoeff());
    span_lo = std::min(span_lo, df.sensor_voltage.minCoeff());
    span_hi = std::max(span_hi, df.sensor_voltage.maxCoeff());
  }
  // The requirement: 0.01 mV.
  EXPECT_LT(worst, 1e-5);
  // The setting took effect: the two schemes do not round alike.
  EXPECT_GT(worst, 0);
  // The hull grazes the wall at about 1.23 s (Collision.GrazingContactIsReported); the path is
  // the same for both integrators, which is all this test needs.
  EXPECT_LT(min_gap, 0.08);  // the wall was within a few cm of a sensor
  std::printf(
      "fast vs paper along a wall: max |dU| = %.4g uV (signals span %.4f V, closest sensor %.1f "
      "mm)\n",
      1e6 * worst, span_hi - span_lo, 1e3 * min_gap);
  RecordProperty("fast_paper_max_difference_uV", std::to_string(1e6 * worst));
}

TEST(LateralLine, PlaneDistanceIsTheSensorsDistanceToTheWall) {
  const model::Model m = load(turning_run("fast"));
  Data d = make_data(m);
  const Vec3 q(0, 0.16, 0), n(0, -1, 0);  // the wall of turning_run
  for (long k = 0; k < 4000; ++k) {
    const Vec3 p_WB = d.p_WB;
    const math::Quat q_WB = d.q_WB;
    step(m, d);  // stage 2 uses the pose at the start of the step
    if (k % 100 != 0) continue;
    for (int i = 0; i < 8; ++i) {
      const Vec3 r_W =
          p_WB + q_WB * (Vec3(kNoseAhead, 0, 0) + kA * sensor_normal(sensor_azimuth(i)));
      // Geometry of ~1 m: rounding only.
      EXPECT_NEAR(d.sensor_plane_distance[i], n.dot(r_W - q), 1e-12)
          << "step " << k << " sensor " << i;
    }
  }
}

// A mesh obstacle reaches the flow model as primitives do: gliding at an angle towards the face
// of a closed slab mesh, the sensors feel exactly the flow of the wall primitive in that
// face's plane (the mirror model sees only the tangent plane at the nearest point).
TEST(LateralLine, MeshSlabFeelsLikeTheWallInItsFacePlane) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "snookie_lateral_mesh";
  std::filesystem::create_directories(dir);
  // Half extents that are floats exactly: assimp reads vertices in single precision.
  mesh::write_obj(mesh::box_mesh(Vec3(0.125, 3, 3)), dir / "slab.obj");
  // The face x = -0.125 of the slab, turned by 30° about z and centred at c, is the plane
  // through c + R(-0.125, 0, 0) with normal R(-1, 0, 0).
  const Vec3 c(0.9, 0.2, -5);
  const math::Mat3 R = math::quat_from_rpy(0, 0, 30 * kPi / 180).toRotationMatrix();
  const Vec3 point = c + R * Vec3(-0.125, 0, 0), normal = R * Vec3(-1, 0, 0);
  auto text = [](const Vec3& v) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
    return std::string(buf);
  };
  const std::string head = "vehicle: {file: " + std::string(SNOOKIE_WORLDS_DIR) +
                           "/vehicles/snookie.yaml}\n"
                           "start: {position: [0, 0, -5], heading_deg: 10, velocity: [0.2, 0, 0]}\n"
                           "simulation: {dt: 0.001, duration: 1}\n"
                           "obstacles:\n";
  const model::Model slab = world::load_world_string(
      head + "  - {name: slab, type: mesh, file: slab.obj, position: " + text(c) +
          ", rotation_deg: [0, 0, 30]}\n",
      "slab.yaml", dir);
  const model::Model wall =
      world::load_world_string(head + "  - {name: wall, type: wall, point: " + text(point) +
                                   ", normal: " + text(normal) + "}\n",
                               "wall.yaml", dir);
  Data ds = make_data(slab), dw = make_data(wall);
  double worst = 0, largest_change = 0;
  const Eigen::VectorXd v0 = dw.sensor_speed;
  for (int k = 0; k < 1000; ++k) {
    step(slab, ds);
    step(wall, dw);
    ASSERT_EQ(ds.nearby.size(), 1U);
    ASSERT_EQ(dw.nearby.size(), 1U);
    worst = std::max({worst, (ds.sensor_speed - dw.sensor_speed).cwiseAbs().maxCoeff(),
                      (ds.p_WB - dw.p_WB).norm()});
    largest_change = std::max(largest_change, (dw.sensor_speed - v0).cwiseAbs().maxCoeff());
  }
  EXPECT_FALSE(ds.outcome.first_contact.has_value());
  // The same plane up to rounding of the rotation: 1e-12 m/s.
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR((ds.sensor_voltage - dw.sensor_voltage).cwiseAbs().maxCoeff(), 0, 1e-12);
  EXPECT_GT(largest_change, 1e-3);  // the wall is felt
  std::filesystem::remove_all(dir);
}

// The nose's query of each mesh starts from the triangle the last step found for that mesh
// (Data::surface_hint), and finds what a query without a start finds: two spheres of 1280
// triangles either side of the path, both in range.
TEST(LateralLine, EachMeshsQueryStartsFromItsOwnLastTriangle) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "snookie_lateral_hint";
  std::filesystem::create_directories(dir);
  mesh::write_obj(mesh::icosphere(0.5, 3), dir / "ball.obj");
  const model::Model m = world::load_world_string(
      "vehicle: {file: " + std::string(SNOOKIE_WORLDS_DIR) +
          "/vehicles/snookie.yaml}\n"
          "start: {position: [0, 0, -5], heading_deg: 0, velocity: [0.3, 0, 0]}\n"
          "simulation: {dt: 0.001, duration: 2}\n"
          "sensors: {obstacle_range: 2}\n"
          "obstacles:\n"
          "  - {name: left, type: mesh, file: ball.obj, position: [1.0, 1.2, -5]}\n"
          "  - {name: right, type: mesh, file: ball.obj, position: [1.3, -1.1, -5.2]}\n",
      "hint.yaml", dir);
  Data d = make_data(m);
  int changes = 0;
  std::vector<int> last(2, -1);
  for (int k = 0; k < 1500; ++k) {
    step(m, d);
    ASSERT_EQ(d.nearby.size(), 2U);
    ASSERT_EQ(d.surface_hint.size(), 2U);
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& shape = m.obstacles[i].shape;
      const geometry::SurfacePoint cold = geometry::nearest_surface(shape, d.p_WN);
      const flow::TangentPlane& plane = d.nearby[i];
      ASSERT_EQ(plane.obstacle, static_cast<int>(i));
      EXPECT_LT((plane.point - cold.point).norm(), 1e-12);
      EXPECT_LT((plane.normal - cold.normal).norm(), 1e-12);
      // The hint is a nearest triangle of this mesh, not of the other.
      const mesh::MeshQuery& q = *std::get<geometry::Mesh>(shape).query;
      const int t = d.surface_hint[i];
      ASSERT_GE(t, 0);
      const auto& tri = q.mesh().triangles[static_cast<std::size_t>(t)];
      const Vec3 on = mesh::closest_point_on_triangle(
                          d.p_WN, q.mesh().vertices[static_cast<std::size_t>(tri[0])],
                          q.mesh().vertices[static_cast<std::size_t>(tri[1])],
                          q.mesh().vertices[static_cast<std::size_t>(tri[2])])
                          .point;
      EXPECT_NEAR((d.p_WN - on).norm(), cold.distance, 1e-12);
      if (t != last[i]) ++changes, last[i] = t;
    }
  }
  // The nose passes both balls: the nearest triangles change along the way.
  EXPECT_GT(changes, 6);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace snookie::sim
