#include "hydro/kirchhoff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "hydro/added_mass.h"
#include "hydro/capsule.h"

namespace snookie::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// Fully antisymmetric ε_jkl on indices 0..2.
double levi_civita(int j, int k, int l) { return (j - k) * (k - l) * (l - j) / 2.0; }

// The paper's eqs (12)-(13), written index by index (i = 0..5; j, k, l = 0..2), with
// U = (V, Ω): returns the external wrench (F, M) that produces the acceleration U_dot.
math::Vec6 paper_wrench(const math::Mat6& mu, const math::Vec6& u, const math::Vec6& u_dot) {
  math::Vec6 out = math::Vec6::Zero();
  for (int j = 0; j < 3; ++j) {
    double f = 0, m = 0;
    for (int i = 0; i < 6; ++i) {
      f += mu(j, i) * u_dot(i);
      m += mu(j + 3, i) * u_dot(i);
      for (int k = 0; k < 3; ++k) {
        for (int l = 0; l < 3; ++l) {
          const double e = levi_civita(j, k, l);
          const double omega_k = u(3 + k);
          f += e * mu(l, i) * u(i) * omega_k;
          m += e * mu(l + 3, i) * u(i) * omega_k;
          m += e * mu(l, i) * u(i) * u(k);
        }
      }
    }
    out(j) = f;
    out(j + 3) = m;
  }
  return out;
}

// A random symmetric positive-definite 6x6 matrix with every entry populated, scaled like a
// vehicle's virtual mass (tens of kg, a few kg m²).
math::Mat6 random_spd(std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(-1, 1);
  math::Mat6 a;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) a(r, c) = uni(rng) * (r < 3 ? 5.0 : 1.0);
  return a * a.transpose() + 0.5 * math::Mat6::Identity();
}

math::Vec6 random_nu(std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(-1, 1);
  math::Vec6 nu;
  for (int i = 0; i < 6; ++i) nu(i) = uni(rng);
  return nu;
}

// Tolerance for comparing two evaluations of the same bilinear form: rounding in sums of 6x6
// products of O(100) numbers stays below 1e-12 of the magnitude.
constexpr double kRel = 1e-12;

TEST(Kirchhoff, BiasMatchesThePapersIndexForm) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    const math::Mat6 mu = random_spd(rng);
    const math::Vec6 nu = random_nu(rng);
    const math::Vec6 expected = paper_wrench(mu, nu, math::Vec6::Zero());
    const math::Vec6 got = kirchhoff_bias(mu, nu);
    EXPECT_NEAR((got - expected).norm(), 0, kRel * mu.norm() * nu.squaredNorm()) << trial;
  }
}

TEST(Kirchhoff, BodyAccelerationSolvesEquations12And13) {
  // Put the computed ν̇ back into the index form: it must give back the applied wrench τ.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> uni(-10, 10);
  for (int trial = 0; trial < 20; ++trial) {
    const math::Mat6 mu = random_spd(rng);
    const math::Vec6 nu = random_nu(rng);
    math::Vec6 tau;
    for (int i = 0; i < 6; ++i) tau(i) = uni(rng);
    const math::Vec6 nu_dot = body_acceleration(mu, mu.inverse(), nu, tau);
    const math::Vec6 tau_back = paper_wrench(mu, nu, nu_dot);
    // μ's condition number here is ≲ 1e4; 1e-9 relative leaves room for the inverse.
    EXPECT_NEAR((tau_back - tau).norm(), 0, 1e-9 * (tau.norm() + mu.norm())) << trial;
  }
}

TEST(Kirchhoff, BiasDoesNoWork) {
  // νᵀ C(ν) ν = V·(Ω×p1) + Ω·(Ω×p2) + Ω·(V×p1) = p1·(V×Ω + Ω×V) = 0: the velocity-coupled
  // terms cannot change the kinetic energy ½νᵀμν for any symmetric μ.
  std::mt19937 rng(14);
  for (int trial = 0; trial < 50; ++trial) {
    const math::Mat6 mu = random_spd(rng);
    const math::Vec6 nu = 3 * random_nu(rng);
    const math::Vec6 c = kirchhoff_bias(mu, nu);
    EXPECT_NEAR(nu.dot(c), 0, kRel * nu.norm() * c.norm() + 1e-14) << trial;
    // So with τ = 0 the power νᵀμν̇ vanishes too.
    const math::Vec6 nu_dot = body_acceleration(mu, mu.inverse(), nu, math::Vec6::Zero());
    EXPECT_NEAR(nu.dot(mu * nu_dot), 0, 1e-9 * nu.norm() * c.norm()) << trial;
  }
}

