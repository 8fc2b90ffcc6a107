#include "control/open_loop.h"

#include <algorithm>

namespace snookie::control {

const SchedulePiece* piece_at(const Schedule& schedule, double t) {
  const auto& p = schedule.pieces;
  // First piece starting after t; the one before it is in force.
  auto it = std::upper_bound(p.begin(), p.end(), t,
                             [](double time, const SchedulePiece& s) { return time < s.start; });
  return it == p.begin() ? nullptr : &*(it - 1);
}

}  // namespace snookie::control
