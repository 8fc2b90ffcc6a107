#include "hydro/added_mass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace snookie::hydro {
namespace {

// Lamb, Hydrodynamics (6th ed.), §373: inertia coefficients of prolate spheroids, printed to
// three decimals. Two printed entries (k2 at b/a = 2, k' at b/a = 4.99) differ from the closed
// form by 2.2e-3 and 1.9e-3, beyond rounding; the tolerance allows for that, and the quadrature
// test below is the tight check of the integrals.
struct LambRow {
  double b_over_a, k1, k2, k_prime;
};
constexpr LambRow kLambTable[] = {
    {1.00, 0.500, 0.500, 0.000}, {1.50, 0.305, 0.621, 0.094}, {2.00, 0.209, 0.702, 0.240},
    {2.51, 0.156, 0.763, 0.367}, {2.99, 0.122, 0.803, 0.465}, {3.99, 0.082, 0.860, 0.608},
    {4.99, 0.059, 0.895, 0.701}, {6.01, 0.045, 0.918, 0.764}, {6.97, 0.036, 0.933, 0.805},
    {8.01, 0.029, 0.945, 0.840}, {9.02, 0.024, 0.954, 0.865}, {9.97, 0.021, 0.960, 0.883},
};

TEST(LambCoefficients, MatchLambsPublishedTable) {
  for (const LambRow& row : kLambTable) {
    const LambCoefficients c = lamb_coefficients(row.b_over_a, 1.0);
    EXPECT_NEAR(c.k1, row.k1, 3e-3) << "b/a = " << row.b_over_a;
    EXPECT_NEAR(c.k2, row.k2, 3e-3) << "b/a = " << row.b_over_a;
    EXPECT_NEAR(c.k_prime, row.k_prime, 3e-3) << "b/a = " << row.b_over_a;
  }
}

// alpha0 and beta0 by direct quadrature of their defining integrals, substituting
// λ = a² s/(1-s)² ... here simply λ = a² t²/(1-t)² on t in [0,1) with Simpson's rule.
double quad(const std::function<double(double)>& f) {
  const int n = 200000;
  double sum = 0;
  const double h = 1.0 / n;
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(i * h, 1 - 1e-12);
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * f(t);
  }
  return sum * h / 3;
}

TEST(LambCoefficients, IntegralsMatchQuadrature) {
  for (double ratio : {1.2, 2.0, 2.96, 5.0, 12.0}) {
    const double a = 0.125, b = ratio * a;
    auto integrand = [&](double t, bool alpha) {
      const double u = t / (1 - t);
      const double lambda = a * a * u * u;
      const double dl = a * a * 2 * u / ((1 - t) * (1 - t));
      const double f = alpha ? 1 / (std::pow(b * b + lambda, 1.5) * (a * a + lambda))
                             : 1 / (std::sqrt(b * b + lambda) * std::pow(a * a + lambda, 2));
      return a * a * b * f * dl;
    };
    const LambCoefficients c = lamb_coefficients(b, a);
    EXPECT_NEAR(c.alpha0, quad([&](double t) { return integrand(t, true); }), 1e-7) << ratio;
    EXPECT_NEAR(c.beta0, quad([&](double t) { return integrand(t, false); }), 1e-7) << ratio;
  }
}

TEST(LambCoefficients, SphereLimit) {
  for (double ratio : {1.0, 1.0 + 1e-9, 1.0 + 1e-6, 1.001, 1.01}) {
    const LambCoefficients c = lamb_coefficients(ratio, 1.0);
    EXPECT_NEAR(c.alpha0, 2.0 / 3.0, 2 * (ratio - 1) + 1e-12);
    EXPECT_NEAR(c.k1, 0.5, ratio - 1 + 1e-12);
    EXPECT_NEAR(c.k2, 0.5, ratio - 1 + 1e-12);
    EXPECT_GE(c.k_prime, 0);
    EXPECT_LT(c.k_prime, 1e-2 * (ratio - 1) + 1e-15);
  }
}

TEST(LambCoefficients, SeriesAndClosedFormAgreeWhereTheyMeet) {
  // The implementation switches from the series to the closed form at e = 0.05.
  const double e_switch = 0.05;
  const double ratio = 1 / std::sqrt(1 - e_switch * e_switch);
  const LambCoefficients below = lamb_coefficients(ratio * (1 - 1e-13), 1.0);
  const LambCoefficients above = lamb_coefficients(ratio * (1 + 1e-13), 1.0);
  EXPECT_NEAR(below.alpha0, above.alpha0, 1e-10);
  EXPECT_NEAR(below.beta0, above.beta0, 1e-10);
  EXPECT_NEAR(below.k_prime, above.k_prime, 1e-10);
}

TEST(LambCoefficients, RejectsOblateAndNonPositive) {
  EXPECT_THROW(lamb_coefficients(0.5, 1.0), std::invalid_argument);
  EXPECT_THROW(lamb_coefficients(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(lamb_coefficients(NAN, 1.0), std::invalid_argument);
}

TEST(SpheroidAddedMass, IncludesDensityInRotationalTerms) {
  // Snookie: b = L/2 = 0.37 m, a = 0.125 m. Doubling ρ doubles every term, m55 included
  // (the paper's printed m55 omits ρ).
  const math::Mat6 m1 = spheroid_added_mass(0.37, 0.125, 1000);
  const math::Mat6 m2 = spheroid_added_mass(0.37, 0.125, 2000);
  EXPECT_NEAR((m2 - 2 * m1).norm(), 0, 1e-9);
  const LambCoefficients c = lamb_coefficients(0.37, 0.125);
  const double rho_v = 1000 * 4.0 / 3.0 * std::numbers::pi * 0.125 * 0.125 * 0.37;
  EXPECT_DOUBLE_EQ(m1(0, 0), c.k1 * rho_v);
  EXPECT_DOUBLE_EQ(m1(1, 1), c.k2 * rho_v);
  EXPECT_DOUBLE_EQ(m1(3, 3), 0);
  EXPECT_DOUBLE_EQ(m1(4, 4), c.k_prime * rho_v * (0.125 * 0.125 + 0.37 * 0.37) / 5);
  // Design figures: surge ≈ 3 kg, sway/heave ≈ 19 kg.
  EXPECT_NEAR(m1(0, 0), 3.0, 0.1);
  EXPECT_NEAR(m1(1, 1), 19.4, 0.2);
}

}  // namespace
}  // namespace snookie::hydro
