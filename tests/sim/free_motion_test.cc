// Free motion of the hull: conservation laws of Kirchhoff's equations in an ideal fluid, the Munk
// moment, and an independent RK4 integration of eqs (12)-(16) against the Bullet-integrated run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "sim/step.h"
#include "world/world_file.h"

namespace snookie::sim {
namespace {

using math::Mat3;
using math::Mat6;
using math::Quat;
using math::Vec3;
using math::Vec6;

constexpr double kPi = std::numbers::pi;

model::Model load(const std::string& yaml) {
  return world::load_world_string(yaml, "<test>", SNOOKIE_WORLDS_DIR);
}

std::string str(double x) {
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

Vec6 nu_of(const Data& d) {
  Vec6 nu;
  nu << d.v_B, d.w_B;
  return nu;
}

// Kinetic energy of hull plus fluid, ½ νᵀ μ ν [J].
double energy(const Mat6& mu, const Vec6& nu) { return 0.5 * nu.dot(mu * nu); }

// World-frame impulse of hull plus fluid (Lamb, Hydrodynamics, ch. VI): with the body-frame
// impulses p = μν = (p1, p2) about G, the linear impulse R·p1 and the angular impulse about the
// world origin R·p2 + x_G × R·p1 are constant when no external wrench acts.
struct Impulse {
  Vec3 linear, angular;
};
Impulse impulse(const Mat6& mu, const Data& d) {
  const Vec6 p = mu * nu_of(d);
  const Vec3 p1_W = d.q_WB * Vec3(p.head<3>()), p2_W = d.q_WB * Vec3(p.tail<3>());
  return {p1_W, p2_W + d.p_WB.cross(p1_W)};
}

// ---------------------------------------------------------------------------------------------
// Conservation in an ideal fluid.

// Largest relative changes of energy and impulse over a 10 s ideal-fluid run at step dt.
struct Drift {
  double energy = 0, linear = 0, angular = 0;
};
Drift ideal_fluid_drift(double dt, double* turned = nullptr) {
  // No drag, no thrust; neutral buoyancy with G at the centre of buoyancy: no external wrench.
  // An oblique velocity and a tumbling rate exercise every Coriolis and Munk term.
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml, overrides: {drag: {c_forward: 0, c_side: 0}}}
start:
  position: [1, 2, -3]
  heading_deg: 30
  pitch_deg: -10
  roll_deg: 5
  velocity: [0.3, 0.1, -0.15]
  angular_velocity_deg_s: [20, -10, 15]
simulation: {dt: )" + std::to_string(dt) +
                              R"(, duration: 10}
output: {record_interval: 1}
)");
  const Mat6& mu = m.vehicle.mu;
  Data d = make_data(m);
  const double e0 = energy(mu, nu_of(d));
  const Impulse i0 = impulse(mu, d);
  Drift drift;
  const long steps = std::lround(10.0 / dt);
  while (!d.done && d.step_count < steps) {
    step(m, d);
    const Impulse i = impulse(mu, d);
    drift.energy = std::max(drift.energy, std::abs(energy(mu, nu_of(d)) - e0) / e0);
    drift.linear = std::max(drift.linear, (i.linear - i0.linear).norm() / i0.linear.norm());
    drift.angular = std::max(drift.angular, (i.angular - i0.angular).norm() / i0.angular.norm());
  }
  EXPECT_EQ(d.outcome.result, Result::kOk) << d.outcome.diverged_reason;
  EXPECT_NEAR(d.t, 10.0, 1e-9);
  if (turned) *turned = d.q_WB.angularDistance(m.start.q_WB);
  return drift;
}

TEST(FreeMotion, IdealFluidConservesEnergyAndImpulse) {
  double turned = 0;
  const Drift d1 = ideal_fluid_drift(1e-3, &turned);
  // The hull really tumbles (otherwise conservation of the impulse would be trivial).
  EXPECT_GT(turned, 0.5);
  // Bullet's semi-implicit Euler conserves these only to O(dt): over 10 s at dt = 1 ms the
  // measured relative drifts are energy 1.3e-3, linear impulse 5.4e-4, angular impulse
  // 7.5e-4. Tolerances: about 3x that.
  EXPECT_LT(d1.energy, 4e-3);
  EXPECT_LT(d1.linear, 2e-3);
  EXPECT_LT(d1.angular, 2.5e-3);
  RecordProperty("energy_drift", str(d1.energy));
  RecordProperty("linear_impulse_drift", str(d1.linear));
  RecordProperty("angular_impulse_drift", str(d1.angular));
  // The drift is the integrator's, not the equations': it halves with dt (ratio 2 for first
  // order; 1.6 to 2.4 excludes both a step-independent leak and second order).
  const Drift d2 = ideal_fluid_drift(5e-4);
  for (double ratio : {d1.energy / d2.energy, d1.linear / d2.linear, d1.angular / d2.angular}) {
    EXPECT_GT(ratio, 1.6);
    EXPECT_LT(ratio, 2.4);
  }
  RecordProperty("energy_drift_half_dt", str(d2.energy));
}

// ---------------------------------------------------------------------------------------------
// The Munk moment.

// Moving obliquely with body velocity (u, 0, w) and no rotation, eq (13) leaves only
// M_2 = Σ ε_2kl μ_l· U U_k = (V × p1)_y = w μ11 u - u μ33 w, so μ55 q̇ = -M_2:
//   q̇ = u w (μ33 - μ11) / μ55,
// positive for u, w > 0 since μ33 > μ11: a positive pitch (about +y, left) turns the nose down,
// away from the upward velocity component. The ideal fluid turns the spheroid broadside.
TEST(Munk, MomentTurnsAnObliqueSpheroidBroadside) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml, overrides: {drag: {c_forward: 0, c_side: 0}}}
start: {position: [0, 0, -5], velocity: [0.3, 0, 0.1]}
simulation: {dt: 0.001, duration: 3}
)");
  const Mat6& mu = m.vehicle.mu;
  // μ is diagonal for G at the hull centre (that is what makes the closed form exact).
  EXPECT_NEAR((mu - Mat6(mu.diagonal().asDiagonal())).norm(), 0, 1e-12);
  const double u = 0.3, w = 0.1;
  const double q_dot = u * w * (mu(2, 2) - mu(0, 0)) / mu(4, 4);
  EXPECT_GT(mu(2, 2), mu(0, 0));  // sway/heave added mass ≈ 19 kg against surge ≈ 3 kg
  EXPECT_GT(q_dot, 0);

  Data d = make_data(m);
  step(m, d);
  // ν̇ of the first step, and Bullet's Ω after it (exactly q̇·dt): rounding only.
  EXPECT_NEAR(d.nu_dot(4), q_dot, 1e-12 * std::abs(q_dot));
  EXPECT_NEAR(d.w_B.y(), q_dot * m.sim.dt, 1e-12 * std::abs(q_dot));
  // No other component moves at first: no force, and no roll or yaw moment.
  EXPECT_NEAR(d.nu_dot.head<3>().norm(), 0, 1e-12);
  EXPECT_NEAR(d.nu_dot(3), 0, 1e-12);
  EXPECT_NEAR(d.nu_dot(5), 0, 1e-12);

  // The angle between the nose (body x) and the world velocity grows: from atan(w/u) = 18.4°
  // it increases steadily over the 3 s, past broadside (measured: 114° at 3 s; the swing ends
  // at 5.2 s, see the next test).
  auto nose_angle = [](const Data& s) {
    const Vec3 nose_W = s.q_WB * Vec3::UnitX();
    const Vec3 v_W = s.q_WB * s.v_B;
    return std::acos(std::clamp(nose_W.dot(v_W.normalized()), -1.0, 1.0));
  };
  Data d2 = make_data(m);
  double angle = nose_angle(d2);
  EXPECT_NEAR(angle, std::atan2(w, u), 1e-12);
  const double angle0 = angle;
  while (d2.step_count < 3000) {
    for (int k = 0; k < 100; ++k) step(m, d2);
    const double a = nose_angle(d2);
    EXPECT_GT(a, angle) << "t = " << d2.t;
    angle = a;
  }
  EXPECT_GT(angle - angle0, 0.5);  // more than 28° of turn in 3 s
  RecordProperty("nose_velocity_angle_at_3s_deg", str(math::rad_to_deg(angle)));
  // The motion stays in the x-z plane of the body: no sway, roll or yaw appears.
  EXPECT_NEAR(d2.v_B.y(), 0, 1e-9);
  EXPECT_NEAR(d2.w_B.x(), 0, 1e-9);
  EXPECT_NEAR(d2.w_B.z(), 0, 1e-9);
}

