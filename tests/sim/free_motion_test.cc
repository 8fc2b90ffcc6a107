// Free motion of the hull: conservation laws of Kirchhoff's equations in an ideal fluid, the Munk
// moment, terminal speed and coasting against their closed forms, and an independent RK4
// integration of eqs (12)-(16) against the simulator's, with its order of convergence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "control/mixer.h"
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
  const Drift d1 = ideal_fluid_drift(1e-2, &turned);
  // The hull really tumbles (otherwise conservation of the impulse would be trivial).
  EXPECT_GT(turned, 0.5);
  // Fourth-order Runge-Kutta conserves these to O(dt⁴): over 10 s at dt = 10 ms the measured
  // relative drifts are energy 4.4e-11, linear impulse 1.6e-10, angular impulse 4.4e-10 (the
  // first-order step before it left 1.3e-3, 5.4e-4 and 7.5e-4 at 1 ms). Tolerances about 3x.
  EXPECT_LT(d1.energy, 1.5e-10);
  EXPECT_LT(d1.linear, 5e-10);
  EXPECT_LT(d1.angular, 1.5e-9);
  RecordProperty("energy_drift", str(d1.energy));
  RecordProperty("linear_impulse_drift", str(d1.linear));
  RecordProperty("angular_impulse_drift", str(d1.angular));
  // The drift is the integrator's, not the equations': halving dt divides it by 2⁴ = 16
  // (12 to 20 excludes both a step-independent leak and third or fifth order).
  const Drift d2 = ideal_fluid_drift(5e-3);
  for (double ratio : {d1.energy / d2.energy, d1.linear / d2.linear, d1.angular / d2.angular}) {
    EXPECT_GT(ratio, 12);
    EXPECT_LT(ratio, 20);
    RecordProperty("drift_ratio", str(ratio));
  }
  RecordProperty("energy_drift_half_dt", str(d2.energy));
  // At 1 ms what is left is rounding (measured 1.2e-14).
  const Drift d3 = ideal_fluid_drift(1e-3);
  EXPECT_LT(d3.energy, 1e-12);
  RecordProperty("energy_drift_1ms", str(d3.energy));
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
  // ν̇ of the first step: rounding only; Ω after it is q̇·dt to first order in dt (the Munk
  // moment changes as the hull turns: measured relative difference 7.8e-8).
  EXPECT_NEAR(d.nu_dot(4), q_dot, 1e-12 * std::abs(q_dot));
  EXPECT_NEAR(d.w_B.y(), q_dot * m.sim.dt, 1e-6 * std::abs(q_dot * m.sim.dt));
  RecordProperty("first_step_rate_relative", str(std::abs(d.w_B.y() / (q_dot * m.sim.dt) - 1)));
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
  // Measured (turning point at 5.2 s, θ0 = 26.03°): angle 5e-8 rad from 180° - θ0 (the
  // turning point is taken at the first step past it, where the rate is near zero), rate
  // 3.2e-8 relative from q_90 (taken at the step past 90°, where the rate is near its
  // maximum). The first-order step before left 4.4e-4 rad and 1.9e-4. Tolerances about 20x.
  EXPECT_NEAR(theta(d), kPi - theta0, 1e-6);
  EXPECT_NEAR(rate_at_90, q90, 1e-6 * q90);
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

