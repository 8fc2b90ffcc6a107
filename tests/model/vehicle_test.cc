#include "model/vehicle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "hydro/added_mass.h"
#include "hydro/capsule.h"

namespace snookie::model {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1000;

// The six thrusters of worlds/vehicles/snookie.yaml, positions relative to the hull centre.
VehicleParams snookie_params() {
  VehicleParams p;
  p.radius = 0.125;
  p.length = 0.74;
  auto add = [&](const char* name, math::Vec3 pos, math::Vec3 dir) {
    p.thrusters.push_back({name, pos, dir, 7});
  };
  add("upper_left", {-0.25, 0.13, 0.13}, {1, 0, 0});
  add("upper_right", {-0.25, -0.13, 0.13}, {1, 0, 0});
  add("lower_left", {-0.25, 0.13, -0.13}, {1, 0, 0});
  add("lower_right", {-0.25, -0.13, -0.13}, {1, 0, 0});
  add("vertical_left", {0.00, 0.20, 0.00}, {0, 0, 1});
  add("vertical_right", {0.00, -0.20, 0.00}, {0, 0, 1});
  return p;
}

math::Mat6 random_spd(std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(-1, 1);
  math::Mat6 a;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) a(r, c) = uni(rng);
  return a * a.transpose() + 0.1 * math::Mat6::Identity();
}

math::Vec3 random_vec3(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> uni(-scale, scale);
  return {uni(rng), uni(rng), uni(rng)};
}

// Matrix comparisons of values built from the same few products: 1e-12 relative is ample.
constexpr double kRel = 1e-12;

TEST(Vehicle, SnookieMassIsThePapersNeutralBuoyancyFormula) {
  const Vehicle v = build_vehicle(snookie_params(), kRho);
  const double a = 0.125, length = 0.74;
  // §V-A: m ≈ ρπ[4a³/3 + a²(L - 2a)].
  const double m = kRho * kPi * (4 * a * a * a / 3 + a * a * (length - 2 * a));
  EXPECT_NEAR(v.mass, m, 1e-12);
  EXPECT_NEAR(v.mass, 32.23, 0.005);            // 32.234 by hand; the paper prints "32 kg"
  EXPECT_NEAR(v.volume * kRho, v.mass, 1e-12);  // neutral buoyancy
  // An explicit mass overrides the default.
  VehicleParams heavy = snookie_params();
  heavy.mass = 33.5;
  EXPECT_EQ(build_vehicle(heavy, kRho).mass, 33.5);
}

TEST(Vehicle, VirtualMassIsSymmetricPositiveDefinite) {
  VehicleParams offset = snookie_params();
  offset.cg_offset = math::Vec3(0.01, -0.005, -0.02);
  for (const VehicleParams& p : {snookie_params(), offset}) {
    const Vehicle v = build_vehicle(p, kRho);
    EXPECT_NEAR((v.mu - v.mu.transpose()).norm(), 0, kRel * v.mu.norm());
    EXPECT_NEAR((v.mu - v.rigid_mass - v.added_mass).norm(), 0, kRel * v.mu.norm());  // eq (14)
    const Eigen::SelfAdjointEigenSolver<math::Mat6> eig(v.mu);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0);
    EXPECT_NEAR((v.mu_inv * v.mu - math::Mat6::Identity()).norm(), 0, 1e-10);
  }
}

