#include <fmt/format.h>

#include <cmath>

#include "sim/stages.h"

namespace snookie::sim {
namespace {

template <typename Derived>
bool finite(const Eigen::DenseBase<Derived>& x) {  // no copy: this runs every step
  return x.allFinite();
}

}  // namespace

void check_divergence(const model::Model& m, Data& d) {
  const model::DivergenceLimits& lim = m.sim.limits;
  std::string why;
  if (!finite(d.p_WB)) {
    why = "position is not finite";
  } else if (!finite(d.q_WB.coeffs())) {
    why = "orientation is not finite";
  } else if (!finite(d.v_B)) {
    why = "velocity is not finite";
  } else if (!finite(d.w_B)) {
    why = "angular velocity is not finite";
  } else if (d.v_B.norm() > lim.max_speed) {
    why = fmt::format("speed {:.3g} m/s exceeds the limit {:.3g} m/s", d.v_B.norm(), lim.max_speed);
  } else if (d.w_B.norm() > lim.max_rate) {
    why = fmt::format("angular rate {:.3g} rad/s exceeds the limit {:.3g} rad/s", d.w_B.norm(),
                      lim.max_rate);
  } else if (d.p_WB.norm() > lim.max_distance) {
    why = fmt::format("distance from the origin {:.3g} m exceeds the limit {:.3g} m", d.p_WB.norm(),
                      lim.max_distance);
  }
  if (why.empty()) return;
  d.outcome.result = Result::kDiverged;
  d.outcome.diverged_reason = fmt::format("diverged at t = {:.6f} s: {}", d.t, why);
  d.done = true;
}

}  // namespace snookie::sim