// Beyond the first turn: in the plane of the motion, with the impulse P = |R p1| fixed in the
// world and θ the angle from the nose to it, the body-frame velocities are u = P cos θ/μ11,
// w = P sin θ/μ33, and the energy ½ P² (cos²θ/μ11 + sin²θ/μ33) + ½ μ55 q² is conserved. So
// the nose swings like a pendulum about broadside (θ = 90°, the energy minimum): from θ0 it
// turns until θ = 180° - θ0 (the turning point q = 0), passing broadside at the rate
//   q_90² = P² cos²θ0 (1/μ11 - 1/μ33) / μ55.
TEST(Munk, NoseSwingsAboutBroadsideLikeAPendulum) {
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml, overrides: {drag: {c_forward: 0, c_side: 0}}}
start: {position: [0, 0, -5], velocity: [0.3, 0, 0.1]}
simulation: {dt: 0.001, duration: 30}
)");
  const Mat6& mu = m.vehicle.mu;
  const double u = 0.3, w = 0.1;
  const Vec3 p1(mu(0, 0) * u, 0, mu(2, 2) * w);  // body impulse at the start [N s]
  const double impulse = p1.norm(), theta0 = std::atan2(p1.z(), p1.x());
  const Vec3 p_dir_W = p1.normalized();  // the start is aligned with W: R = 1
  const double q90 =
      impulse * std::cos(theta0) * std::sqrt((1 / mu(0, 0) - 1 / mu(2, 2)) / mu(4, 4));

  Data d = make_data(m);
  auto theta = [&](const Data& s) {  // nose to impulse, in the body x-z plane
    const Vec3 p_B = s.q_WB.conjugate() * p_dir_W;
    return std::atan2(p_B.z(), p_B.x());
  };
  double prev = theta(d), rate_at_90 = NAN;
  EXPECT_NEAR(prev, theta0, 1e-12);
  while (d.step_count < 30000) {
    step(m, d);
    const double th = theta(d);
    if (prev < kPi / 2 && th >= kPi / 2) rate_at_90 = d.w_B.y();
    if (d.w_B.y() <= 0) break;  // the turning point
    prev = th;
  }
  ASSERT_LT(d.step_count, 30000) << "no turning point within 30 s";
  // The O(dt) energy drift (1e-3 over 10 s, see above) shifts the turning point and the rate
  // slightly; measured (turning point at 5.2 s, θ0 = 26.03°): angle 4.4e-4 rad beyond
  // 180° - θ0, rate 1.9e-4 above q_90. Tolerances about 5x.
  EXPECT_NEAR(theta(d), kPi - theta0, 2e-3);
  EXPECT_NEAR(rate_at_90, q90, 1e-3 * q90);
  RecordProperty("turning_point_s", str(d.t));
  RecordProperty("theta0_deg", str(math::rad_to_deg(theta0)));
  RecordProperty("theta_turn_deg", str(math::rad_to_deg(theta(d))));
  RecordProperty("q90", str(rate_at_90));
  RecordProperty("q90_closed_form", str(q90));
}