TEST(Vehicle, SnookieMassMatricesAboutTheHullCentre) {
  // cg_offset = 0: G is the hull centre, M_RB = diag(m, m, m, I_capsule) and M_A is the
  // spheroid's (b = L/2, a) about its centre, both diagonal.
  const Vehicle v = build_vehicle(snookie_params(), kRho);
  math::Mat6 rigid = math::Mat6::Zero();
  rigid.block<3, 3>(0, 0) = v.mass * math::Mat3::Identity();
  rigid.block<3, 3>(3, 3) = hydro::capsule_inertia(0.125, 0.74, v.mass);
  EXPECT_NEAR((v.rigid_mass - rigid).norm(), 0, kRel * rigid.norm());
  EXPECT_NEAR((v.inertia - rigid.block<3, 3>(3, 3)).norm(), 0, kRel);
  const math::Mat6 added = hydro::spheroid_added_mass(0.37, 0.125, kRho);
  EXPECT_NEAR((v.added_mass - added).norm(), 0, kRel * added.norm());
  // Design figures (DESIGN.md): surge added mass ≈ 3 kg, sway and heave ≈ 19 kg.
  EXPECT_NEAR(v.mu(0, 0) - v.mass, 3.0, 0.1);
  EXPECT_NEAR(v.mu(1, 1) - v.mass, 19.4, 0.2);
}

TEST(Vehicle, DragAreasOfEqs15And16) {
  const Vehicle v = build_vehicle(snookie_params(), kRho);
  const double a = 0.125, length = 0.74;
  EXPECT_NEAR(v.drag.area_forward, kPi * a * a, 1e-15);                          // A_f
  EXPECT_NEAR(v.drag.area_side, kPi * a * a + 2 * a * (length - 2 * a), 1e-15);  // A_s
  EXPECT_NEAR(v.drag.area_side, 0.04909 + 0.1225, 1e-5);  // by hand: πa² + 2·0.125·0.49
  EXPECT_EQ(v.drag.c_forward, 0.3);
  EXPECT_EQ(v.drag.c_side, 0.3);
}

TEST(Vehicle, ThrusterColumnsAreForceAndMomentAboutG) {
  // Column = (d, r × d), r from G to the thrust point; worked out by hand.
  const Vehicle v = build_vehicle(snookie_params(), kRho);
  ASSERT_EQ(v.thruster_matrix.cols(), 6);
  // upper_left at (-0.25, 0.13, 0.13) pushing +x: r × x̂ = (0, r_z, -r_y) = (0, 0.13, -0.13).
  math::Vec6 upper_left;
  upper_left << 1, 0, 0, 0, 0.13, -0.13;
  EXPECT_NEAR((v.thruster_matrix.col(0) - upper_left).norm(), 0, 1e-15);
  // vertical_right at (0, -0.20, 0) pushing +z: r × ẑ = (r_y, -r_x, 0) = (-0.20, 0, 0).
  math::Vec6 vertical_right;
  vertical_right << 0, 0, 1, -0.20, 0, 0;
  EXPECT_NEAR((v.thruster_matrix.col(5) - vertical_right).norm(), 0, 1e-15);

  // With the centre of gravity moved to (0.01, 0, -0.02) from the hull centre, the lever arms
  // are position - cg_offset: upper_left (-0.26, 0.13, 0.15) gives (0, 0.15, -0.13);
  // vertical_right (-0.01, -0.20, 0.02) gives (-0.20, 0.01, 0).
  VehicleParams p = snookie_params();
  p.cg_offset = math::Vec3(0.01, 0, -0.02);
  const Vehicle w = build_vehicle(p, kRho);
  upper_left << 1, 0, 0, 0, 0.15, -0.13;
  vertical_right << 0, 0, 1, -0.20, 0.01, 0;
  EXPECT_NEAR((w.thruster_matrix.col(0) - upper_left).norm(), 0, 1e-15);
  EXPECT_NEAR((w.thruster_matrix.col(5) - vertical_right).norm(), 0, 1e-15);
}

TEST(Vehicle, ThrusterDirectionIsNormalised) {
  VehicleParams p = snookie_params();
  p.thrusters[4].direction = math::Vec3(0, 0, 2.5);
  const Vehicle v = build_vehicle(p, kRho);
  math::Vec6 vertical_left;
  vertical_left << 0, 0, 1, 0.20, 0, 0;  // r × ẑ = (r_y, -r_x, 0)
  EXPECT_NEAR((v.thruster_matrix.col(4) - vertical_left).norm(), 0, 1e-15);
  EXPECT_NEAR(v.params.thrusters[4].direction.norm(), 1, 1e-15);
}

