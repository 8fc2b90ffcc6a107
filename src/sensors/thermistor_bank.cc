#include "sensors/thermistor_bank.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace snookie::sensors {
namespace {

int substeps(double dt) { return std::max(1, static_cast<int>(dt / kPaperSubstep + 0.5)); }

// Sensors are processed in fixed-size blocks on the stack: vectorised, and no heap allocation
// in the per-step path. Eight (Snookie's count) keeps four independent SSE2 packets in flight
// through the polynomials below, whose latency otherwise dominates. A partial last block repeats
// its first sensor and discards the copies.
constexpr int kBlock = 8;
using Block = Eigen::Array<double, kBlock, 1>;

template <typename Vector>
Block load(const Vector& a, Eigen::Index start, Eigen::Index count) {
  if (count == kBlock) return a.template segment<kBlock>(start).array();
  Block b = Block::Constant(a[start]);
  b.head(count) = a.segment(start, count).array();
  return b;
}

// The N Euler sub-steps of a linear ODE with J h = x sum to ((1 + x)^N - 1)/x times h, i.e.
// N h · F_N(x) with the binomial polynomial F_N(x) = Σ_{k<N} C(N, k+1)/N · x^k. Its terms are
// bounded by (N x)^k/(k+1)!, so for |N x| < 0.3 the thirteen of k <= 12 give it to rounding
// (the rest sum to < 2e-18). Cheaper and more direct than e^{N ln(1+x)} - 1: no log, no exp,
// no division, no special case at x = 0. For Snookie's sensors x ≈ -5e-4, and N x ≈ -0.025 at
// a 1 ms step, -0.25 at 10 ms.
constexpr double kSumRange = 0.3;  // of |N x|
constexpr int kSumTerms = 13;
using SumCoefficients = std::array<double, kSumTerms>;

SumCoefficients euler_sum_coefficients(int n) {
  SumCoefficients c{};
  c[0] = 1;
  for (int k = 1; k < kSumTerms; ++k) c[k] = c[k - 1] * (n - k) / (k + 1);  // 0 from k = N on
  return c;
}

// P(x) = (F_N(x) - 1)/x = Σ_{k>=1} c_k x^(k-1), as two shorter chains. Both sums of the
// linear ODE's sub-steps follow: S1 = Σ_{j<N} (1+x)^j = N (1 + x P) and, for a forcing that
// grows by one unit per sub-step, S2 = Σ_{j<N} (N-1-j) (1+x)^j = (S1 - N)/x = N P.
Block euler_tail(const SumCoefficients& c, const Block& x) {
  const Block x2 = x.square();
  const Block low = c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * (c[5] + x * c[6]))));
  const Block high = c[7] + x * (c[8] + x * (c[9] + x * (c[10] + x * (c[11] + x * c[12]))));
  return low + (x2 * x2 * x2) * high;  // low + x⁶ high
}

// e^z for the small exponent of eq (4)'s ratio R(T')/R(T) = exp(β (T' - T)/(T T')) over half a
// physics step: exact to rounding for |z| < 1e-2 (z⁸/8! < 3e-21). z is orders of magnitude
// smaller in cruise; beyond the range (a violent flow change) R is evaluated afresh.
constexpr double kExpRange = 1e-2;

Block exp_small(const Block& z) {  // Σ_{k<=7} z^k / k!
  return 1 +
         z * (1 + z * (1.0 / 2 +
                       z * (1.0 / 6 + z * (1.0 / 24 +
                                           z * (1.0 / 120 + z * (1.0 / 720 + z * (1.0 / 5040)))))));
}

}  // namespace