// ---------------------------------------------------------------------------------------------
// An independent RK4 integration of the paper's equations.

// Fully antisymmetric ε_jkl on indices 0..2.
double levi_civita(int j, int k, int l) { return (j - k) * (k - l) * (l - j) / 2.0; }

// What the right-hand side needs, taken from the Model (μ, thruster matrix and drag areas are
// tested elsewhere) and from the water.
struct Plant {
  Mat6 mu;
  Eigen::LDLT<Mat6> mu_ldlt;
  Eigen::Matrix<double, 6, Eigen::Dynamic> thrusters;
  double rho, g, mass, volume;
  double c_fd, c_sd, area_f, area_s;
  Vec3 r_GB;  // centre of buoyancy (hull centre, where drag acts) relative to G [m]
};

Plant plant_of(const model::Model& m) {
  const model::Vehicle& v = m.vehicle;
  Plant p;
  p.mu = v.mu;
  p.mu_ldlt = p.mu.ldlt();
  p.thrusters = v.thruster_matrix;
  p.rho = m.water.density;
  p.g = m.water.gravity;
  p.mass = v.mass;
  p.volume = v.volume;
  p.c_fd = v.params.c_forward;
  p.c_sd = v.params.c_side;
  p.area_f = v.drag.area_forward;
  p.area_s = v.drag.area_side;
  p.r_GB = v.r_GB;
  return p;
}

