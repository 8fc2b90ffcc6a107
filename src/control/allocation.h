// Thrust allocation: from a requested body wrench to the six thruster forces.
#pragma once

#include "math/rotation.h"

namespace snookie::control {

// Minimum-norm pseudo-inverse of the 6xN thruster matrix (Snookie's is rank 5: no sway).
Eigen::MatrixXd allocation_matrix(const Eigen::Matrix<double, 6, Eigen::Dynamic>& thruster_matrix);

// Forces [N] = pinv · wrench, each clipped to ±limit[i] [N]; `forces` is resized to fit.
void allocate(const Eigen::MatrixXd& pinv, const math::Vec6& wrench, const Eigen::VectorXd& limits,
              Eigen::VectorXd& forces);
inline Eigen::VectorXd allocate(const Eigen::MatrixXd& pinv, const math::Vec6& wrench,
                                const Eigen::VectorXd& limits) {
  Eigen::VectorXd forces;
  allocate(pinv, wrench, limits, forces);
  return forces;
}

}  // namespace snookie::control