ThermistorBank ThermistorBank::from(const std::vector<Thermistor>& params) {
  ThermistorBank b;
  const auto n = static_cast<Eigen::Index>(params.size());
  for (Eigen::ArrayXd* a : {&b.A, &b.B, &b.n, &b.inv_C, &b.beta, &b.r_ref, &b.i2, &b.current}) {
    a->resize(n);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const Thermistor& p = params[static_cast<size_t>(i)];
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

void steady_state(const ThermistorBank& b, const Eigen::VectorXd& speed, double T_inf,
                  Eigen::VectorXd& T, Eigen::VectorXd& R) {
  T.resize(speed.size());
  R.resize(speed.size());
  for (Eigen::Index i = 0; i < speed.size(); ++i) {
    const Thermistor& p = b.params[static_cast<size_t>(i)];
    T[i] = steady_temperature(p, std::abs(speed[i]), T_inf);
    R[i] = resistance(p, T[i]);
  }
}

void resistances(const ThermistorBank& b, const Eigen::VectorXd& T, Eigen::VectorXd& R) {
  R.resize(T.size());
  R.array() = b.r_ref * (-b.beta / T.array()).exp();  // eq (4)
}

void step_bank(const ThermistorBank& b, SensorIntegrator integrator, const Eigen::VectorXd& speed0,
               const Eigen::VectorXd& speed1, double T_inf, double dt, Eigen::VectorXd& T,
               Eigen::VectorXd& R) {
  const bool constant = &speed0 == &speed1;
  const int n_sub = substeps(dt);
  const double h = dt / n_sub;
  const int pieces = (n_sub % 2 == 0) ? 2 : 1;  // step_fast: two halves of dt
  const int per_piece = n_sub / pieces;
  const SumCoefficients sum_coefficients = euler_sum_coefficients(per_piece);
  R.resize(T.size());
  for (Eigen::Index start = 0; start < T.size(); start += kBlock) {
    const Eigen::Index count = std::min<Eigen::Index>(kBlock, T.size() - start);
    const Block A = load(b.A, start, count), B = load(b.B, start, count);
    const Block n = load(b.n, start, count), inv_C = load(b.inv_C, start, count);
    const Block beta = load(b.beta, start, count), r_ref = load(b.r_ref, start, count);
    const Block i2 = load(b.i2, start, count);
    // eq (1): A + B|v|ⁿ (0ⁿ = exp(-inf) = 0) at the step's ends, interpolated across it.
    const Block g0 = A + B * (n * load(speed0, start, count).abs().log()).exp();
    const Block dg = constant
                         ? Block::Zero().eval()
                         : (A + B * (n * load(speed1, start, count).abs().log()).exp() - g0).eval();
    Block t = load(T, start, count);
    Block r;  // R(t) [Ω]
    bool fallback = false;
    if (integrator == SensorIntegrator::kPaper) {  // §III: explicit Euler at 0.01 ms
      const double inv_n = 1.0 / n_sub;
      for (int i = 0; i < n_sub; ++i) {
        const Block g = g0 + (i * inv_n) * dg;
        t += h * inv_C * (i2 * r_ref * (-beta / t).exp() - g * (t - T_inf));
      }
      r = r_ref * (-beta / t).exp();
    } else {  // step_fast: N Euler sub-steps of the linearised ODE summed in closed form
      r = r_ref * (-beta / t).exp();  // eq (4) at the step's start; carried from there on
      Block inv_t = t.inverse();
      const double inv_n = 1.0 / n_sub;
      for (int k = 0; k < pieces && !fallback; ++k) {
        // The conductance at the piece's first sub-step, and the forcing's rise per sub-step
        // after it (thermistor.cc, step_fast).
        const Block g = g0 + (k * per_piece * inv_n) * dg;
        const Block q = -(inv_n * dg) * (t - T_inf) * inv_C;
        const Block p_el = i2 * r;                                        // eq (3)
        const Block f0 = (p_el - g * (t - T_inf)) * inv_C;                // eq (2)
        const Block jh = (p_el * beta * inv_t.square() - g) * inv_C * h;  // ∂f/∂T · h
        // Outside the polynomial's range (an unusual thermistor, or an unstable Euler step)
        // the scalar code takes over.
        fallback = ((per_piece * jh).abs() >= kSumRange).any();
        const Block tail = per_piece * euler_tail(sum_coefficients, jh);  // N P = S2
        const Block t_next = t + h * (f0 * (per_piece + jh * tail) + q * tail);
        const Block inv_next = t_next.inverse();
        // eq (4) at the new temperature from the old one: R' = R exp(β (T' - T) / (T T')).
        const Block z = beta * (t_next - t) * inv_t * inv_next;
        if ((z.abs() < kExpRange).all()) {
          r *= exp_small(z);
        } else {
          r = r_ref * (-beta / t_next).exp();
        }
        t = t_next;
        inv_t = inv_next;
      }
    }
    for (Eigen::Index i = 0; i < count; ++i) {
      const auto s = static_cast<size_t>(start + i);
      if (fallback) {
        T[start + i] =
            step_fast(b.params[s], T[start + i], speed0[start + i], speed1[start + i], T_inf, dt);
        R[start + i] = b.r_ref[start + i] * std::exp(-b.beta[start + i] / T[start + i]);
      } else {
        T[start + i] = t[i];
        R[start + i] = r[i];
      }
    }
  }
}

}  // namespace snookie::sensors
