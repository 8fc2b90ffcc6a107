// The vectorised bank against the scalar reference kernels of thermistor.h, which the
// thermistor tests hold against the paper's equations.
#include "sensors/thermistor_bank.h"

#include <gtest/gtest.h>

#include <random>

namespace snookie::sensors {
namespace {

constexpr double kTInf = 293.15;  // [K]

std::vector<ThermistorParams> varied(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.8, 1.2);
  std::vector<ThermistorParams> ps(static_cast<size_t>(n));
  for (ThermistorParams& p : ps) {
    p.R0 *= u(rng);
    p.current *= u(rng);
    p.A *= u(rng);
    p.C *= u(rng);
  }
  return ps;
}

// Every bank size from 1 to 11 covers full and partial blocks of four.
TEST(ThermistorBank, MatchesTheScalarKernelsForEveryBankSize) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(-0.3, 0.3);
  for (int n = 1; n <= 11; ++n) {
    const std::vector<ThermistorParams> ps = varied(n, rng);
    const ThermistorBank bank = ThermistorBank::from(ps);
    for (bool paper : {false, true}) {
      Eigen::VectorXd T(n), R(n), v(n);
      std::vector<double> T_ref(static_cast<size_t>(n));
      for (int i = 0; i < n; ++i) {
        T[i] = T_ref[static_cast<size_t>(i)] = steady_temperature(ps[static_cast<size_t>(i)], 0.0, kTInf);
      }
      for (int step = 0; step < 300; ++step) {  // 0.3 s with the flow changing every step
        for (int i = 0; i < n; ++i) v[i] = step < 150 ? speed(rng) : 0.1 * i;
        step_bank(bank, paper, v, kTInf, 1e-3, T, R);
        for (int i = 0; i < n; ++i) {
          const auto k = static_cast<size_t>(i);
          T_ref[k] = paper ? step_paper(ps[k], T_ref[k], v[i], kTInf, 1e-3)
                           : step_fast(ps[k], T_ref[k], v[i], kTInf, 1e-3);
        }
      }
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<size_t>(i);
        // Same algebra; only rounding and the polynomial ln/exp (exact to ~1e-16) differ.
        EXPECT_NEAR(T[i], T_ref[k], 1e-9) << "n=" << n << " sensor " << i << " paper=" << paper;
        EXPECT_NEAR(R[i], resistance(ps[k], T[i]), 1e-9 * R[i]);
      }
    }
  }
}

// A bead with a thousandth of the thermal capacity makes J·h leave the polynomials' range; the
// bank must then hand that block to the scalar code and still agree with it.
TEST(ThermistorBank, FallsBackToTheScalarCodeOutsideThePolynomialRange) {
  std::vector<ThermistorParams> ps(3);
  ps[1].C *= 1e-3;
  const ThermistorBank bank = ThermistorBank::from(ps);
  Eigen::VectorXd T = Eigen::VectorXd::Constant(3, 320.0), R(3), v = Eigen::VectorXd::Constant(3, 0.1);
  step_bank(bank, false, v, kTInf, 1e-3, T, R);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(T[i], step_fast(ps[static_cast<size_t>(i)], 320.0, 0.1, kTInf, 1e-3), 1e-9) << i;
  }
}

}  // namespace
}  // namespace snookie::sensors
