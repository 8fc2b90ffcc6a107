#include "control/allocation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/snookie_thrusters.h"
#include "tests/support/svd.h"

namespace snookie::control {
namespace {

using test::snookie_thruster_matrix;

// Independent minimum-norm least-squares solution.
Eigen::VectorXd svd_solve(const Eigen::MatrixXd& t, const math::Vec6& wrench) {
  return test::min_norm_solve(t, wrench);
}

// Forces are O(1 N) from an O(1) matrix: 1e-12 N is rounding.
constexpr double kTol = 1e-12;

TEST(Allocation, SnookieHasRankFiveWithoutSway) {
  const Eigen::MatrixXd t = snookie_thruster_matrix();
  EXPECT_EQ(test::numerical_rank(t, 1e-10),
            5);  // §II: "direct control over 5 out of 6 degrees of freedom"
}

TEST(Allocation, FeasibleWrenchIsReproducedWithTheMinimumNormForces) {
  const Eigen::MatrixXd t = snookie_thruster_matrix();
  const Eigen::MatrixXd pinv = allocation_matrix(t);
  math::Vec6 wrench;
  wrench << 4.0, 0, 2.0, 0.3, 0.2, -0.25;  // surge, sway, heave [N]; roll, pitch, yaw [N m]
  const Eigen::VectorXd f = pinv * wrench;
  ASSERT_EQ(f.size(), 6);
  ASSERT_LT(f.cwiseAbs().maxCoeff(), 7.0) << "the test wrench must not saturate";
  EXPECT_NEAR((t * f - wrench).norm(), 0, kTol);
  EXPECT_NEAR((f - svd_solve(t, wrench)).norm(), 0, kTol);

  // By hand: the vertical pair gives f5 + f6 = Z, 0.2 (f5 - f6) = K. The forward four give
  // S = Σf, P = (f1 + f2 - f3 - f4) = M/0.13, Y = (f1 - f2 + f3 - f4) = -N/0.13, and the
  // minimum-norm solution has no component along the null vector (1, -1, -1, 1), so the
  // four follow from a 4x4 Hadamard system.
  const double z = 2.0, k = 0.3, s = 4.0, p = 0.2 / 0.13, y = 0.25 / 0.13;
  Eigen::VectorXd by_hand(6);
  by_hand << (s + p + y) / 4, (s + p - y) / 4, (s - p + y) / 4, (s - p - y) / 4, (z + k / 0.2) / 2,
      (z - k / 0.2) / 2;
  EXPECT_NEAR((f - by_hand).norm(), 0, kTol);
  // Any other exact solution f + c·n is longer.
  Eigen::VectorXd null(6);
  null << 1, -1, -1, 1, 0, 0;
  EXPECT_NEAR((t * null).norm(), 0, kTol);
  EXPECT_NEAR(f.dot(null), 0, kTol);
}

TEST(Allocation, MinimumNormForRandomFeasibleWrenches) {
  const Eigen::MatrixXd t = snookie_thruster_matrix();
  const Eigen::MatrixXd pinv = allocation_matrix(t);
  for (int trial = 0; trial < 20; ++trial) {
    // Feasible: the image of some thrust vector, kept small so nothing saturates.
    const Eigen::VectorXd seed =
        Eigen::VectorXd::LinSpaced(6, -1.0, 1.0).array() * std::cos(0.7 * trial + 0.3);
    Eigen::VectorXd any(6);
    for (int i = 0; i < 6; ++i) any(i) = std::sin(1.3 * trial + 2.1 * i) + seed(i);
    const math::Vec6 wrench = t * any;
    const Eigen::VectorXd f = pinv * wrench;
    EXPECT_NEAR((t * f - wrench).norm(), 0, kTol) << trial;
    EXPECT_NEAR((f - svd_solve(t, wrench)).norm(), 0, kTol) << trial;
    EXPECT_LE(f.norm(), any.norm() + kTol) << "minimum norm";
  }
}

TEST(Allocation, SwayRequestIsDroppedInTheLeastSquaresSense) {
  // No thruster pushes sideways: the best the allocation can do is the rest of the wrench.
  const Eigen::MatrixXd t = snookie_thruster_matrix();
  math::Vec6 wrench;
  wrench << 1.0, 3.0, -0.5, 0.1, 0, 0.05;
  const Eigen::VectorXd f = allocation_matrix(t) * wrench;
  math::Vec6 without_sway = wrench;
  without_sway(1) = 0;
  EXPECT_NEAR((t * f - without_sway).norm(), 0, kTol);
  EXPECT_NEAR((f - svd_solve(t, wrench)).norm(), 0, kTol);
}

}  // namespace
}  // namespace snookie::control