TEST(Vehicle, CgOffsetMovesBuoyancyAndNoseCentres) {
  VehicleParams p = snookie_params();
  const Vehicle centred = build_vehicle(p, kRho);
  EXPECT_EQ(centred.r_GB, math::Vec3::Zero());
  // The nose sphere's centre is one radius behind the tip: L/2 - a = 0.245 m ahead.
  EXPECT_NEAR((centred.r_GN - math::Vec3(0.245, 0, 0)).norm(), 0, 1e-15);

  p.cg_offset = math::Vec3(0.01, -0.003, -0.02);  // G below and ahead of the hull centre
  const Vehicle v = build_vehicle(p, kRho);
  EXPECT_NEAR((v.r_GB - math::Vec3(-0.01, 0.003, 0.02)).norm(), 0, 1e-15);
  EXPECT_NEAR((v.r_GN - math::Vec3(0.235, 0.003, 0.02)).norm(), 0, 1e-15);
  // Added mass belongs to the hull shape, centred on B: moved to G it must equal the
  // spheroid's about B, transformed by the rule below.
  const math::Mat6 added_B = hydro::spheroid_added_mass(0.37, 0.125, kRho);
  EXPECT_NEAR((v.added_mass - shift_mass_matrix(added_B, v.r_GB)).norm(), 0, kRel * 100);
}

TEST(Vehicle, RigidMassAboutTheCentreOfGravityHasNoCoupling) {
  // The body frame's origin is G, the centre of gravity (DESIGN.md; the restoring wrench puts
  // the weight there). The paper's M (§V-B) with c = centre of gravity relative to the origin
  // = 0 is block-diagonal: a pure rotation about G carries no linear momentum.
  VehicleParams p = snookie_params();
  p.cg_offset = math::Vec3(0.01, -0.003, -0.02);
  const Vehicle v = build_vehicle(p, kRho);
  const math::Mat3 upper_right = v.rigid_mass.block<3, 3>(0, 3);
  const math::Mat3 lower_left = v.rigid_mass.block<3, 3>(3, 0);
  EXPECT_NEAR(upper_right.norm(), 0, 1e-15) << "rotation about G moves no mass";
  EXPECT_NEAR(lower_left.norm(), 0, 1e-15) << "translation carries no angular momentum about G";
  EXPECT_NEAR((v.rigid_mass.block<3, 3>(0, 0) - v.mass * math::Mat3::Identity()).norm(), 0, 1e-15);
  // The inertia about G: the uniform capsule's centroidal inertia (the documented choice in
  // vehicle.cc: the ballast that moves G leaves the inertia unchanged).
  const math::Mat3 expected = hydro::capsule_inertia(0.125, 0.74, v.mass);
  EXPECT_NEAR((v.inertia - expected).norm(), 0, kRel);
  EXPECT_NEAR((v.rigid_mass.block<3, 3>(3, 3) - expected).norm(), 0, kRel);
}

TEST(VehicleShiftMassMatrix, KineticEnergyIsTheSameAtEitherPoint) {
  // ½ ν_Gᵀ M_G ν_G = ½ ν_Cᵀ M_C ν_C with ν_C = (v + ω × r_GC, ω): the velocity of the point C
  // of the rigid body, and the same angular velocity.
  std::mt19937 rng(6);
  for (int trial = 0; trial < 30; ++trial) {
    const math::Mat6 m_c = random_spd(rng);
    const math::Vec3 r_gc = random_vec3(rng, 0.5);
    const math::Vec3 v = random_vec3(rng, 2), w = random_vec3(rng, 2);
    math::Vec6 nu_g, nu_c;
    nu_g << v, w;
    nu_c << v + w.cross(r_gc), w;
    const math::Mat6 m_g = shift_mass_matrix(m_c, r_gc);
    const double e_g = 0.5 * nu_g.dot(m_g * nu_g), e_c = 0.5 * nu_c.dot(m_c * nu_c);
    EXPECT_NEAR(e_g, e_c, kRel * 100 * e_c) << trial;
    // The impulse transforms like a wrench: same linear part, moment picks up r_GC × p_lin.
    const math::Vec6 p_c = m_c * nu_c, p_g = m_g * nu_g;
    EXPECT_NEAR((p_g.head<3>() - p_c.head<3>()).norm(), 0, 1e-12 * p_c.norm());
    EXPECT_NEAR((p_g.tail<3>() - (p_c.tail<3>() + r_gc.cross(p_c.head<3>()))).norm(), 0,
                1e-12 * p_c.norm());
    EXPECT_NEAR((m_g - m_g.transpose()).norm(), 0, kRel * m_g.norm());
  }
}

