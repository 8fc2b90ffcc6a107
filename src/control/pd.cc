#include "control/pd.h"

#include <algorithm>
#include <cmath>

namespace snookie::control {

double pd(double error, double error_rate, const PdGains& g) {
  const double u = g.kp * error + g.kd * error_rate;
  // min/max rather than std::clamp: no precondition on the order of the bounds.
  return std::max(-g.limit, std::min(g.limit, u));
}

double wrap_angle(double a) {
  // remainder() is exact and lands in [-π, π]; move the closed lower end to the upper one.
  const double w = std::remainder(a, 2 * M_PI);
  return w <= -M_PI ? w + 2 * M_PI : w;
}

double heading_error(double desired, double actual) { return wrap_angle(desired - actual); }

}  // namespace snookie::control