// State x = (p_W [3], q_WB as (w, x, y, z) [4], V [3], Ω [3]).
using State = Eigen::Matrix<double, 13, 1>;

Quat quat_of(const State& x) { return Quat(x(3), x(4), x(5), x(6)).normalized(); }

State derivative(const Plant& p, const Eigen::VectorXd& forces, const State& x) {
  const Quat q = quat_of(x);
  const Mat3 R = q.toRotationMatrix();
  const Vec3 V = x.segment<3>(7), W = x.segment<3>(10);
  Vec6 U;
  U << V, W;

  // τ: thrust, then drag eqs (15)-(16) at the hull centre with that point's velocity, then
  // weight at G and buoyancy at the centre of buoyancy.
  Vec6 tau = p.thrusters * forces;
  const Vec3 vc = V + W.cross(p.r_GB);
  const double side = std::sqrt(vc.y() * vc.y() + vc.z() * vc.z());
  const Vec3 f_drag(-0.5 * p.rho * p.c_fd * p.area_f * std::abs(vc.x()) * vc.x(),
                    -0.5 * p.rho * p.c_sd * p.area_s * vc.y() * side,
                    -0.5 * p.rho * p.c_sd * p.area_s * vc.z() * side);
  tau.head<3>() += f_drag;
  tau.tail<3>() += p.r_GB.cross(f_drag);
  const Vec3 up_B = R.transpose() * Vec3::UnitZ();
  const Vec3 f_buoy = p.rho * p.g * p.volume * up_B;
  tau.head<3>() += f_buoy - p.mass * p.g * up_B;
  tau.tail<3>() += p.r_GB.cross(f_buoy);

  // Eqs (12)-(13) in the paper's index form (i = 0..5; j, k, l = 0..2):
  //   F_j = Σ μ_ji U̇_i + Σ ε_jkl μ_li U_i Ω_k
  //   M_j = Σ μ_j+3,i U̇_i + Σ ε_jkl μ_l+3,i U_i Ω_k + Σ ε_jkl μ_li U_i U_k
  // so μ U̇ = τ - c with c the ε sums.
  Vec6 c = Vec6::Zero();
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 6; ++i) {
      for (int k = 0; k < 3; ++k) {
        for (int l = 0; l < 3; ++l) {
          const double e = levi_civita(j, k, l);
          if (e == 0) continue;
          c(j) += e * p.mu(l, i) * U(i) * W(k);
          c(j + 3) += e * p.mu(l + 3, i) * U(i) * W(k) + e * p.mu(l, i) * U(i) * U(k);
        }
      }
    }
  }
  const Vec6 U_dot = p.mu_ldlt.solve(tau - c);

  State dx;
  dx.segment<3>(0) = R * V;  // ṗ = R V
  // q̇ = ½ q ⊗ (0, Ω)
  const Quat qw = q * Quat(0, W.x(), W.y(), W.z());
  dx.segment<4>(3) << 0.5 * qw.w(), 0.5 * qw.x(), 0.5 * qw.y(), 0.5 * qw.z();
  dx.segment<6>(7) = U_dot;
  return dx;
}

