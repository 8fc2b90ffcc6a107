#include "control/allocation.h"

namespace snookie::control {

Eigen::MatrixXd allocation_matrix(const Eigen::Matrix<double, 6, Eigen::Dynamic>& thruster_matrix) {
  return Eigen::MatrixXd(thruster_matrix).completeOrthogonalDecomposition().pseudoInverse();
}

}  // namespace snookie::control
