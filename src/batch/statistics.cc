#include "batch/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace snookie::batch {

Interval wilson_interval(long k, long n, double z) {
  if (n <= 0) return {0, 1};
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double mcnemar_exact(long b, long c) {
  const long n = b + c, k = std::min(b, c);
  if (n == 0) return 1;
  // P(X <= k) = sum_i C(n, i) / 2^n, each term from lgamma: no overflow, no underflow to 0
  // before the sum (the largest term is factored out).
  std::vector<double> logs;
  for (long i = 0; i <= k; ++i) {
    logs.push_back(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                   static_cast<double>(n) * std::log(2.0));
  }
  const double top = *std::max_element(logs.begin(), logs.end());
  double sum = 0;
  for (double l : logs) sum += std::exp(l - top);
  return std::min(1.0, 2 * std::exp(top + std::log(sum)));
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double h = q * static_cast<double>(values.size() - 1);
  const auto i = static_cast<size_t>(std::floor(h));
  if (i + 1 >= values.size()) return values.back();
  return values[i] + (h - static_cast<double>(i)) * (values[i + 1] - values[i]);
}

}  // namespace snookie::batch
