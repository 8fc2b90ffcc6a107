#include "flow/legendre.h"

#include <cmath>
#include <stdexcept>

namespace snookie::flow {

void legendre(int order, double x, double* p, double* dp, double* d2p) {
  p[0] = 1;
  dp[0] = 0;
  d2p[0] = 0;
  if (order == 0) return;
  p[1] = x;
  dp[1] = 1;
  d2p[1] = 0;
  for (int l = 1; l < order; ++l) {
    p[l + 1] = ((2 * l + 1) * x * p[l] - l * p[l - 1]) / (l + 1);
    dp[l + 1] = dp[l - 1] + (2 * l + 1) * p[l];
    d2p[l + 1] = d2p[l - 1] + (2 * l + 1) * dp[l];
  }
}

GaussRule gauss_legendre(int n) {
  if (n < 1) throw std::invalid_argument("gauss_legendre: n must be >= 1");
  GaussRule g;
  g.x.resize(static_cast<size_t>(n));
  g.w.resize(static_cast<size_t>(n));
  for (int i = 0; i < (n + 1) / 2; ++i) {
    // Newton's method on P_n from the asymptotic guess of the i-th largest root.
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int l = 1; l < n; ++l) {
        const double p2 = ((2 * l + 1) * x * p1 - l * p0) / (l + 1);
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double w = 2 / ((1 - x * x) * dp * dp);
    const size_t hi = static_cast<size_t>(n - 1 - i), lo = static_cast<size_t>(i);
    g.x[hi] = x;
    g.x[lo] = -x;
    g.w[hi] = g.w[lo] = w;
  }
  return g;
}

}  // namespace snookie::flow
