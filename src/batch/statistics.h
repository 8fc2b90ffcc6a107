// Statistics of a batch's outcomes: rates with intervals that stay honest at small counts and
// at rates near 0 or 1.
#pragma once

#include <vector>

namespace snookie::batch {

struct Interval {
  double low = 0, high = 0;
};

// Wilson's score interval for k successes in n trials at normal quantile z (1.959963984540054:
// 95 %); [0, 1] for n = 0.
Interval wilson_interval(long k, long n, double z = 1.959963984540054);

// McNemar's exact test of paired outcomes: the two-sided p-value of b against c, the discordant
// pairs (one side succeeded, the other failed), under the null of equal odds: b ~ Bin(b + c,
// 1/2), p = min(1, 2 P(X <= min(b, c))); 1 when there are none. Summed through logarithms
// (to a relative 1e-11), so that no count overflows or underflows.
double mcnemar_exact(long b, long c);

// The q-quantile (0 <= q <= 1) of the values, linearly interpolated between order statistics
// (the "type 7" of R and NumPy); NaN for none.
double quantile(std::vector<double> values, double q);

}  // namespace snookie::batch