TEST(Kirchhoff, KineticEnergyIsHalfNuMuNu) {
  // A diagonal μ: ½ Σ μ_ii ν_i² by hand.
  math::Mat6 mu = math::Vec6(1, 2, 3, 4, 5, 6).asDiagonal();
  const math::Vec6 nu(1, -1, 2, 0.5, 0, -2);
  EXPECT_DOUBLE_EQ(kinetic_energy(mu, nu), 0.5 * (1 + 2 + 12 + 1 + 0 + 24));
}

// RK4 step of the force-free Kirchhoff equations μν̇ = -C(ν)ν.
math::Vec6 rk4(const math::Mat6& mu, const math::Mat6& mu_inv, const math::Vec6& nu, double dt) {
  auto f = [&](const math::Vec6& x) {
    return body_acceleration(mu, mu_inv, x, math::Vec6::Zero());
  };
  const math::Vec6 k1 = f(nu), k2 = f(nu + 0.5 * dt * k1), k3 = f(nu + 0.5 * dt * k2),
                   k4 = f(nu + dt * k3);
  return nu + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

TEST(Kirchhoff, FreeMotionKeepsKirchhoffsIntegrals) {
  // Without external forces, Kirchhoff's equations dp1/dt = p1×Ω, dp2/dt = p2×Ω + p1×V keep
  // the energy ½νᵀμν, the impulse magnitude |p1|² and p1·p2 (Lamb, Hydrodynamics, §126).
  std::mt19937 rng(126);
  for (int trial = 0; trial < 3; ++trial) {
    const math::Mat6 mu = random_spd(rng);
    const math::Mat6 mu_inv = mu.inverse();
    math::Vec6 nu = random_nu(rng);
    auto invariants = [&](const math::Vec6& x) {
      const math::Vec6 p = mu * x;
      return math::Vec3(kinetic_energy(mu, x), p.head<3>().squaredNorm(),
                        p.head<3>().dot(p.tail<3>()));
    };
    const math::Vec3 start = invariants(nu);
    for (int n = 0; n < 2000; ++n) nu = rk4(mu, mu_inv, nu, 1e-3);
    const math::Vec3 end = invariants(nu);
    // RK4 at 1 ms over 2 s with rates of order 1/s: truncation error ~1e-12 relative; 1e-8.
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(end(i), start(i), 1e-8 * (std::abs(start(i)) + start(1))) << trial << " " << i;
    }
  }
}

// A spheroid-like hull: Snookie's rigid mass plus its Lamb added mass, all diagonal.
math::Mat6 diagonal_hull_mu() {
  const double a = 0.125, length = 0.74, rho = 1000;
  const double m = rho * capsule_volume(a, length);
  math::Mat6 mu = spheroid_added_mass(length / 2, a, rho);
  mu.block<3, 3>(0, 0) += m * math::Mat3::Identity();
  mu.block<3, 3>(3, 3) += capsule_inertia(a, length, m);
  return mu;
}

