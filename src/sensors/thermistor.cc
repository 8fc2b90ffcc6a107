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

namespace {
// Euler sub-steps `first` to n - 1 of h, the conductance g0 + (i/n) dg at sub-step i: eq (2)
// with eq (1)'s conductance evaluated at the step's ends and interpolated.
double step_paper_from(const Thermistor& p, double T, double g0, double dg, double T_inf, double h,
                       int first, int n) {
  const double i2 = p.current * p.current, h_c = h / p.C, inv_n = 1.0 / n;
  const double r_ref = p.R0 * std::exp(p.beta / p.T0);  // R = r_ref · exp(-β/T)
  for (int i = first; i < n; ++i) {
    const double g = g0 + (i * inv_n) * dg;
    T += h_c * (i2 * r_ref * std::exp(-p.beta / T) - g * (T - T_inf));
  }
  return T;
}
}  // namespace

double step_paper(const Thermistor& p, double T, double speed0, double speed1, double T_inf,
                  double dt) {
  const int n = substeps(dt);
  const double g0 = conductance(p, speed0), dg = conductance(p, speed1) - g0;
  return step_paper_from(p, T, g0, dg, T_inf, dt / n, 0, n);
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

double step_fast(const Thermistor& p, double T, double speed0, double speed1, double T_inf,
                 double dt) {
  const int n = substeps(dt);
  const int pieces = (n % 2 == 0) ? 2 : 1;
  const int per_piece = n / pieces;
  const double h = dt / n;
  const double inv_c = 1.0 / p.C;
  const double g0 = conductance(p, speed0), dg = conductance(p, speed1) - g0;
  const double i2 = p.current * p.current;
  double r = resistance(p, T);
  for (int k = 0; k < pieces; ++k) {
    // The conductance at the piece's first sub-step, and its rise over each further one: the
    // linear ODE's forcing grows by q per sub-step, q = -(Δg/n)(T - T∞)/C.
    const double g = g0 + (static_cast<double>(k * per_piece) / n) * dg;
    const double q = -(dg / n) * (T - T_inf) * inv_c;
    const double inv_t = 1.0 / T;
    const double p_el = i2 * r;                                         // eq (3)
    const double f0 = (p_el - g * (T - T_inf)) * inv_c;                 // eq (2)
    const double jh = (p_el * p.beta * inv_t * inv_t - g) * inv_c * h;  // ∂f/∂T · h
    if (jh <= -1) {  // unstable Euler: the paper's scheme over the rest of the step
      return step_paper_from(p, T, g0, dg, T_inf, h, k * per_piece, n);
    }
    // The N sub-steps y' = a y + h (f0 + i q) with a = 1 + Jh sum to h (f0 S1 + q S2), with
    // S1 = Σ_{j<N} a^j = (a^N - 1)/(Jh) and S2 = Σ_{j<N} (N-1-j) a^j = (S1 - N)/(Jh); their
    // limits N and N(N-1)/2 as Jh -> 0 (S2 by its series where the difference would cancel).
    const double n_p = per_piece;
    const double s1 = std::abs(jh) > 1e-15 ? expm1_small(n_p * log1p_small(jh)) / jh : n_p;
    const double s2 = std::abs(n_p * jh) > 1e-4 ? (s1 - n_p) / jh
                                                : n_p * (n_p - 1) / 2 * (1 + (n_p - 2) / 3 * jh);
    const double t_next = T + h * (f0 * s1 + q * s2);
    // eq (4) at the new temperature from the old one: R' = R exp(β (T' - T) / (T T')).
    if (k + 1 < pieces) r *= 1 + expm1_small(p.beta * (t_next - T) * inv_t / t_next);
    T = t_next;
  }
  return T;
}

}  // namespace snookie::sensors