State rk4_step(const Plant& p, const Eigen::VectorXd& f, const State& x, double h) {
  const State k1 = derivative(p, f, x);
  const State k2 = derivative(p, f, x + 0.5 * h * k1);
  const State k3 = derivative(p, f, x + 0.5 * h * k2);
  const State k4 = derivative(p, f, x + h * k3);
  State y = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  y.segment<4>(3).normalize();
  return y;
}

// A 10 s manoeuvre with all six thrusters active and changing every 1.25 s. Each piece is given
// as a surge force S, heave force H and roll, pitch and yaw couples (r, p, y) [N], spread over
// the thrusters as
//   upper_left = S/4 + p - y, upper_right = S/4 + p + y, lower_left = S/4 - p - y,
//   lower_right = S/4 - p + y, vertical_left = H/2 + r, vertical_right = H/2 - r,
// so that every thruster works in every piece. Nothing damps rotation in the paper's model and
// the Munk moment makes straight motion unstable (perturbations grow like exp(u·√(Δμ/μ66)·t),
// about exp(t/s) at 0.3 m/s), so the manoeuvre stays slow (≤ 0.35 m/s) and reverses its
// couples; otherwise any O(dt) difference grows without bound. Piece starts lie on the 1 ms
// grid, so both integrators switch at the same times.
struct Piece {
  double t;                               // start [s]
  double surge, heave, roll, pitch, yaw;  // [N]
  Eigen::VectorXd forces() const {
    Eigen::VectorXd f(6);
    f << surge / 4 + pitch - yaw, surge / 4 + pitch + yaw, surge / 4 - pitch - yaw,
        surge / 4 - pitch + yaw, heave / 2 + roll, heave / 2 - roll;
    return f;
  }
};
std::vector<Piece> manoeuvre_pieces() {
  //       t    surge heave roll pitch  yaw
  return {
      {0.00, 1.6, 0.6, 0.4, 0.8, 1.0},      // speed up, rise, roll, nose down, turn left
      {1.25, 1.2, -0.8, -0.6, -1.2, -1.6},  // reverse every couple, sink
      {2.50, 0.8, 1.0, 0.4, -0.6, 1.0},     // climb, nose up, turn left again
      {3.75, -2.4, -0.4, -0.5, 1.0, -1.0},  // brake and counter-turn
      {5.00, 2.0, 1.2, 0.3, 0.6, -0.8},     // forward, rising, turn right
      {6.25, 0.4, -1.2, -0.4, -0.8, 1.2},   // coast, sinking, turn back left
      {7.50, -1.2, 0.4, 0.6, 0.4, -0.6},    // back off, roll
      {8.75, 1.4, -0.6, -0.6, -0.4, 0.4},   // forward again
  };
}
const std::vector<Piece>& manoeuvre() {
  static const std::vector<Piece> pieces = manoeuvre_pieces();
  return pieces;
}

