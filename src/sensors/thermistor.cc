#include "sensors/thermistor.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace snookie::sensors {

std::optional<ThermistorProblem> check_thermistor(const Thermistor& t) {
  enum class Rule { kPositive, kNonNegative, kFinite };
  const struct {
    const char* field;
    double value;
    Rule rule;
  } constants[] = {{"A", t.A, Rule::kPositive},     {"B", t.B, Rule::kNonNegative},
                   {"n", t.n, Rule::kPositive},     {"C", t.C, Rule::kPositive},
                   {"beta", t.beta, Rule::kFinite}, {"R0", t.R0, Rule::kPositive},
                   {"T0", t.T0, Rule::kPositive},   {"current", t.current, Rule::kPositive}};
  for (const auto& c : constants) {
    if (!std::isfinite(c.value)) {
      return ThermistorProblem{c.field, fmt::format("expected a finite number, got {}", c.value)};
    }
    if (c.rule == Rule::kPositive && !(c.value > 0)) {
      return ThermistorProblem{c.field, fmt::format("expected a positive number, got {}", c.value)};
    }
    if (c.rule == Rule::kNonNegative && !(c.value >= 0)) {
      return ThermistorProblem{c.field, fmt::format("expected a number >= 0, got {}", c.value)};
    }
  }
  return std::nullopt;
}

double resistance(const Thermistor& p, double T) {
  return p.R0 * std::exp(p.beta * (1.0 / p.T0 - 1.0 / T));
}

double voltage(const Thermistor& p, double T) { return resistance(p, T) * p.current; }

namespace {
double conductance(const Thermistor& p, double speed) {
  return p.A + p.B * std::pow(std::abs(speed), p.n);  // eq (1), v = |v_s|
}
}  // namespace

double thermistor_derivative(const Thermistor& p, double T, double speed, double T_inf) {
  const double p_el = p.current * p.current * resistance(p, T);  // eq (3)
  const double p_loss = conductance(p, speed) * (T - T_inf);     // eq (1)
  return (p_el - p_loss) / p.C;                                  // eq (2)
}

double thermistor_jacobian(const Thermistor& p, double T, double speed, double T_inf) {
  (void)T_inf;
  const double dR_dT = resistance(p, T) * p.beta / (T * T);
  return (p.current * p.current * dR_dT - conductance(p, speed)) / p.C;
}

double steady_temperature(const Thermistor& p, double speed, double T_inf) {
  // f(T_inf) = I²R/C > 0; double the bracket until f < 0.
  double lo = T_inf, hi = T_inf + 1;
  while (thermistor_derivative(p, hi, speed, T_inf) > 0 && hi < T_inf + 1e6)
    hi = T_inf + 2 * (hi - T_inf);
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (thermistor_derivative(p, mid, speed, T_inf) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double time_constant(const Thermistor& p, double T, double speed, double T_inf) {
  return -1.0 / thermistor_jacobian(p, T, speed, T_inf);
}

double steady_sensitivity(const Thermistor& p, double speed, double T_inf) {
  const double T = steady_temperature(p, speed, T_inf);
  const double v = std::abs(speed);
  const double df_dv = -p.B * p.n * std::pow(v, p.n - 1) * (T - T_inf) / p.C;
  const double dT_dv = -df_dv / thermistor_jacobian(p, T, speed, T_inf);
  const double dR_dT = resistance(p, T) * p.beta / (T * T);
  return p.current * dR_dT * dT_dv;
}

namespace {
int substeps(double dt) { return std::max(1, static_cast<int>(dt / kPaperSubstep + 0.5)); }
}  // namespace

double step_paper(const Thermistor& p, double T, double speed, double T_inf, double dt) {
  const int n = substeps(dt);
  const double h = dt / n;
  // The loop is eq (2) with eq (1)'s conductance hoisted out: the speed is constant over dt.
  const double g = conductance(p, speed), i2 = p.current * p.current, h_c = h / p.C;
  const double r_ref = p.R0 * std::exp(p.beta / p.T0);  // R = r_ref · exp(-β/T)
  for (int i = 0; i < n; ++i) T += h_c * (i2 * r_ref * std::exp(-p.beta / T) - g * (T - T_inf));
  return T;
}

namespace {

// ln(1 + x) and e^y - 1 for the small arguments of a stable Euler step, as polynomials: exact
// to rounding in the ranges used and cheaper than the library calls in the per-step hot path.
double log1p_small(double x) {
  if (std::abs(x) >= 1e-2) return std::log1p(x);  // |x|^7/7 < 2e-15 below
  return x * (1 - x * (0.5 - x * (1.0 / 3 - x * (0.25 - x * (0.2 - x * (1.0 / 6))))));
}

constexpr auto kInverseFactorials = [] {
  std::array<double, 16> c{};  // c[k] = 1/k!
  c[0] = 1;
  for (int k = 1; k < 16; ++k) c[k] = c[k - 1] / k;
  return c;
}();

double expm1_small(double y) {
  if (std::abs(y) >= 0.1) return std::expm1(y);  // |y|^16/16! < 1e-29 below
  double sum = kInverseFactorials[15];
  for (int k = 14; k >= 1; --k) sum = sum * y + kInverseFactorials[k];  // Horner
  return sum * y;
}

}  // namespace

double step_fast(const Thermistor& p, double T, double speed, double T_inf, double dt) {
  const int n = substeps(dt);
  const int pieces = (n % 2 == 0) ? 2 : 1;
  const int per_piece = n / pieces;
  const double h = dt / n;
  const double inv_c = 1.0 / p.C;
  const double g = conductance(p, speed), i2 = p.current * p.current;
  double r = resistance(p, T);
  for (int k = 0; k < pieces; ++k) {
    const double inv_t = 1.0 / T;
    const double p_el = i2 * r;                                         // eq (3)
    const double f0 = (p_el - g * (T - T_inf)) * inv_c;                 // eq (2)
    const double jh = (p_el * p.beta * inv_t * inv_t - g) * inv_c * h;  // ∂f/∂T · h
    if (jh <= -1)
      return step_paper(p, T, speed, T_inf, (pieces - k) * per_piece * h);  // unstable Euler
    // Σ_{j<N} (1 + Jh)^j · h = ((1 + Jh)^N - 1) / J; its limit N·h as J -> 0.
    const double gain =
        std::abs(jh) > 1e-15 ? expm1_small(per_piece * log1p_small(jh)) / jh * h : per_piece * h;
    const double t_next = T + f0 * gain;
    // eq (4) at the new temperature from the old one: R' = R exp(β (T' - T) / (T T')).
    if (k + 1 < pieces) r *= 1 + expm1_small(p.beta * (t_next - T) * inv_t / t_next);
    T = t_next;
  }
  return T;
}

}  // namespace snookie::sensors
