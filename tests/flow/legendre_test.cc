#include "flow/legendre.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace snookie::flow {
namespace {

TEST(Legendre, MatchesTheClosedFormsAndTheirDerivatives) {
  std::vector<double> p(5), dp(5), d2p(5);
  for (double x : {-1.0, -0.7, 0.0, 0.3, 1.0}) {
    legendre(4, x, p.data(), dp.data(), d2p.data());
    EXPECT_DOUBLE_EQ(p[2], (3 * x * x - 1) / 2);
    EXPECT_NEAR(p[3], (5 * x * x * x - 3 * x) / 2, 1e-15);
    EXPECT_NEAR(p[4], (35 * std::pow(x, 4) - 30 * x * x + 3) / 8, 1e-15);
    EXPECT_NEAR(dp[3], (15 * x * x - 3) / 2, 1e-14);
    EXPECT_NEAR(dp[4], (140 * x * x * x - 60 * x) / 8, 1e-14);
    EXPECT_NEAR(d2p[4], (420 * x * x - 60) / 8, 1e-13);
    EXPECT_DOUBLE_EQ(d2p[2], 3);
  }
}

TEST(Legendre, HighOrdersStayBoundedAndEndAtOne) {
  const int n = 300;
  std::vector<double> p(n + 1), dp(n + 1), d2p(n + 1);
  legendre(n, 1.0, p.data(), dp.data(), d2p.data());
  EXPECT_NEAR(p[n], 1, 1e-12);
  EXPECT_NEAR(dp[n], n * (n + 1) / 2.0, 1e-9 * n * n);  // P_n'(1) = n(n+1)/2
  for (double x = -1; x <= 1; x += 0.01) {
    legendre(n, x, p.data(), dp.data(), d2p.data());
    for (int l = 0; l <= n; ++l) ASSERT_LE(std::abs(p[l]), 1 + 1e-12) << l << " " << x;
  }
}

TEST(GaussLegendre, IsExactToDegreeTwoNMinusOne) {
  for (int n : {1, 2, 5, 40, 301}) {
    const GaussRule g = gauss_legendre(n);
    ASSERT_EQ(g.x.size(), static_cast<size_t>(n));
    for (int k = 0; k <= 2 * n - 1 && k <= 60; ++k) {
      double sum = 0;
      for (int i = 0; i < n; ++i) sum += g.w[i] * std::pow(g.x[i], k);
      const double exact = k % 2 == 1 ? 0.0 : 2.0 / (k + 1);
      EXPECT_NEAR(sum, exact, 1e-14) << "n " << n << " degree " << k;
    }
    for (int i = 1; i < n; ++i) EXPECT_LT(g.x[i - 1], g.x[i]);
  }
}

}  // namespace
}  // namespace snookie::flow
