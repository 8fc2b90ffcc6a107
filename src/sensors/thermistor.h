// Hot-thermistor flow sensor (paper §III, eqs 1-5): a bead heated by a constant current loses
// heat to the passing water; its temperature, and with it its resistance and voltage, tell the
// flow speed.
#pragma once

namespace snookie::sensors {

struct ThermistorParams {
  double A = 1.03e-3;      // still-water heat conductance [W/K]
  double B = 0.74e-3;      // flow-dependent conductance [W/(K (m/s)^n)]
  double n = 0.34;         // flow exponent [-]
  double C = 9e-5;         // thermal capacity [J/K]
  double beta = -3090;     // β of eq (4) [K] (negative: the resistance falls as the bead heats)
  double R0 = 2000;        // resistance at T0 [Ω]
  double T0 = 293.15;      // reference temperature [K]
  double current = 0.019;  // constant heating current I [A]
};

// eq (4): R(T) = R0 exp[β (1/T0 - 1/T)] [Ω], T in kelvin.
double resistance(const ThermistorParams& p, double T);

// eq (5), corrected: the sensor voltage under constant current is U = R·I [V] (printed R/I).
double voltage(const ThermistorParams& p, double T);

// eqs (1)-(3): dT/dt = (I² R(T) - (A + B|v|ⁿ)(T - T∞)) / C [K/s]. The speed enters as its
// magnitude: a hot thermistor cannot tell the flow's direction.
double thermistor_derivative(const ThermistorParams& p, double T, double speed, double T_inf);

// ∂(dT/dt)/∂T [1/s]; negative for a stable operating point.
double thermistor_jacobian(const ThermistorParams& p, double T, double speed, double T_inf);

// The temperature where dT/dt = 0 [K], by bracketing and bisection (unique: heating falls and
// cooling rises with T).
double steady_temperature(const ThermistorParams& p, double speed, double T_inf);

// Small-signal time constant at temperature T: -1 / thermistor_jacobian [s].
double time_constant(const ThermistorParams& p, double T, double speed, double T_inf);

// dU/dv at the steady state for speed v > 0 [V/(m/s)] (implicit differentiation).
double steady_sensitivity(const ThermistorParams& p, double speed, double T_inf);

// Integrators over one physics step dt with the speed held constant.
inline constexpr double kPaperSubstep = 1e-5;  // §III: Euler steps of 0.01 ms [s]

// §III exactly: explicit Euler with sub-steps of 0.01 ms (the last one shortened so that they
// add up to dt).
double step_paper(const ThermistorParams& p, double T, double speed, double T_inf, double dt);

// The same Euler scheme in closed form: over each half of dt the ODE is linearised at its start,
// f(T) ≈ f0 + J (T - T_start), and the N Euler sub-steps of length h on that linear ODE sum to
// T_start + f0 ((1 + J h)^N - 1) / J. Two evaluations per physics step instead of 100; agrees
// with step_paper to about 2 µV in the hardest step response (0 -> 0.1 m/s).
double step_fast(const ThermistorParams& p, double T, double speed, double T_inf, double dt);

}  // namespace snookie::sensors