TEST(MunkMoment, PitchClosedFormAndTurnsBroadside) {
  const math::Mat6 mu = diagonal_hull_mu();
  ASSERT_GT(mu(2, 2), mu(0, 0));  // a slender body: more added mass across than along
  const double speed = 0.5;
  for (double alpha_deg : {-170.0, -120.0, -60.0, -10.0, 1.0, 10.0, 45.0, 80.0, 135.0}) {
    // Angle of attack α: the velocity (u, 0, w) is α above the nose (z up).
    const double alpha = alpha_deg * kPi / 180;
    const double u = speed * std::cos(alpha), w = speed * std::sin(alpha);
    math::Vec6 nu;
    nu << u, 0, w, 0, 0, 0;
    const math::Vec6 nu_dot = body_acceleration(mu, mu.inverse(), nu, math::Vec6::Zero());
    // From C(ν)ν = (Ω×p1, Ω×p2 + V×p1) with Ω = 0, p1 = (μ11 u, 0, μ33 w):
    // V×p1 = (0, u w (μ11 - μ33), 0), so q̇ = u w (μ33 - μ11)/μ55 and nothing else moves.
    const double q_dot = u * w * (mu(2, 2) - mu(0, 0)) / mu(4, 4);
    EXPECT_NEAR(nu_dot(4), q_dot, 1e-12 * std::abs(q_dot) + 1e-15) << alpha_deg;
    for (int i : {0, 1, 2, 3, 5}) EXPECT_NEAR(nu_dot(i), 0, 1e-15) << alpha_deg << " " << i;
    // Meaning: with the world velocity fixed, a body pitch rate q changes α at dα/dt = q
    // (body-frame V̇ = -Ω×V). q̇ has the sign of sin 2α, so α accelerates towards the nearest
    // ±90°: the nose turns away from the velocity, broadside on. The Munk moment destabilises.
    EXPECT_GT(nu_dot(4) * std::sin(2 * alpha), 0) << alpha_deg;
  }
}

TEST(MunkMoment, YawClosedFormAndTurnsBroadside) {
  const math::Mat6 mu = diagonal_hull_mu();
  const double speed = 0.5;
  for (double beta_deg : {-150.0, -30.0, -5.0, 5.0, 30.0, 60.0, 100.0}) {
    // Sideslip β: the velocity (u, v, 0) is β to the left of the nose (y left).
    const double beta = beta_deg * kPi / 180;
    const double u = speed * std::cos(beta), v = speed * std::sin(beta);
    math::Vec6 nu;
    nu << u, v, 0, 0, 0, 0;
    const math::Vec6 nu_dot = body_acceleration(mu, mu.inverse(), nu, math::Vec6::Zero());
    // V×p1 = (u, v, 0)×(μ11 u, μ22 v, 0) = (0, 0, u v (μ22 - μ11)), so ṙ = -u v (μ22 - μ11)/μ66.
    const double r_dot = -u * v * (mu(1, 1) - mu(0, 0)) / mu(5, 5);
    EXPECT_NEAR(nu_dot(5), r_dot, 1e-12 * std::abs(r_dot)) << beta_deg;
    for (int i : {0, 1, 2, 3, 4}) EXPECT_NEAR(nu_dot(i), 0, 1e-15) << beta_deg << " " << i;
    // A yaw rate r (nose to the left) changes β at dβ/dt = -r, so d²β/dt² = -ṙ has the sign
    // of sin 2β: the nose swings away from the velocity, as in pitch.
    EXPECT_GT(-nu_dot(5) * std::sin(2 * beta), 0) << beta_deg;
  }
}

TEST(MunkMoment, SmallAngleOfAttackGrowsInFreeMotion) {
  // Integrate the force-free equations from 5° angle of attack: the angle grows monotonically.
  // Linearised, the hull-to-impulse angle grows like cosh(λt) with λ ≈ 1.3/s for Snookie, so
  // after 2 s it has grown several-fold (and is still short of broadside).
  const math::Mat6 mu = diagonal_hull_mu();
  const math::Mat6 mu_inv = mu.inverse();
  const double alpha0 = 5 * kPi / 180;
  math::Vec6 nu;
  nu << 0.5 * std::cos(alpha0), 0, 0.5 * std::sin(alpha0), 0, 0, 0;
  double last = alpha0;
  for (int n = 0; n < 2000; ++n) {
    nu = rk4(mu, mu_inv, nu, 1e-3);
    const double alpha = std::atan2(nu(2), nu(0));
    const double theta_rate = nu(4);
    ASSERT_GT(theta_rate, 0) << "the nose pitches down, away from the upward velocity";
    ASSERT_GT(alpha, last) << "step " << n;
    last = alpha;
  }
  EXPECT_GT(last, 3 * alpha0);
  EXPECT_LT(last, kPi / 2);
}

}  // namespace
}  // namespace snookie::hydro
