// Added mass of a prolate spheroid from Lamb's closed-form inertia coefficients.
#pragma once

#include "math/rotation.h"

namespace snookie::hydro {

// Lamb's coefficients of a prolate spheroid (Lamb, Hydrodynamics, §373) with semi-axis b along
// the body x axis and semi-axis a across it (b >= a > 0). alpha0 and beta0 are the integrals
//   alpha0 = a²b ∫0^∞ dλ / ((b²+λ)^{3/2} (a²+λ)),  beta0 = a²b ∫0^∞ dλ / ((b²+λ)^{1/2} (a²+λ)²),
// evaluated in closed form from the eccentricity e = sqrt(1 - a²/b²).
struct LambCoefficients {
  double eccentricity = 0;  // e [-]
  double alpha0 = 0;        // [-]
  double beta0 = 0;         // [-]
  double k1 = 0;            // surge: m11 = k1 ρV [-]
  double k2 = 0;            // sway and heave: m22 = m33 = k2 ρV [-]
  double k_prime = 0;       // pitch and yaw: m55 = m66 = k' ρV (a² + b²)/5 [-]
};

// Throws std::invalid_argument unless b >= a > 0 (an oblate spheroid needs other formulas).
LambCoefficients lamb_coefficients(double b, double a);

// The 6x6 added-mass matrix about the spheroid's centre, body axes (x along b):
// diag(k1 ρV, k2 ρV, k2 ρV, 0, k' ρV(a²+b²)/5, k' ρV(a²+b²)/5) with V = 4/3 π a² b.
// The paper's m55 (§V-D) omits ρ; it is included here.
math::Mat6 spheroid_added_mass(double b, double a, double density);

}  // namespace snookie::hydro