std::string manoeuvre_yaml(double dt, const std::string& cg_offset,
                           const std::string& more_overrides = "") {
  std::ostringstream y;
  y.precision(17);
  y << "vehicle: {file: vehicles/snookie.yaml, overrides: {cg_offset: " << cg_offset
    << more_overrides << "}}\n"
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
Errors compare_with_simulator(const model::Model& m, const std::vector<State>& ref, long stride) {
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

  const Errors e = compare_with_simulator(m, ref, 2);  // every 1 ms step
  EXPECT_LT(e.position, tol_p);
  EXPECT_LT(e.orientation, tol_q);
  EXPECT_LT(e.velocity, tol_v);
  EXPECT_LT(e.rate, tol_w);
  ::testing::Test::RecordProperty("max_position_error_m", str(e.position));
  ::testing::Test::RecordProperty("max_orientation_error_rad", str(e.orientation));
  ::testing::Test::RecordProperty("max_velocity_error_m_s", str(e.velocity));
  ::testing::Test::RecordProperty("max_rate_error_rad_s", str(e.rate));
}

// THE KEY TEST: the simulator's motion (its own fourth-order Runge-Kutta step, stage 6) follows
// the same equations as a plain RK4 integration of (12)-(16) written index by index from the
// paper. Measured over 10 s at dt = 1 ms (max over all steps): position 1.5e-13 m, orientation
// 6.6e-13 rad, velocity 9.7e-14 m/s, rate 4.3e-13 rad/s: the two agree to rounding, and a
// modelling error is far larger (dropping the Munk term U_i U_k from eq (13) in the reference
// gives 0.08 m and 2.6 rad). Tolerances 1e-10, far above rounding in any build.
TEST(Rk4, SimulatorMatchesIndependentIntegration) {
  expect_matches("[0, 0, 0]", 1e-10, 1e-10, 1e-10, 1e-10);
}

// The same with the centre of gravity 2 cm below the hull centre: μ gains the off-diagonal
// coupling of the added mass moved to G, drag acts off G, and buoyancy rights the hull.
// Measured: 3.3e-13 m, 5.9e-12 rad, 5.1e-13 m/s, 2.7e-11 rad/s; tolerances 1e-10 and 1e-9.
TEST(Rk4, SimulatorMatchesIndependentIntegrationWithLowCentreOfGravity) {
  expect_matches("[0, 0, -0.02]", 1e-10, 1e-10, 1e-10, 1e-9);
}

// The difference to the reference is the simulator's discretisation error, fourth order: halving
// dt from 50 ms to 25 ms divides it by 2⁴ = 16. Without drag: eqs (15)-(16) are not smooth where
// the surge speed |u|u or the cross-flow √(v² + w²) pass through zero, and RK4 loses its order
// in the steps across (with drag the ratios measured 5.6 to 19, the errors themselves still
// 1e-7 m at 50 ms and 7e-10 m at 10 ms).
TEST(Rk4, ErrorIsFourthOrderInDt) {
  const std::string no_drag = ", drag: {c_forward: 0, c_side: 0}";
  const model::Model m1 = load(manoeuvre_yaml(0.05, "[0, 0, 0]", no_drag));
  const model::Model m2 = load(manoeuvre_yaml(0.025, "[0, 0, 0]", no_drag));
  const std::vector<State> ref = rk4_reference(m1, kRk4Step, kSample);
  // The reference itself is converged: with 2.5x the RK4 step it moves by 1.4e-13
  // (RK4's error falls like h⁴), far below the errors measured here.
  const std::vector<State> coarse = rk4_reference(m1, 2.5 * kRk4Step, kSample);
  double ref_change = 0;
  for (size_t n = 0; n < ref.size(); ++n) {
    ref_change = std::max(ref_change, (ref[n] - coarse[n]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(ref_change, 1e-11);
  RecordProperty("reference_change", str(ref_change));
  const Errors e1 = compare_with_simulator(m1, ref, 100);
  const Errors e2 = compare_with_simulator(m2, ref, 50);
  RecordProperty("position_error_50ms", str(e1.position));
  RecordProperty("orientation_error_50ms", str(e1.orientation));
  RecordProperty("position_error_25ms", str(e2.position));
  // Fourth order: ratio 16 (measured 15.9 to 16.1); 12 to 20 excludes third and fifth order.
  for (double ratio : {e1.position / e2.position, e1.orientation / e2.orientation,
                       e1.velocity / e2.velocity, e1.rate / e2.rate}) {
    EXPECT_GT(ratio, 12);
    EXPECT_LT(ratio, 20);
    RecordProperty("error_ratio", str(ratio));
  }
}

// The manoeuvre of docs/physics.md (worlds/open_loop_manoeuvre.yaml: surge 20 N, heave 2 N,
// yaw 0.3 N m for 4 s, then surge 10 N, heave -1.5 N, pitch 0.1 N m, yaw -0.2 N m; 10 s from
// 0.2 m/s) at dt = 10 ms ends within 1 mm and 1 mrad of the reference at 0.1 ms, as does every
// step of it. The reference's thruster forces are the mixer's for each piece's wrench.
TEST(Rk4, TenMillisecondStepsFollowTheManoeuvreToAMillimetre) {
  model::Model m = world::load_world(std::string(SNOOKIE_WORLDS_DIR) + "/open_loop_manoeuvre.yaml");
  m.sim.dt = 0.01;
  const Plant p = plant_of(m);
  ASSERT_EQ(m.schedule.pieces.size(), 2u);
  State x;
  const Quat q0 = m.start.q_WB.normalized();
  x << m.start.p_WB, q0.w(), q0.x(), q0.y(), q0.z(), m.start.v_B, m.start.w_B;
  Data d = make_data(m);
  double position = 0, orientation = 0;
  for (long k = 0; k < 1000; ++k) {
    const double t = static_cast<double>(k) * 0.01;
    const control::SchedulePiece& piece = m.schedule.pieces[t < 4 - 1e-9 ? 0 : 1];
    const Eigen::VectorXd f = control::mix(m.mixer, piece.wrench);
    for (int j = 0; j < 100; ++j) x = rk4_step(p, f, x, kRk4Step);
    step(m, d);
    ASSERT_EQ(d.outcome.result, Result::kOk) << d.outcome.diverged_reason;
    position = std::max(position, (d.p_WB - x.segment<3>(0)).norm());
    orientation = std::max(orientation, d.q_WB.angularDistance(quat_of(x)));
  }
  // It goes somewhere: metres of travel and a turn.
  EXPECT_GT((d.p_WB - m.start.p_WB).norm(), 3.0);
  EXPECT_GT(d.q_WB.angularDistance(m.start.q_WB), 0.3);
  // The issue's target is 1 mm and 1 mrad; measured 8.0e-8 m and 9.4e-8 rad (the first-order
  // step before left 1.2 mm and 33 mrad at 1 ms).
  EXPECT_LT(position, 1e-6);
  EXPECT_LT(orientation, 1e-6);
  RecordProperty("max_position_error_m", str(position));
  RecordProperty("max_orientation_error_rad", str(orientation));
  RecordProperty("end_position_error_m", str((d.p_WB - x.segment<3>(0)).norm()));
}

// ---------------------------------------------------------------------------------------------
// Closed forms of straight motion at dt = 10 ms.

// Surge along the axis with G at the hull centre: no sway, heave or turn appears, and
// μ11 u̇ = F - k u|u| with k = ½ ρ c_fd A_f (eq 15). From rest under a constant thrust F the
// speed approaches the terminal speed u_t = √(F/k) as u = u_t tanh(t/τ), τ = μ11/(k u_t), and
// the distance is x = (μ11/k) ln cosh(t/τ). Without thrust from u0 the hull coasts as
// u = u0/(1 + t/τ0), τ0 = μ11/(k u0), covering x = (μ11/k) ln(1 + t/τ0): it slows to u0/10 in
// 9τ0 after (μ11/k) ln 10.
struct Straight {
  model::Model m;
  double k = 0, mu11 = 0;
};
Straight straight(double speed, double surge) {
  Straight s;
  s.m = load(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5], velocity: [)" +
             str(speed) + R"(, 0, 0]}
schedule: [{t: 0, thrusters: [)" +
             str(surge / 4) + ", " + str(surge / 4) + ", " + str(surge / 4) + ", " +
             str(surge / 4) + R"(, 0, 0]}]
simulation: {dt: 0.01, duration: 60}
)");
  s.k = 0.5 * s.m.water.density * s.m.vehicle.params.c_forward * s.m.vehicle.drag.area_forward;
  s.mu11 = s.m.vehicle.mu(0, 0);
  return s;
}

TEST(FreeMotion, ReachesTerminalSpeedAsTheClosedFormAtTenMillisecondSteps) {
  const double force = 4;
  Straight s = straight(0, force);
  // The mixer gives the surge wrench exactly (no saturation): τ_x = F.
  Data d = make_data(s.m);
  const double u_t = std::sqrt(force / s.k), tau = s.mu11 / (s.k * u_t);
  double speed_error = 0, distance_error = 0;
  while (d.step_count < 6000) {
    step(s.m, d);
    speed_error = std::max(speed_error, std::abs(d.v_B.x() - u_t * std::tanh(d.t / tau)));
    distance_error = std::max(distance_error,
                              std::abs(d.p_WB.x() - s.mu11 / s.k * std::log(std::cosh(d.t / tau))));
  }
  EXPECT_GT(60 / tau, 5);  // the run reaches the terminal speed
  EXPECT_NEAR(d.v_B.x(), u_t, 1e-6 * u_t);
  // Measured: 6.1e-14 m/s and 3.7e-13 m over 60 s; tolerances far below the error of a
  // first-order step (about u_t dt/τ ~ 1e-3 m/s at the start) and above rounding.
  EXPECT_LT(speed_error, 1e-11);
  EXPECT_LT(distance_error, 1e-10);
  // Nothing but surge: no sway, heave or turn appears.
  EXPECT_LT(d.v_B.tail<2>().norm() + d.w_B.norm(), 1e-12);
  EXPECT_LT((d.p_WB - Vec3(d.p_WB.x(), 0, -5)).norm(), 1e-12);
  RecordProperty("terminal_speed_m_s", str(u_t));
  RecordProperty("max_speed_error_m_s", str(speed_error));
  RecordProperty("max_distance_error_m", str(distance_error));
}

TEST(FreeMotion, CoastsToAStopAsTheClosedFormAtTenMillisecondSteps) {
  const double u0 = 1.0;
  Straight s = straight(u0, 0);
  Data d = make_data(s.m);
  const double tau0 = s.mu11 / (s.k * u0);
  double speed_error = 0, distance_error = 0, stop_time = NAN, stop_distance = NAN;
  while (d.step_count < 6000) {
    const double before = d.v_B.x(), x_before = d.p_WB.x(), t_before = d.t;
    step(s.m, d);
    speed_error = std::max(speed_error, std::abs(d.v_B.x() - u0 / (1 + d.t / tau0)));
    distance_error =
        std::max(distance_error, std::abs(d.p_WB.x() - s.mu11 / s.k * std::log1p(d.t / tau0)));
    if (before > 0.1 * u0 && d.v_B.x() <= 0.1 * u0) {  // interpolated within the step
      const double f = (before - 0.1 * u0) / (before - d.v_B.x());
      stop_time = t_before + f * (d.t - t_before);
      stop_distance = x_before + f * (d.p_WB.x() - x_before);
    }
  }
  ASSERT_TRUE(std::isfinite(stop_time)) << "never slowed to a tenth within 60 s";
  // Linear interpolation across a 10 ms step of a curve with u'' ~ u0/τ0² adds ~1e-5 relative.
  EXPECT_NEAR(stop_time, 9 * tau0, 1e-4 * 9 * tau0);
  EXPECT_NEAR(stop_distance, s.mu11 / s.k * std::log(10.0), 1e-4 * s.mu11 / s.k * std::log(10.0));
  // Measured: 8.6e-14 m/s and 1.3e-12 m over 60 s.
  EXPECT_LT(speed_error, 1e-11);
  EXPECT_LT(distance_error, 1e-10);
  RecordProperty("stop_time_s", str(stop_time));
  RecordProperty("stop_distance_m", str(stop_distance));
  RecordProperty("max_speed_error_m_s", str(speed_error));
  RecordProperty("max_distance_error_m", str(distance_error));
}

// Laminar skin friction alone (form drag off, `skin_friction: true`): μ11 u̇ = -k u^(3/2) with
// k = 0.664 ρ S √(ν/L), S the capsule's wetted area, has u = u0/(1 + t/τ)², τ = 2μ11/(k √u0),
// and x = (2μ11 √u0/k)(1 - 1/(1 + t/τ)); at dt = 10 ms as the closed form.
TEST(FreeMotion, CoastsUnderSkinFrictionAsTheClosedForm) {
  const double u0 = 0.3;
  const model::Model m = load(R"(
vehicle: {file: vehicles/snookie.yaml, overrides: {drag: {c_forward: 0, c_side: 0, skin_friction: true}}}
start: {position: [0, 0, -5], velocity: [)" +
                              str(u0) + R"(, 0, 0]}
simulation: {dt: 0.01, duration: 60}
)");
  const double a = 0.125, length = 0.74;
  const double wetted = 2 * kPi * a * (length - 2 * a) + 4 * kPi * a * a;  // 0.581 m²
  const double k =
      0.664 * m.water.density * wetted * std::sqrt(m.water.kinematic_viscosity / length);
  EXPECT_NEAR(m.vehicle.drag.skin_friction, k, 1e-12 * k);
  const double mu11 = m.vehicle.mu(0, 0), tau = 2 * mu11 / (k * std::sqrt(u0));
  Data d = make_data(m);
  double speed_error = 0, distance_error = 0;
  while (d.step_count < 6000) {
    step(m, d);
    const double f = 1 + d.t / tau;
    speed_error = std::max(speed_error, std::abs(d.v_B.x() - u0 / (f * f)));
    distance_error =
        std::max(distance_error, std::abs(d.p_WB.x() - 2 * mu11 * std::sqrt(u0) / k * (1 - 1 / f)));
  }
  EXPECT_LT(d.v_B.x(), 0.8 * u0);  // the friction is weak (τ ≈ 290 s) but does slow the hull
  EXPECT_LT(speed_error, 1e-10);
  EXPECT_LT(distance_error, 1e-9);
  RecordProperty("k", str(k));
  RecordProperty("max_speed_error_m_s", str(speed_error));
}

// Cross-flow drag by strip theory damps a turn on the spot that nothing else damps: coasting
// from a yaw rate w0 about G (= the centre), (I_zz + mu66) w' = -K w|w| has
// w = w0 / (1 + K w0 t/(I_zz + mu66)), K = 1/2 rho c_sd (integral of b |xi|^3)
// (tests/hydro/drag_test.cc); at dt = 10 ms as the closed form. Without it the rate stays.
TEST(FreeMotion, StripTheoryDampsASpinAsTheClosedForm) {
  const std::string world = R"(
vehicle: {file: vehicles/snookie.yaml, overrides: {drag: {strip_theory: STRIP}}}
start: {position: [0, 0, -5], angular_velocity_deg_s: [0, 0, 60]}
simulation: {dt: 0.01, duration: 30}
)";
  auto with = [&](const char* strip) {
    std::string y = world;
    y.replace(y.find("STRIP"), 5, strip);
    return load(y);
  };
  const model::Model m = with("true");
  const double a = 0.125, c = 0.74 / 2 - a, w0 = 60 * kPi / 180;
  const double I = c * c * c * kPi * a * a / 4 + c * c * a * a * a +
                   3 * c * kPi * std::pow(a, 4) / 16 + 2 * std::pow(a, 5) / 15;
  const double K = 0.5 * m.water.density * 0.3 * (a * std::pow(c, 4) + 4 * I);
  const double J = m.vehicle.mu(5, 5);  // I_zz + mu66, the virtual inertia in yaw
  Data d = make_data(m);
  double error = 0;
  while (d.step_count < 3000) {
    step(m, d);
    error = std::max(error, std::abs(d.w_B.z() - w0 / (1 + K * w0 * d.t / J)));
  }
  EXPECT_LT(d.w_B.z(), 0.5 * w0);  // halved within 30 s
  EXPECT_LT(error, 1e-9);
  const model::Model paper = with("false");
  Data e = make_data(paper);
  while (e.step_count < 3000) step(paper, e);
  EXPECT_NEAR(e.w_B.z(), w0, 1e-12);  // the paper's model: nothing damps it
}

}  // namespace
}  // namespace snookie::sim
