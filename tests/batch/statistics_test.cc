// Wilson's interval against the published values of Newcombe (1998), "Two-sided confidence
// intervals for the single proportion", Stat. Med. 17:857, Table I (method 3), and quantiles
// against their definition.
#include "batch/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snookie::batch {
namespace {

TEST(Statistics, WilsonIntervalsAreNewcombesTableOne) {
  struct Case {
    long k, n;
    double low, high;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0000, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const Interval i = wilson_interval(c.k, c.n);
    EXPECT_NEAR(i.low, c.low, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(i.high, c.high, 5e-5) << c.k << "/" << c.n;
  }
  const Interval none = wilson_interval(0, 0);
  EXPECT_EQ(none.low, 0);
  EXPECT_EQ(none.high, 1);
}

// Exact McNemar p-values: by hand for small counts (2 P(X <= min) with X ~ Bin(b + c, 1/2)),
// and for large ones from exact rational sums of binomial coefficients (Python's fractions):
// 2·(1 + 14 + 91 + 364)/2^14 for (3, 11); 2·(1 + 6)/2^6 for (1, 5).
TEST(Statistics, McNemarExactMatchesTheBinomialSums) {
  // Summed through logarithms: to a relative 1e-11 (lgamma of 4 100 carries about 3e-13).
  auto expect = [](long b, long c, double p) {
    EXPECT_NEAR(mcnemar_exact(b, c), p, 1e-11 * p) << b << " " << c;
  };
  expect(1, 5, 14.0 / 64);
  expect(5, 1, 14.0 / 64);
  expect(0, 10, 2.0 / 1024);
  expect(3, 11, 940.0 / 16384);
  expect(4, 4, 1.0);  // 2·163/256 > 1
  expect(0, 0, 1.0);
  expect(400, 600, 2.7284641560660184e-10);
  expect(2000, 2100, 0.12206497999113813);
}

TEST(Statistics, QuantilesInterpolateBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 0.5), 2);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.0), 1);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 1.0), 4);
  EXPECT_DOUBLE_EQ(quantile({10, 20}, 0.1), 11);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

}  // namespace
}  // namespace snookie::batch
