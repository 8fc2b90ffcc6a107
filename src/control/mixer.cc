#include "control/mixer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "control/allocation.h"

namespace snookie::control {

Mixer make_mixer(const Eigen::Matrix<double, 6, Eigen::Dynamic>& thruster_matrix,
                 const Eigen::VectorXd& max_force) {
  if (max_force.size() != thruster_matrix.cols()) {
    throw std::invalid_argument("mixer: " + std::to_string(thruster_matrix.cols()) +
                                " thrusters but " + std::to_string(max_force.size()) +
                                " force limits");
  }
  for (Eigen::Index i = 0; i < max_force.size(); ++i) {
    if (!(max_force(i) > 0) || !std::isfinite(max_force(i))) {
      throw std::invalid_argument("mixer: force limit of thruster " + std::to_string(i) +
                                  " must be positive and finite, got " +
                                  std::to_string(max_force(i)));
    }
  }
  return Mixer{allocation_matrix(thruster_matrix), max_force};
}

void mix(const Mixer& mixer, const math::Vec6& wrench, Eigen::VectorXd& forces) {
  const Eigen::MatrixXd& pinv = mixer.pinv;
  const Eigen::VectorXd& limit = mixer.max_force;
  const Eigen::Index n = pinv.rows();
  if (forces.size() != n) forces.resize(n);

  // Priority part: everything but surge; `worst` is its largest load relative to the limit.
  double worst = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    forces(i) = pinv.row(i).tail<5>().dot(wrench.tail<5>());
    worst = std::max(worst, std::abs(forces(i)) / limit(i));
  }
  // Attitude alone infeasible: shrink it uniformly until the most loaded thruster just fits.
  if (worst > 1) forces /= worst;

  // Largest surge fraction s in [0, 1] that the room left in every thruster allows.
  const double x = wrench(0);
  double s = 1;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double b = pinv(i, 0) * x;
    if (b > 0) s = std::min(s, (limit(i) - forces(i)) / b);
    if (b < 0) s = std::min(s, (-limit(i) - forces(i)) / b);
  }
  s = std::max(s, 0.0);

  // Add the surge; the clip only removes rounding (at most an ulp past a limit).
  for (Eigen::Index i = 0; i < n; ++i) {
    forces(i) = std::clamp(forces(i) + s * pinv(i, 0) * x, -limit(i), limit(i));
  }
}

double force_to_command(double force, double max_force) {
  return std::clamp(force / max_force, -1.0, 1.0);
}

double command_to_force(double command, double max_force) {
  return std::clamp(command, -1.0, 1.0) * max_force;
}

void forces_to_commands(const Mixer& mixer, const Eigen::VectorXd& forces,
                        Eigen::VectorXd& commands) {
  if (commands.size() != forces.size()) commands.resize(forces.size());
  for (Eigen::Index i = 0; i < forces.size(); ++i) {
    commands(i) = force_to_command(forces(i), mixer.max_force(i));
  }
}

void commands_to_forces(const Mixer& mixer, const Eigen::VectorXd& commands,
                        Eigen::VectorXd& forces) {
  if (forces.size() != commands.size()) forces.resize(commands.size());
  for (Eigen::Index i = 0; i < commands.size(); ++i) {
    forces(i) = command_to_force(commands(i), mixer.max_force(i));
  }
}

}  // namespace snookie::control