TEST(VehicleShiftMassMatrix, RigidBodyGivesThePapersMassMatrix) {
  // A rigid body with its centre of mass at C, M_C = diag(m1, I_C), seen from an origin G with
  // c = r_GC: the paper's (§V-B) M = [[m1, -m c×], [m c×, I_G]] with the parallel-axis
  // I_G = I_C + m(|c|² 1 - c cᵀ).
  const double m = 4.0;
  const math::Mat3 i_c = math::Vec3(0.3, 0.5, 0.7).asDiagonal();
  const math::Vec3 c(0.1, -0.2, 0.3);
  math::Mat6 m_c = math::Mat6::Zero();
  m_c.block<3, 3>(0, 0) = m * math::Mat3::Identity();
  m_c.block<3, 3>(3, 3) = i_c;
  math::Mat3 c_cross;
  c_cross << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;  // the paper's c×
  math::Mat6 paper = math::Mat6::Zero();
  paper.block<3, 3>(0, 0) = m * math::Mat3::Identity();
  paper.block<3, 3>(0, 3) = -m * c_cross;
  paper.block<3, 3>(3, 0) = m * c_cross;
  paper.block<3, 3>(3, 3) =
      i_c + m * (c.squaredNorm() * math::Mat3::Identity() - c * c.transpose());
  EXPECT_NEAR((shift_mass_matrix(m_c, c) - paper).norm(), 0, 1e-14);
  // No shift, no change.
  EXPECT_EQ(shift_mass_matrix(m_c, math::Vec3::Zero()), m_c);
}

TEST(Vehicle, InvalidParametersThrow) {
  auto with = [](auto change) {
    VehicleParams p = snookie_params();
    change(p);
    return p;
  };
  EXPECT_THROW(build_vehicle(with([](VehicleParams& p) { p.radius = 0; }), kRho),
               std::invalid_argument);
  EXPECT_THROW(build_vehicle(with([](VehicleParams& p) { p.radius = -0.1; }), kRho),
               std::invalid_argument);
  EXPECT_THROW(build_vehicle(with([](VehicleParams& p) { p.radius = NAN; }), kRho),
               std::invalid_argument);
  EXPECT_THROW(build_vehicle(with([](VehicleParams& p) { p.length = 0.2; }), kRho),
               std::invalid_argument);  // shorter than its two caps (2a = 0.25)
  EXPECT_THROW(build_vehicle(with([](VehicleParams& p) { p.length = NAN; }), kRho),
               std::invalid_argument);
  EXPECT_THROW(build_vehicle(with([](VehicleParams& p) { p.mass = 0.0; }), kRho),
               std::invalid_argument);
  EXPECT_THROW(build_vehicle(with([](VehicleParams& p) { p.mass = -3.0; }), kRho),
               std::invalid_argument);
  EXPECT_THROW(build_vehicle(with([](VehicleParams& p) { p.thrusters[2].max_force = 0; }), kRho),
               std::invalid_argument);
  EXPECT_THROW(
      build_vehicle(with([](VehicleParams& p) { p.thrusters[3].direction.setZero(); }), kRho),
      std::invalid_argument);
  // The limiting sphere L = 2a is still a valid hull.
  EXPECT_NO_THROW(build_vehicle(with([](VehicleParams& p) { p.length = 0.25; }), kRho));
}

}  // namespace
}  // namespace snookie::model
