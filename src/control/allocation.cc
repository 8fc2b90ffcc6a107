#include "control/allocation.h"

namespace snookie::control {

Eigen::MatrixXd allocation_matrix(const Eigen::Matrix<double, 6, Eigen::Dynamic>& thruster_matrix) {
  return Eigen::MatrixXd(thruster_matrix).completeOrthogonalDecomposition().pseudoInverse();
}

Eigen::VectorXd allocate(const Eigen::MatrixXd& pinv, const math::Vec6& wrench,
                         const Eigen::VectorXd& limits) {
  Eigen::VectorXd f = pinv * wrench;
  return f.cwiseMax(-limits).cwiseMin(limits);
}

}  // namespace snookie::control
