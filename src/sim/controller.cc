#include "control/allocation.h"
#include "control/open_loop.h"
#include "sim/stages.h"

namespace snookie::sim {

void control(const model::Model& m, Data& d) {
  const control::SchedulePiece* piece = control::piece_at(m.schedule, d.t);
  if (piece == nullptr) {
    d.thrust.setZero();
  } else if (piece->kind == control::SchedulePiece::Kind::kThrusters) {
    d.thrust = piece->forces.cwiseMax(-m.thrust_limits).cwiseMin(m.thrust_limits);
  } else {
    control::allocate(m.allocation, piece->wrench, m.thrust_limits, d.thrust);
  }
}

}  // namespace snookie::sim
