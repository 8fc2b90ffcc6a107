#include "hydro/added_mass.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace snookie::hydro {
namespace {

// alpha0 and beta0 for small e, where the closed form cancels catastrophically. With
// S = ln((1+e)/(1-e))/(2e) = Σ_{k>=0} e^(2k)/(2k+1) the closed forms become the series
//   alpha0 = 2(1-e²) Σ_{k>=1} e^(2k-2)/(2k+1),  beta0 = Σ_{k>=1} e^(2k-2) [1/(2k-1) - 1/(2k+1)],
// both 2/3 at e = 0 (the sphere). Used for e < 0.05, where 30 terms reach machine precision.
void small_eccentricity(double e, double& alpha0, double& beta0) {
  const double e2 = e * e;
  double s_alpha = 0, s_beta = 0, p = 1;
  for (int k = 1; k < 30; ++k) {
    s_alpha += p / (2 * k + 1);
    s_beta += p * (1.0 / (2 * k - 1) - 1.0 / (2 * k + 1));
    p *= e2;
  }
  alpha0 = 2 * (1 - e2) * s_alpha;
  beta0 = s_beta;
}

}  // namespace

LambCoefficients lamb_coefficients(double b, double a) {
  if (!(a > 0) || !(b >= a) || !std::isfinite(b)) {
    throw std::invalid_argument("lamb_coefficients: need semi-axes b >= a > 0 (prolate spheroid)");
  }
  LambCoefficients c;
  const double e = std::sqrt(1.0 - (a * a) / (b * b));
  c.eccentricity = e;
  if (e < 0.05) {
    small_eccentricity(e, c.alpha0, c.beta0);
  } else {
    const double e2 = e * e, e3 = e2 * e;
    const double log_term = std::log((1 + e) / (1 - e));
    c.alpha0 = 2 * (1 - e2) / e3 * (0.5 * log_term - e);
    c.beta0 = 1 / e2 - (1 - e2) / (2 * e3) * log_term;
  }
  c.k1 = c.alpha0 / (2 - c.alpha0);
  c.k2 = c.beta0 / (2 - c.beta0);
  const double e2 = e * e;
  const double d = c.beta0 - c.alpha0;
  const double denom = (2 - e2) * (2 * e2 - (2 - e2) * d);
  // As e -> 0 both numerator e⁴d and the denominator vanish like e⁴·e²; the sphere has k' = 0.
  c.k_prime = (e < 1e-6) ? 0.0 : e2 * e2 * d / denom;
  return c;
}

math::Mat6 spheroid_added_mass(double b, double a, double density) {
  const LambCoefficients c = lamb_coefficients(b, a);
  const double rho_v = density * 4.0 / 3.0 * std::numbers::pi * a * a * b;  // displaced mass [kg]
  math::Mat6 m = math::Mat6::Zero();
  m(0, 0) = c.k1 * rho_v;
  m(1, 1) = m(2, 2) = c.k2 * rho_v;
  m(3, 3) = 0;  // a body of revolution drags no fluid when rolling about its axis
  m(4, 4) = m(5, 5) = c.k_prime * rho_v * (a * a + b * b) / 5.0;
  return m;
}

}  // namespace snookie::hydro
