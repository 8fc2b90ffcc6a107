// Legendre polynomials with their first two derivatives, and Gauss-Legendre quadrature: the
// special functions of the sphere-wall multipole solution (flow/sphere_wall.h).
#pragma once

#include <vector>

namespace snookie::flow {

// P_l(x), P_l'(x) and P_l''(x) for l = 0..order, x in [-1, 1], into p, dp, d2p (order + 1
// values each), by the three-term recursions (l+1) P_{l+1} = (2l+1) x P_l - l P_{l-1} and
// P'_{l+1} = P'_{l-1} + (2l+1) P_l (and the same for P'' from P').
void legendre(int order, double x, double* p, double* dp, double* d2p);

// The n-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree 2n - 1.
struct GaussRule {
  std::vector<double> x, w;  // nodes, increasing, and weights
};
GaussRule gauss_legendre(int n);

}  // namespace snookie::flow
