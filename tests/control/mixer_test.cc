#include "control/mixer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tests/support/snookie_thrusters.h"
#include "tests/support/svd.h"

namespace snookie::control {
namespace {

using Wrench = math::Vec6;  // surge, sway, heave [N]; roll, pitch, yaw [N m]

using test::snookie_thruster_matrix;

const Eigen::VectorXd kSeven = Eigen::VectorXd::Constant(6, 7.0);  // ±7 N each (§II)

// Forces are O(1-10 N) through an O(1) matrix: 1e-12 is rounding.
constexpr double kTol = 1e-12;

Wrench wrench(double x, double z, double k, double m, double n) {
  Wrench w;
  w << x, 0, z, k, m, n;
  return w;
}

// Independent minimum-norm solution (SVD, not the pseudo-inverse the mixer stores).
Eigen::VectorXd svd_solve(const Eigen::MatrixXd& t, const Wrench& w) {
  return test::min_norm_solve(t, w);
}

void expect_within_limits(const Eigen::VectorXd& f, const Eigen::VectorXd& limits) {
  for (Eigen::Index i = 0; i < f.size(); ++i) EXPECT_LE(std::abs(f(i)), limits(i)) << i;
}

// max_i |f_i| / L_i: 1 when some thruster is at its limit.
double max_load(const Eigen::VectorXd& f, const Eigen::VectorXd& limits) {
  return (f.cwiseAbs().array() / limits.array()).maxCoeff();
}

TEST(Mixer, FeasibleWrenchIsReproducedExactly) {
  const auto t = snookie_thruster_matrix();
  const Mixer mixer = make_mixer(t, kSeven);
  const Wrench w = wrench(6.0, -3.0, 0.4, -0.3, 0.2);
  const Eigen::VectorXd f = mix(mixer, w);
  ASSERT_EQ(f.size(), 6);
  ASSERT_LT(max_load(f, kSeven), 1.0) << "the test wrench must be feasible";
  EXPECT_NEAR((t * f - w).norm(), 0, kTol);
  EXPECT_NEAR((f - svd_solve(t, w)).norm(), 0, kTol) << "minimum-norm forces";
  EXPECT_EQ(mix(mixer, Wrench::Zero()), Eigen::VectorXd::Zero(6));
}

TEST(Mixer, TooMuchSurgeKeepsAttitudeAndScalesSurgeToTheLimit) {
  const auto t = snookie_thruster_matrix();
  const Mixer mixer = make_mixer(t, kSeven);
  const double yaw = 0.5;                         // [N m]
  const Wrench w = wrench(40.0, 5.0, 0, 0, yaw);  // 40 N asks 10 N of each forward thruster
  const Eigen::VectorXd f = mix(mixer, w);
  const Wrench got = t * f;
  // Heave, roll, pitch and yaw exactly as asked.
  EXPECT_NEAR(got(2), 5.0, kTol);
  EXPECT_NEAR(got(3), 0.0, kTol);
  EXPECT_NEAR(got(4), 0.0, kTol);
  EXPECT_NEAR(got(5), yaw, kTol);
  // By hand: yaw needs ±N/(4·0.13) on the forward four, surge X/4 each; the right pair carries
  // +N/0.52 and reaches 7 N first, so the largest surge is X = 4·7 - N/0.13.
  EXPECT_NEAR(got(0), 28.0 - yaw / 0.13, kTol);
  EXPECT_NEAR(max_load(f, kSeven), 1.0, kTol) << "at least one thruster at its limit";
  expect_within_limits(f, kSeven);
  EXPECT_NEAR(f(1), 7.0, kTol);  // upper_right
  EXPECT_NEAR(f(3), 7.0, kTol);  // lower_right
  EXPECT_NEAR(f(4), 2.5, kTol);  // the vertical pair is untouched
  // Full reverse (the avoidance stop, §VI) is symmetric.
  const Eigen::VectorXd r = mix(mixer, wrench(-40.0, 0, 0, 0, 0));
  EXPECT_NEAR((r.head<4>() - Eigen::Vector4d::Constant(-7.0)).norm(), 0, kTol);
  EXPECT_NEAR(r.tail<2>().norm(), 0, kTol);
}

TEST(Mixer, SurgeScaleIsTheLargestThatFitsWithUnequalLimits) {
  const auto t = snookie_thruster_matrix();
  Eigen::VectorXd limits(6);
  limits << 7, 6, 5, 7, 2, 3;
  const Mixer mixer = make_mixer(t, limits);
  const Eigen::VectorXd surge_dir = svd_solve(t, wrench(1.0, 0, 0, 0, 0));  // per newton of X
  for (const Wrench& w : {wrench(30.0, 1.0, 0.2, 0.3, -0.4), wrench(-25.0, -1.5, -0.1, 0.5, 0.2),
                          wrench(22.0, 0.5, 0.0, -0.6, 0.6)}) {
    const Eigen::VectorXd f = mix(mixer, w);
    const Wrench got = t * f;
    Wrench rest = got - w;
    const double s = got(0) / w(0);  // surge fraction delivered
    rest(0) = 0;
    EXPECT_NEAR(rest.norm(), 0, kTol) << "attitude kept: " << w.transpose();
    EXPECT_GT(s, 0.0);
    EXPECT_LT(s, 1.0);
    expect_within_limits(f, limits);
    EXPECT_NEAR(max_load(f, limits), 1.0, kTol);
    // Maximal: any more surge pushes some thruster past its limit.
    const Eigen::VectorXd more = f + 1e-6 * w(0) * surge_dir;
    EXPECT_GT(max_load(more, limits), 1.0);
  }
}

TEST(Mixer, InfeasibleAttitudeIsScaledUniformly) {
  const auto t = snookie_thruster_matrix();
  const Mixer mixer = make_mixer(t, kSeven);
  {
    // Heave 20 N needs 10 N per vertical thruster: scale k = 7/10 on the attitude part; the
    // forward thrusters still have room, so the 4 N of surge is delivered in full.
    const Wrench w = wrench(4.0, 20.0, 0, 0, 0.2);
    const Eigen::VectorXd f = mix(mixer, w);
    const Wrench got = t * f;
    const double k = 0.7;
    EXPECT_NEAR(got(2), k * 20.0, kTol);
    EXPECT_NEAR(got(5), k * 0.2, kTol);
    EXPECT_NEAR(got(3), 0.0, kTol);
    EXPECT_NEAR(got(4), 0.0, kTol);
    EXPECT_NEAR(got(0), 4.0, kTol);
    EXPECT_NEAR(max_load(f, kSeven), 1.0, kTol);
    expect_within_limits(f, kSeven);
  }
  {
    // Pitch 4 N m needs ±4/(4·0.13) = ±7.69 N on the forward four: k = 7·0.52/4. The upper pair
    // then sits at +7 N, so no forward surge fits: everything is scaled, surge to zero.
    const Wrench w = wrench(10.0, 2.0, 0.5, 4.0, 0);
    const Eigen::VectorXd f = mix(mixer, w);
    const Wrench got = t * f;
    const double k = 7 * 0.52 / 4.0;
    Wrench expected = k * w;
    expected(0) = 0;
    EXPECT_NEAR((got - expected).norm(), 0, kTol);
    EXPECT_NEAR(f(0), 7.0, kTol);
    EXPECT_NEAR(f(1), 7.0, kTol);
    expect_within_limits(f, kSeven);
  }
}

TEST(Mixer, LimitsHoldForAnyWrench) {
  const auto t = snookie_thruster_matrix();
  const Mixer mixer = make_mixer(t, kSeven);
  Eigen::VectorXd f(6);
  for (int trial = 0; trial < 200; ++trial) {
    Wrench w;
    for (int i = 0; i < 6; ++i) w(i) = 30.0 * std::sin(1.7 * trial + 2.3 * i + 0.1);
    mix(mixer, w, f);
    expect_within_limits(f, kSeven);
    // Attitude is either exact or scaled as a whole (same direction, factor in (0, 1]).
    Wrench att = w, got_att = t * f;
    att(0) = att(1) = got_att(0) = 0;
    const double k = got_att.dot(att) / att.squaredNorm();
    EXPECT_GT(k, 0.0) << trial;
    EXPECT_LE(k, 1.0 + kTol) << trial;
    EXPECT_NEAR((got_att - k * att).norm(), 0, 1e-10) << trial;
  }
}

TEST(Mixer, DoesNotReallocateAPresizedOutput) {
  const Mixer mixer = make_mixer(snookie_thruster_matrix(), kSeven);
  Eigen::VectorXd f(6);
  const double* data = f.data();
  mix(mixer, wrench(40.0, 5.0, 0.1, 0.2, 0.3), f);
  EXPECT_EQ(f.data(), data);
  Eigen::VectorXd g;  // wrong size: resized
  mix(mixer, wrench(1.0, 0, 0, 0, 0), g);
  EXPECT_EQ(g.size(), 6);
}

TEST(Mixer, RejectsMismatchedOrNonPositiveLimits) {
  const auto t = snookie_thruster_matrix();
  EXPECT_THROW(make_mixer(t, Eigen::VectorXd::Constant(5, 7.0)), std::invalid_argument);
  Eigen::VectorXd bad = kSeven;
  bad(4) = 0;
  EXPECT_THROW(make_mixer(t, bad), std::invalid_argument);
  bad(4) = -7;
  EXPECT_THROW(make_mixer(t, bad), std::invalid_argument);
  bad(4) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(make_mixer(t, bad), std::invalid_argument);
}

TEST(Mixer, CommandFormatIsTheFractionOfFullThrust) {
  EXPECT_EQ(force_to_command(3.5, 7.0), 0.5);
  EXPECT_EQ(force_to_command(-7.0, 7.0), -1.0);
  EXPECT_EQ(force_to_command(9.0, 7.0), 1.0);  // clipped
  EXPECT_EQ(command_to_force(-0.25, 7.0), -1.75);
  EXPECT_EQ(command_to_force(1.5, 7.0), 7.0);  // clipped

  Eigen::VectorXd limits(6);
  limits << 7, 7, 7, 7, 5, 3;
  const Mixer mixer = make_mixer(snookie_thruster_matrix(), limits);
  Eigen::VectorXd forces(6), commands, back;
  forces << 7.0, -3.5, 0.0, 1.0, -5.0, 2.25;
  forces_to_commands(mixer, forces, commands);
  Eigen::VectorXd expected(6);
  expected << 1.0, -0.5, 0.0, 1.0 / 7, -1.0, 0.75;
  EXPECT_NEAR((commands - expected).norm(), 0, 1e-15);  // one division each
  commands_to_forces(mixer, commands, back);
  EXPECT_NEAR((back - forces).norm(), 0, 1e-14);  // divide then multiply: ulps of 7 N
  // Mixer output always maps to valid commands.
  forces_to_commands(mixer, mix(mixer, wrench(40.0, 9.0, 1.0, 1.0, 1.0)), commands);
  EXPECT_LE(commands.cwiseAbs().maxCoeff(), 1.0);
}

}  // namespace
}  // namespace snookie::control
