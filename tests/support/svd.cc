#include "tests/support/svd.h"

namespace snookie::test {

Eigen::VectorXd min_norm_solve(const Eigen::MatrixXd& t, const Eigen::VectorXd& b) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(t, Eigen::ComputeThinU | Eigen::ComputeThinV).solve(b);
}

Eigen::Index numerical_rank(const Eigen::MatrixXd& t, double threshold) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(t);
  svd.setThreshold(threshold);
  return svd.rank();
}

}  // namespace snookie::test
