// An independent least-squares reference for the thrust-allocation tests: Eigen's JacobiSVD,
// not the complete orthogonal decomposition the library's pseudo-inverse uses. In a file of
// its own so that the SVD template is compiled once for the test binary.
#pragma once

#include <Eigen/Dense>

namespace snookie::test {

// The minimum-norm least-squares solution x of t x = b.
Eigen::VectorXd min_norm_solve(const Eigen::MatrixXd& t, const Eigen::VectorXd& b);

// The number of singular values of t above threshold · (the largest one).
Eigen::Index numerical_rank(const Eigen::MatrixXd& t, double threshold);

}  // namespace snookie::test
