#include "sensors/thermistor_bank.h"

#include <algorithm>
#include <cmath>

namespace snookie::sensors {
namespace {

int substeps(double dt) { return std::max(1, static_cast<int>(dt / kPaperSubstep + 0.5)); }

// Sensors are processed in fixed-size blocks on the stack: vectorised, and no heap allocation
// in the per-step path. A partial last block repeats its first sensor and discards the copies.
constexpr int kBlock = 4;
using Block = Eigen::Array<double, kBlock, 1>;

template <typename Vector>
Block load(const Vector& a, Eigen::Index start, Eigen::Index count) {
  if (count == kBlock) return a.template segment<kBlock>(start).array();
  Block b = Block::Constant(a[start]);
  b.head(count) = a.segment(start, count).array();
  return b;
}

// ln(1 + x) and e^y - 1 as polynomials (Eigen's array versions call the scalar library per
// element). Exact to rounding for |x| < 1e-2 and |y| < 0.1, where the caller uses them: the
// Euler sub-step's J·h is about -5e-4 and N·ln(1 + J·h) about -0.03 for Snookie's sensors.
constexpr double kLog1pRange = 1e-2, kExpm1Range = 0.1;

Block log1p_small(const Block& x) {
  return x * (1 - x * (0.5 - x * (1.0 / 3 - x * (0.25 - x * (0.2 - x * (1.0 / 6 - x * (1.0 / 7)))))));
}

Block expm1_small(const Block& y) {
  Block sum = Block::Constant(1.0 / 1307674368000.0);  // 1/15!
  double inv_factorial = 1.0 / 1307674368000.0;
  for (int k = 14; k >= 1; --k) {
    inv_factorial *= (k + 1);  // 1/k!
    sum = sum * y + inv_factorial;
  }
  return sum * y;
}

}  // namespace

ThermistorBank ThermistorBank::from(const std::vector<ThermistorParams>& params) {
  ThermistorBank b;
  const auto n = static_cast<Eigen::Index>(params.size());
  for (Eigen::ArrayXd* a : {&b.A, &b.B, &b.n, &b.inv_C, &b.beta, &b.r_ref, &b.i2, &b.current}) {
    a->resize(n);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const ThermistorParams& p = params[static_cast<size_t>(i)];
    b.A[i] = p.A;
    b.B[i] = p.B;
    b.n[i] = p.n;
    b.inv_C[i] = 1 / p.C;
    b.beta[i] = p.beta;
    b.r_ref[i] = p.R0 * std::exp(p.beta / p.T0);
    b.i2[i] = p.current * p.current;
    b.current[i] = p.current;
  }
  b.params = params;
  return b;
}

void resistances(const ThermistorBank& b, const Eigen::VectorXd& T, Eigen::VectorXd& R) {
  R.resize(T.size());
  R.array() = b.r_ref * (-b.beta / T.array()).exp();  // eq (4)
}

void step_bank(const ThermistorBank& b, bool paper, const Eigen::VectorXd& speed, double T_inf,
               double dt, Eigen::VectorXd& T, Eigen::VectorXd& R) {
  const int n_sub = substeps(dt);
  const double h = dt / n_sub;
  const int pieces = (n_sub % 2 == 0) ? 2 : 1;  // step_fast: two halves of dt
  const int per_piece = n_sub / pieces;
  for (Eigen::Index start = 0; start < T.size(); start += kBlock) {
    const Eigen::Index count = std::min<Eigen::Index>(kBlock, T.size() - start);
    const Block A = load(b.A, start, count), B = load(b.B, start, count);
    const Block n = load(b.n, start, count), inv_C = load(b.inv_C, start, count);
    const Block beta = load(b.beta, start, count), r_ref = load(b.r_ref, start, count);
    const Block i2 = load(b.i2, start, count);
    const Block v = load(speed, start, count).abs();
    Block t = load(T, start, count);
    const Block g = A + B * (n * v.log()).exp();  // eq (1): A + B|v|ⁿ; 0ⁿ = exp(-inf) = 0
    bool fallback = false;
    if (paper) {  // §III: explicit Euler at 0.01 ms
      for (int i = 0; i < n_sub; ++i) {
        t += h * inv_C * (i2 * r_ref * (-beta / t).exp() - g * (t - T_inf));
      }
    } else {  // step_fast: N Euler sub-steps of the linearised ODE summed in closed form
      for (int k = 0; k < pieces && !fallback; ++k) {
        const Block p_el = i2 * r_ref * (-beta / t).exp();              // eqs (3), (4)
        const Block f0 = (p_el - g * (t - T_inf)) * inv_C;               // eq (2)
        const Block jh = (p_el * beta / t.square() - g) * inv_C * h;     // ∂f/∂T · h
        const Block y = per_piece * log1p_small(jh);
        // Outside the polynomials' ranges (an unusual thermistor, or an unstable Euler step
        // with no closed form) the scalar code takes over.
        fallback = (jh.abs() >= kLog1pRange).any() || (y.abs() >= kExpm1Range).any();
        const Block gain = (jh.abs() > 1e-15).select(expm1_small(y) / jh * h, per_piece * h);
        t += f0 * gain;
      }
    }
    for (Eigen::Index i = 0; i < count; ++i) {
      const auto s = static_cast<size_t>(start + i);
      T[start + i] = fallback ? step_fast(b.params[s], T[start + i], speed[start + i], T_inf, dt)
                              : t[i];
    }
  }
  resistances(b, T, R);
}

}  // namespace snookie::sensors