std::string manoeuvre_yaml(double dt, const std::string& cg_offset) {
  std::ostringstream y;
  y.precision(17);
  y << "vehicle: {file: vehicles/snookie.yaml, overrides: {cg_offset: " << cg_offset << "}}\n"
    << "start:\n  position: [0.5, -1, -4]\n  heading_deg: 20\n  pitch_deg: 5\n"
    << "  velocity: [0.15, 0.02, -0.01]\n  angular_velocity_deg_s: [3, -2, 4]\n"
    << "simulation: {dt: " << dt << ", duration: 10}\n"
    << "schedule:\n";
  for (const Piece& p : manoeuvre()) {
    const Eigen::VectorXd f = p.forces();
    y << "  - {t: " << p.t << ", thrusters: [";
    for (int i = 0; i < 6; ++i) y << (i ? ", " : "") << f[i];
    y << "]}\n";
  }
  return y.str();
}

Eigen::VectorXd forces_at(double t) {
  const Piece* in_force = &manoeuvre().front();
  for (const Piece& p : manoeuvre()) {
    if (p.t <= t + 1e-12) in_force = &p;
  }
  return in_force->forces();
}

// The RK4 solution sampled every `sample` seconds over [0, 10], with RK4 steps of h that divide
// both the sample interval and the piece lengths.
std::vector<State> rk4_reference(const model::Model& m, double h, double sample) {
  const Plant p = plant_of(m);
  State x;
  const Quat q0 = m.start.q_WB.normalized();
  x << m.start.p_WB, q0.w(), q0.x(), q0.y(), q0.z(), m.start.v_B, m.start.w_B;
  const long per_sample = std::lround(sample / h);
  const long samples = std::lround(10.0 / sample);
  std::vector<State> out{x};
  for (long s = 0; s < samples; ++s) {
    // Thrust is piecewise constant; pieces start on sample boundaries, so one force per sample.
    const Eigen::VectorXd f = forces_at(static_cast<double>(s) * sample);
    for (long k = 0; k < per_sample; ++k) x = rk4_step(p, f, x, h);
    out.push_back(x);
  }
  return out;
}

struct Errors {
  double position = 0, orientation = 0, velocity = 0, rate = 0;  // [m, rad, m/s, rad/s]
};

// Runs the simulator and compares each of its steps with the reference, whose samples are
// `stride` to a step.
Errors compare_with_bullet(const model::Model& m, const std::vector<State>& ref, long stride) {
  Data d = make_data(m);
  Errors e;
  for (size_t n = static_cast<size_t>(stride); n < ref.size(); n += static_cast<size_t>(stride)) {
    step(m, d);
    EXPECT_EQ(d.outcome.result, Result::kOk) << d.outcome.diverged_reason;
    const State& x = ref[n];
    e.position = std::max(e.position, (d.p_WB - x.segment<3>(0)).norm());
    e.orientation = std::max(e.orientation, d.q_WB.angularDistance(quat_of(x)));
    e.velocity = std::max(e.velocity, (d.v_B - x.segment<3>(7)).norm());
    e.rate = std::max(e.rate, (d.w_B - x.segment<3>(10)).norm());
  }
  return e;
}

// The manoeuvre's reference, at 0.1 ms RK4 steps (its own error, ~h⁴, is far below 1e-9),
// sampled every 0.5 ms.
constexpr double kRk4Step = 1e-4, kSample = 5e-4;

