// Thrust allocation: the pseudo-inverse that maps a body wrench to the thruster forces; the
// mixer (control/mixer.h) builds on it and handles saturation.
#pragma once

#include "math/rotation.h"

namespace snookie::control {

// Minimum-norm pseudo-inverse of the 6xN thruster matrix (Snookie's is rank 5: no sway).
Eigen::MatrixXd allocation_matrix(const Eigen::Matrix<double, 6, Eigen::Dynamic>& thruster_matrix);

}  // namespace snookie::control
