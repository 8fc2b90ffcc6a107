#include "control/allocation.h"

namespace snookie::control {

Eigen::MatrixXd allocation_matrix(const Eigen::Matrix<double, 6, Eigen::Dynamic>& thruster_matrix) {
  return Eigen::MatrixXd(thruster_matrix).completeOrthogonalDecomposition().pseudoInverse();
}

void allocate(const Eigen::MatrixXd& pinv, const math::Vec6& wrench, const Eigen::VectorXd& limits,
              Eigen::VectorXd& forces) {
  forces.resize(pinv.rows());
  forces.noalias() = pinv * wrench;
  forces = forces.cwiseMax(-limits).cwiseMin(limits);
}

}  // namespace snookie::control
