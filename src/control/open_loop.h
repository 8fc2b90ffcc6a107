// Open-loop thrust schedule: piecewise-constant thruster commands over time.
#pragma once

#include <vector>

#include "math/rotation.h"

namespace snookie::control {

// One piece of the schedule, in force from `start` until the next piece starts.
struct SchedulePiece {
  double start = 0;  // [s]
  enum class Kind { kThrusters, kWrench } kind = Kind::kThrusters;
  Eigen::VectorXd forces;  // kThrusters: per-thruster force [N], in vehicle-file order
  // kWrench: requested body wrench (surge, sway, heave [N]; roll, pitch, yaw [N m]), mapped to
  // the thrusters by the autopilot's mixer (control::mix: exact when feasible; when not, heave
  // and attitude are kept and surge is scaled).
  math::Vec6 wrench = math::Vec6::Zero();
};

// Pieces sorted by start time; before the first piece all thrusters are off.
struct Schedule {
  std::vector<SchedulePiece> pieces;
};

// The piece in force at time t [s], or nullptr before the first.
const SchedulePiece* piece_at(const Schedule& schedule, double t);

}  // namespace snookie::control