void expect_matches(const std::string& cg_offset, double tol_p, double tol_q, double tol_v,
                    double tol_w) {
  // Every thruster works in every piece, below its 7 N limit (so nothing saturates).
  for (const Piece& p : manoeuvre()) {
    const Eigen::VectorXd f = p.forces();
    EXPECT_GE(f.cwiseAbs().minCoeff(), 0.1 - 1e-12) << "t = " << p.t;
    EXPECT_LE(f.cwiseAbs().maxCoeff(), 7.0) << "t = " << p.t;
  }
  const model::Model m = load(manoeuvre_yaml(0.001, cg_offset));
  const std::vector<State> ref = rk4_reference(m, kRk4Step, kSample);
  // The manoeuvre goes somewhere: more than two body lengths of travel, turns of more than
  // 1 rad away from the start orientation, rates above 0.5 rad/s.
  double turned = 0, rate = 0;
  for (const State& x : ref) {
    turned = std::max(turned, quat_of(x).angularDistance(m.start.q_WB));
    rate = std::max(rate, x.segment<3>(10).norm());
  }
  EXPECT_GT((ref.back().segment<3>(0) - m.start.p_WB).norm(), 1.5);
  EXPECT_GT(turned, 1.0);
  EXPECT_GT(rate, 0.5);

  const Errors e = compare_with_bullet(m, ref, 2);  // every 1 ms step
  EXPECT_LT(e.position, tol_p);
  EXPECT_LT(e.orientation, tol_q);
  EXPECT_LT(e.velocity, tol_v);
  EXPECT_LT(e.rate, tol_w);
  ::testing::Test::RecordProperty("max_position_error_m", str(e.position));
  ::testing::Test::RecordProperty("max_orientation_error_rad", str(e.orientation));
  ::testing::Test::RecordProperty("max_velocity_error_m_s", str(e.velocity));
  ::testing::Test::RecordProperty("max_rate_error_rad_s", str(e.rate));
}

// THE KEY TEST: the Bullet-integrated motion (Kirchhoff accelerations handed to Bullet as force
// and torque) follows the same equations as a plain RK4 integration of (12)-(16).
// Bullet is semi-implicit Euler, first order: its global error is O(dt). Measured over 10 s at
// dt = 1 ms (max over all steps): position 2.9e-4 m, orientation 1.9e-3 rad, velocity
// 2.5e-4 m/s, rate 4.6e-4 rad/s; tolerances are about 3x that. Rk4.BulletErrorIsFirstOrderInDt
// shows that this remainder is discretisation; a modelling error is far larger (dropping the
// Munk term U_i U_k from eq (13) in the reference gives 0.08 m and 2.6 rad).
TEST(Rk4, BulletRunMatchesIndependentIntegration) {
  expect_matches("[0, 0, 0]", 1e-3, 6e-3, 1e-3, 1.5e-3);
}

// The same with the centre of gravity 2 cm below the hull centre: μ gains the off-diagonal
// coupling of the added mass moved to G, drag acts off G, and buoyancy rights the hull.
// Measured: 2.7e-4 m, 4.3e-4 rad, 9.5e-5 m/s, 2.4e-4 rad/s; tolerances about 3x.
TEST(Rk4, BulletRunMatchesIndependentIntegrationWithLowCentreOfGravity) {
  expect_matches("[0, 0, -0.02]", 1e-3, 1.5e-3, 3e-4, 8e-4);
}

// The difference to RK4 is Bullet's discretisation error: halving dt halves it.
TEST(Rk4, BulletErrorIsFirstOrderInDt) {
  const model::Model m1 = load(manoeuvre_yaml(0.001, "[0, 0, 0]"));
  const model::Model m2 = load(manoeuvre_yaml(0.0005, "[0, 0, 0]"));
  const std::vector<State> ref = rk4_reference(m1, kRk4Step, kSample);
  // The reference itself is converged: with 2.5x the RK4 step it moves by less than 1e-8
  // (RK4's error falls like h⁴), far below the errors measured here.
  const std::vector<State> coarse = rk4_reference(m1, 2.5 * kRk4Step, kSample);
  double ref_change = 0;
  for (size_t n = 0; n < ref.size(); ++n) {
    ref_change = std::max(ref_change, (ref[n] - coarse[n]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(ref_change, 1e-8);
  const Errors e1 = compare_with_bullet(m1, ref, 2);
  const Errors e2 = compare_with_bullet(m2, ref, 1);
  // First order: ratio 2 (measured 2.0 for each); 1.7 to 2.3 excludes zeroth and second order.
  for (double ratio : {e1.position / e2.position, e1.orientation / e2.orientation,
                       e1.velocity / e2.velocity, e1.rate / e2.rate}) {
    EXPECT_GT(ratio, 1.7);
    EXPECT_LT(ratio, 2.3);
  }
}

}  // namespace
}  // namespace snookie::sim
