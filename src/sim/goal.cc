// A navigation task's goal (model::Goal): reaching it ends the run, as `reached` when the hull
// has touched nothing; a run that ends without reaching it and without contact is a `timeout`.
#include <cmath>

#include "sim/stages.h"

namespace snookie::sim {

void check_goal(const model::Model& m, Data& d) {
  if (!m.goal || d.outcome.goal_time) return;
  const model::Goal& g = *m.goal;
  const bool reached = g.kind == model::Goal::Kind::kPoint ? (d.p_WB - g.point).norm() <= g.radius
                                                           : g.normal.dot(d.p_WB - g.point) >= 0;
  if (reached) {
    d.outcome.goal_time = d.t;
    if (d.outcome.result == Result::kOk) d.outcome.result = Result::kReached;
    d.done = true;
    return;
  }
  const long steps = std::lround(m.sim.duration / m.sim.dt);
  if (d.step_count >= steps && d.outcome.result == Result::kOk) {
    d.outcome.result = Result::kTimeout;
  }
}

}  // namespace snookie::sim
