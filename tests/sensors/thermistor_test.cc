#include "sensors/thermistor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace snookie::sensors {
namespace {

// The paper's numbers (§III): n = 0.34, A = 1.03 mW/K, B = 0.74 mW/[K (m/s)^n], C = 9e-5 J/K,
// β = -3090 K, R(20 °C) = 2 kΩ, I = 19 mA. T∞ is not stated; DESIGN.md sets 20 °C.
constexpr double kA = 1.03e-3, kB = 0.74e-3, kN = 0.34, kC = 9e-5, kBeta = -3090;
constexpr double kR0 = 2000, kT0 = 293.15, kI = 0.019;
constexpr double kTinf = 293.15;

// Written out from eqs (1), (3), (4) here, not taken from the library.
double paper_resistance(double T) { return kR0 * std::exp(kBeta * (1 / kT0 - 1 / T)); }
double heat_balance(double T, double v) {  // P_el - P_ϑ [W]
  return kI * kI * paper_resistance(T) - (kA + kB * std::pow(std::abs(v), kN)) * (T - kTinf);
}

// An independent root of the steady-state equation I²R(T) = (A + B|v|ⁿ)(T - T∞): bisection on
// [T∞, T∞ + 500 K] (heating I²R falls and cooling rises with T, so the root is unique).
double bisect_steady(double v) {
  double lo = kTinf, hi = kTinf + 500;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (heat_balance(mid, v) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Thermistor, DefaultsAreThePapersParameters) {
  const Thermistor p;
  EXPECT_EQ(p.A, kA);
  EXPECT_EQ(p.B, kB);
  EXPECT_EQ(p.n, kN);
  EXPECT_EQ(p.C, kC);
  EXPECT_EQ(p.beta, kBeta);
  EXPECT_EQ(p.R0, kR0);
  EXPECT_EQ(p.T0, kT0);
  EXPECT_EQ(p.current, kI);
}

TEST(Thermistor, ResistanceAndVoltage) {
  const Thermistor p;
  // eq (4) at its reference point: R(T0) = R0 exactly (exp(0) = 1).
  EXPECT_EQ(resistance(p, p.T0), p.R0);
  for (double T : {280.0, 293.15, 330.0, 370.0, 400.0}) {
    // Relative 1e-14: the same exp evaluated twice, a few ulps apart at most.
    EXPECT_NEAR(resistance(p, T), paper_resistance(T), 1e-14 * paper_resistance(T)) << T;
    // eq (5) corrected (DESIGN.md): U = R·I, not R/I.
    EXPECT_NEAR(voltage(p, T), paper_resistance(T) * kI, 1e-14 * paper_resistance(T) * kI) << T;
  }
  // β < 0: the resistance (and with it the voltage) falls as the bead heats.
  EXPECT_LT(resistance(p, 350), resistance(p, 300));
}

TEST(Thermistor, SteadyStateBalancesHeatingAndCooling) {
  const Thermistor p;
  for (double v : {0.0, 0.01, 0.05, 0.1, 0.3, 1.0, 2.0}) {
    const double T = steady_temperature(p, v, kTinf);
    const double p_el = kI * kI * paper_resistance(T);
    // The library bisects to |ΔT| ≤ 1e-12·T ≈ 4e-10 K; |∂(P_el - P_ϑ)/∂T| ≈ 3e-3 W/K, so the
    // residual is ≤ 1.2e-12 W. 1e-10 relative to P_el (≈ 0.08 W) leaves a margin for rounding.
    EXPECT_NEAR(heat_balance(T, v), 0, 1e-10 * p_el) << "v = " << v;
    EXPECT_NEAR(thermistor_derivative(p, T, v, kTinf), 0, 1e-10 * p_el / kC) << "v = " << v;
    // The independent bisection finds the same root; both are good to < 1e-9 K.
    EXPECT_NEAR(T, bisect_steady(v), 1e-8) << "v = " << v;
    // A stable operating point: dT/dt falls with T.
    EXPECT_LT(thermistor_jacobian(p, T, v, kTinf), 0) << "v = " << v;
  }
  // Faster water cools the bead: the steady temperature falls with speed.
  EXPECT_GT(steady_temperature(p, 0.05, kTinf), steady_temperature(p, 0.1, kTinf));
}

// §III claims "about 70 °C" at v = 0; the stated parameters give more (DESIGN.md: keep the
// parameters, report what they give).
TEST(Thermistor, StillWaterTemperature) {
  const Thermistor p;
  const double T = steady_temperature(p, 0, kTinf);
  const double celsius = T - 273.15;
  EXPECT_NEAR(T, bisect_steady(0), 1e-8);  // both bisections are good to < 1e-9 K
  EXPECT_GT(celsius, 85);                  // well above the paper's 70 °C
  EXPECT_LT(celsius, 110);                 // and still below boiling-ish: a sane bead
  std::printf("still-water temperature: %.4f °C, U = %.6f V\n", celsius, voltage(p, T));
  RecordProperty("still_water_temperature_c", std::to_string(celsius));
}

TEST(Thermistor, SensitivityMatchesFiniteDifferenceOfSteadyVoltage) {
  const Thermistor p;
  for (double v : {0.02, 0.05, 0.1, 0.3, 1.0}) {
    const double h = 1e-4 * v;
    const double fd =
        (voltage(p, bisect_steady(v + h)) - voltage(p, bisect_steady(v - h))) / (2 * h);
    // Central difference: truncation ~ (h/v)² = 1e-8 relative; the bisection's 1e-12 K noise
    // through dU/dT ≈ 0.1 V/K gives 1e-13 V / 2h ≤ 1e-8 V/(m/s). 1e-6 relative covers both.
    EXPECT_NEAR(steady_sensitivity(p, v, kTinf), fd, 1e-6 * std::abs(fd)) << "v = " << v;
    EXPECT_GT(fd, 0) << "v = " << v;  // faster -> cooler -> higher R -> higher U
  }
}

// 1/e time of T(t) - T_final after a step, with ln-linear interpolation between samples (exact
// for a pure exponential).
double one_over_e_time(double T_start, double T_final, double v, double sample_dt, double t_max) {
  const Thermistor p;
  const double target = -1.0;  // ln of the normalised deviation at t = τ
  double T = T_start, t = 0, prev_log = 0;
  while (t < t_max) {
    T = step_paper(p, T, v, kTinf, sample_dt);
    t += sample_dt;
    const double log_dev = std::log((T - T_final) / (T_start - T_final));
    if (log_dev <= target) {
      return t - sample_dt * (log_dev - target) / (log_dev - prev_log);
    }
    prev_log = log_dev;
  }
  return -1;
}

TEST(Thermistor, TimeConstantMatchesStepResponse) {
  const Thermistor p;
  for (double v : {0.05, 0.1, 0.5, 1.0}) {
    const double dv = 1e-4 * v;  // a tiny step: the linearisation holds to ~1e-4
    const double T0 = bisect_steady(v), T1 = bisect_steady(v + dv);
    const double tau = time_constant(p, T1, v + dv, kTinf);
    const double measured = one_over_e_time(T0, T1, v + dv, 1e-4, 10 * tau);
    // Euler at h = 1e-5 s decays by (1 - h/τ) per sub-step: τ_Euler ≈ τ(1 - h/2τ), 2e-4
    // relative; the amplitude nonlinearity of a 1e-4 step is ~1e-4. Tolerance 1e-3 relative.
    EXPECT_NEAR(measured, tau, 1e-3 * tau) << "v = " << v;
    // Tighter: against the time constant of the Euler recursion itself, -h / ln(1 - h/τ); what
    // remains is the step's nonlinearity (ΔT ≈ 3 mK changes J by ~1e-5) and the ln-linear
    // interpolation: 1e-4 relative.
    const double tau_euler = -kPaperSubstep / std::log1p(-kPaperSubstep / tau);
    EXPECT_NEAR(measured, tau_euler, 1e-4 * tau) << "v = " << v;
    std::printf(
        "v = %.2f m/s: tau = %.4f ms, 1/e time of step response = %.4f ms (Euler recursion: %.4f "
        "ms)\n",
        v, 1e3 * tau, 1e3 * measured, 1e3 * tau_euler);
  }
  // At v = 0 a speed step is not small-signal (vⁿ has infinite slope at 0), so displace the
  // temperature by 1 mK instead and time the relaxation.
  const double Ts = bisect_steady(0);
  const double tau0 = time_constant(p, Ts, 0, kTinf);
  const double measured0 = one_over_e_time(Ts + 1e-3, Ts, 0, 1e-4, 10 * tau0);
  EXPECT_NEAR(measured0, tau0, 1e-3 * tau0);  // same reasoning as above
  EXPECT_NEAR(measured0, -kPaperSubstep / std::log1p(-kPaperSubstep / tau0), 1e-4 * tau0);
  std::printf("v = 0: tau = %.4f ms, 1/e time = %.4f ms\n", 1e3 * tau0, 1e3 * measured0);
}

TEST(Thermistor, PaperIntegratorIsEulerAtTenMicroseconds) {
  const Thermistor p;
  for (double dt : {1e-3, 2e-3, 5e-4}) {
    double T_ref = kTinf + 10;  // far from equilibrium: large derivatives
    const int n = static_cast<int>(std::lround(dt / 1e-5));
    for (int i = 0; i < n; ++i) T_ref += 1e-5 * heat_balance(T_ref, 0.1) / kC;
    // The same arithmetic, up to rounding in the derivative (A + B vⁿ vs our expression).
    EXPECT_NEAR(step_paper(p, kTinf + 10, 0.1, kTinf, dt), T_ref, 1e-10) << dt;
  }
}

struct StepCase {
  double v_before, v_after;
};

// Runs both integrators at dt = 1 ms from the steady state at v_before with the speed switched
// to v_after; returns the largest voltage difference.
double max_fast_paper_difference(const StepCase& c, double duration, double* final_error) {
  const Thermistor p;
  const double dt = 1e-3;
  double T_fast = bisect_steady(c.v_before), T_paper = T_fast;
  double worst = 0;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    T_fast = step_fast(p, T_fast, c.v_after, kTinf, dt);
    T_paper = step_paper(p, T_paper, c.v_after, kTinf, dt);
    worst = std::max(worst, std::abs(voltage(p, T_fast) - voltage(p, T_paper)));
  }
  *final_error = std::abs(voltage(p, T_paper) - voltage(p, bisect_steady(c.v_after)));
  return worst;
}

TEST(Thermistor, FastIntegratorAgreesWithPaperInStepResponses) {
  const std::vector<StepCase> cases = {{0, 0.1},    {0.1, 0},    {0, 1},    {1, 0},
                                       {0.1, 0.11}, {0.11, 0.1}, {1, 1.01}, {0.05, 0.3}};
  double overall = 0;
  for (const StepCase& c : cases) {
    double final_error = 0;
    const double worst = max_fast_paper_difference(c, 1.5, &final_error);
    // The requirement (brief): 0.01 mV = 1e-5 V.
    EXPECT_LT(worst, 1e-5) << c.v_before << " -> " << c.v_after;
    // After 1.5 s ≈ 50 τ the Euler solution sits on the new steady state (Euler's fixed point is
    // the exact root): e^-50 of a ≤ 1 V step, plus bisection noise, is far below 1e-9 V.
    EXPECT_LT(final_error, 1e-9) << c.v_before << " -> " << c.v_after;
    std::printf("step %.2f -> %.2f m/s: max |U_fast - U_paper| = %.3f uV\n", c.v_before, c.v_after,
                1e6 * worst);
    overall = std::max(overall, worst);
  }
  RecordProperty("max_fast_paper_difference_uV", std::to_string(1e6 * overall));
}

// Across a step whose flow goes from v0 to v1, the paper's Euler sub-steps take the conductance
// of eq (1) interpolated linearly between the two ends, each at its sub-step's start.
TEST(Thermistor, PaperIntegratorRampsTheConductanceAcrossTheStep) {
  const Thermistor p;
  const double g0 = kA + kB * std::pow(0.05, kN), g1 = kA + kB * std::pow(0.3, kN);
  for (double dt : {1e-3, 1e-2}) {
    double T_ref = kTinf + 10;
    const int n = static_cast<int>(std::lround(dt / 1e-5));
    for (int i = 0; i < n; ++i) {
      const double g = g0 + (g1 - g0) * i / n;
      T_ref += 1e-5 * (kI * kI * paper_resistance(T_ref) - g * (T_ref - kTinf)) / kC;
    }
    EXPECT_NEAR(step_paper(p, kTinf + 10, 0.05, 0.3, kTinf, dt), T_ref, 1e-10) << dt;
  }
}

// The fast integrator sums the same sub-steps of the linearised ODE in closed form, the ramp
// included. One step from the steady state with the flow changing by up to 0.05 m/s across it:
// measured at most 1.3 µV apart at 1 ms, 124 µV at 10 ms, where each half of the step is a
// fifth of the thermistor's time constant and the linearisation at its start (second order in
// the half's length) shows; 0.2 m/s gives 2 and 203 µV. Tolerances 3x.
TEST(Thermistor, FastIntegratorFollowsARampAsPaper) {
  const Thermistor p;
  for (double dt : {1e-3, 1e-2}) {
    double worst = 0;
    for (double v0 : {0.02, 0.05, 0.1, 0.3, 1.0}) {
      for (double change : {-0.02, 0.02, 0.05}) {
        const double T = bisect_steady(v0), v1 = v0 + change;
        worst = std::max(worst, std::abs(voltage(p, step_fast(p, T, v0, v1, kTinf, dt)) -
                                         voltage(p, step_paper(p, T, v0, v1, kTinf, dt))));
      }
    }
    EXPECT_LT(worst, dt == 1e-3 ? 4e-6 : 4e-4) << dt;
    std::printf("dt %g ms: max one-step |U_fast - U_paper| = %.3g uV\n", 1e3 * dt, 1e6 * worst);
  }
}

// A flow that changes smoothly, v(t) = 0.15 + 0.1 sin(2π·2 t), sampled once a step: with the
// conductance ramped between the samples the voltage converges to second order in the step
// (error ratio 4 when dt halves), against the paper's scheme fed the exact v(t) at every
// 0.01 ms sub-step; with the speed held over each step, as before, to first order (ratio 2).
TEST(Thermistor, RampedFlowConvergesToSecondOrderInTheStep) {
  const Thermistor p;
  auto v = [](double t) { return 0.15 + 0.1 * std::sin(2 * std::numbers::pi * 2 * t); };
  // The reference, sampled every 10 ms over 1 s.
  std::vector<double> ref;
  double T = bisect_steady(v(0));
  ref.push_back(T);
  for (int k = 0; k < 100; ++k) {
    for (int i = 0; i < 1000; ++i) {
      const double t = k * 1e-2 + i * 1e-5;
      T += 1e-5 * heat_balance(T, v(t)) / kC;
    }
    ref.push_back(T);
  }
  auto error = [&](double dt, bool ramp, bool fast) {
    const int per_sample = static_cast<int>(std::lround(1e-2 / dt));
    double T_s = ref[0], worst = 0;
    for (int k = 0; k < 100; ++k) {
      for (int j = 0; j < per_sample; ++j) {
        const double t0 = k * 1e-2 + j * dt;
        const double v1 = ramp ? v(t0 + dt) : v(t0);
        T_s = fast ? step_fast(p, T_s, v(t0), v1, kTinf, dt)
                   : step_paper(p, T_s, v(t0), v1, kTinf, dt);
      }
      worst = std::max(worst, std::abs(voltage(p, T_s) - voltage(p, ref[k + 1])));
    }
    return worst;
  };
  for (bool fast : {false, true}) {
    const double e10 = error(1e-2, true, fast), e5 = error(5e-3, true, fast);
    const double h10 = error(1e-2, false, fast), h5 = error(5e-3, false, fast);
    EXPECT_NEAR(e10 / e5, 4, 0.5) << fast;
    EXPECT_NEAR(h10 / h5, 2, 0.25) << fast;
    EXPECT_LT(e10, 0.1 * h10) << fast;
    std::printf("%s: ramped %.3g / %.3g uV at 10 / 5 ms; held %.3g / %.3g uV\n",
                fast ? "fast" : "paper", 1e6 * e10, 1e6 * e5, 1e6 * h10, 1e6 * h5);
  }
}

TEST(Thermistor, SpeedSignDoesNotMatter) {
  const Thermistor p;
  for (double v : {0.01, 0.1, 1.0}) {
    EXPECT_EQ(steady_temperature(p, -v, kTinf), steady_temperature(p, v, kTinf));
    for (double T : {300.0, 350.0, 370.0}) {
      EXPECT_EQ(thermistor_derivative(p, T, -v, kTinf), thermistor_derivative(p, T, v, kTinf));
      EXPECT_EQ(thermistor_jacobian(p, T, -v, kTinf), thermistor_jacobian(p, T, v, kTinf));
      EXPECT_EQ(step_paper(p, T, -v, kTinf, 1e-3), step_paper(p, T, v, kTinf, 1e-3));
      EXPECT_EQ(step_fast(p, T, -v, kTinf, 1e-3), step_fast(p, T, v, kTinf, 1e-3));
    }
  }
}

}  // namespace
}  // namespace snookie::sensors
