// The vectorised bank against the scalar reference kernels of thermistor.h, which the
// thermistor tests hold against the paper's equations.
#include "sensors/thermistor_bank.h"

#include <gtest/gtest.h>

#include <random>

namespace snookie::sensors {
namespace {

constexpr double kTInf = 293.15;  // [K]

std::vector<Thermistor> varied(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.8, 1.2);
  std::vector<Thermistor> ps(static_cast<size_t>(n));
  for (Thermistor& p : ps) {
    p.R0 *= u(rng);
    p.current *= u(rng);
    p.A *= u(rng);
    p.C *= u(rng);
  }
  return ps;
}

// Every bank size from 1 to 19 covers full and partial blocks of eight, and several blocks.
TEST(ThermistorBank, MatchesTheScalarKernelsForEveryBankSize) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(-0.3, 0.3);
  for (int n = 1; n <= 19; ++n) {
    const std::vector<Thermistor> ps = varied(n, rng);
    const ThermistorBank bank = ThermistorBank::from(ps);
    for (bool paper : {false, true}) {
      Eigen::VectorXd T(n), R(n), v(n);
      std::vector<double> T_ref(static_cast<size_t>(n));
      for (int i = 0; i < n; ++i) {
        T[i] = T_ref[static_cast<size_t>(i)] =
            steady_temperature(ps[static_cast<size_t>(i)], 0.0, kTInf);
      }
      Eigen::VectorXd v_before = Eigen::VectorXd::Zero(n);
      for (int step = 0; step < 300; ++step) {  // 0.3 s with the flow changing every step
        for (int i = 0; i < n; ++i) v[i] = step < 150 ? speed(rng) : 0.1 * i;
        // Every third step holds the speed; the others ramp from the previous step's.
        const bool hold = step % 3 == 0;
        const SensorIntegrator integrator =
            paper ? SensorIntegrator::kPaper : SensorIntegrator::kFast;
        if (hold) {
          step_bank(bank, integrator, v, kTInf, 1e-3, T, R);
        } else {
          step_bank(bank, integrator, v_before, v, kTInf, 1e-3, T, R);
        }
        for (int i = 0; i < n; ++i) {
          const auto k = static_cast<size_t>(i);
          const double v0 = hold ? v[i] : v_before[i];
          T_ref[k] = paper ? step_paper(ps[k], T_ref[k], v0, v[i], kTInf, 1e-3)
                           : step_fast(ps[k], T_ref[k], v0, v[i], kTInf, 1e-3);
        }
        v_before = v;
      }
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<size_t>(i);
        // Same Euler sums; only rounding and the polynomials (exact to ~1e-16) differ.
        EXPECT_NEAR(T[i], T_ref[k], 1e-9) << "n=" << n << " sensor " << i << " paper=" << paper;
        // R carried through the step by eq (4)'s ratio rather than recomputed: a few ulp.
        EXPECT_NEAR(R[i], resistance(ps[k], T[i]), 1e-14 * R[i]);
      }
    }
  }
}

// Step lengths other than 1 ms change the number N of Euler sub-steps per piece (1, 3, 2, 3,
// 20, 100, and 25 for an odd count done in one piece) and with it the Euler sum's polynomial,
// which has N terms up to N = 13. At 10 ms N = 500 and |N J h| ≈ 0.2-0.25, within the
// polynomial's range of 0.3.
TEST(ThermistorBank, MatchesTheScalarKernelsForOtherStepLengths) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> speed(-0.3, 0.3);
  const std::vector<Thermistor> ps = varied(8, rng);
  const ThermistorBank bank = ThermistorBank::from(ps);
  for (double dt : {1e-5, 3e-5, 4e-5, 6e-5, 4e-4, 2e-3, 2.5e-4, 1e-2}) {
    Eigen::VectorXd T(8), R(8), v(8);
    std::vector<double> T_ref(8);
    for (int i = 0; i < 8; ++i) T[i] = T_ref[static_cast<size_t>(i)] = 330.0 + i;
    for (int step = 0; step < 100; ++step) {
      for (int i = 0; i < 8; ++i) v[i] = speed(rng);
      step_bank(bank, SensorIntegrator::kFast, v, kTInf, dt, T, R);
      for (int i = 0; i < 8; ++i) {
        const auto k = static_cast<size_t>(i);
        T_ref[k] = step_fast(ps[k], T_ref[k], v[i], kTInf, dt);
      }
    }
    for (int i = 0; i < 8; ++i) {
      const auto k = static_cast<size_t>(i);
      EXPECT_NEAR(T[i], T_ref[k], 1e-9) << "dt=" << dt << " sensor " << i;
      EXPECT_NEAR(R[i], resistance(ps[k], T[i]), 1e-14 * R[i]) << "dt=" << dt;
    }
  }
}

// A bead with a thousandth of the thermal capacity makes J·h leave the polynomials' range; the
// bank must then hand that block to the scalar code and still agree with it.
TEST(ThermistorBank, FallsBackToTheScalarCodeOutsideThePolynomialRange) {
  std::vector<Thermistor> ps(3);
  ps[1].C *= 1e-3;
  const ThermistorBank bank = ThermistorBank::from(ps);
  Eigen::VectorXd T = Eigen::VectorXd::Constant(3, 320.0), R(3),
                  v = Eigen::VectorXd::Constant(3, 0.1);
  step_bank(bank, SensorIntegrator::kFast, v, kTInf, 1e-3, T, R);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(T[i], step_fast(ps[static_cast<size_t>(i)], 320.0, 0.1, kTInf, 1e-3), 1e-9) << i;
  }
}

}  // namespace
}  // namespace snookie::sensors
