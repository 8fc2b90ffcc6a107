// Hot-thermistor flow sensor (paper §III, eqs 1-5): a bead heated by a constant current loses
// heat to the passing water; its temperature, and with it its resistance and voltage, tell the
// flow speed.
#pragma once

#include <optional>
#include <string>

#include "snookie/sensor_types.h"  // Thermistor: the constants of eqs (1)-(4)

namespace snookie::sensors {

// What is wrong with a thermistor's constants, if anything: A, n, C, R0, T0 and the current
// must be positive, B >= 0, β finite. The field is named as vehicle files write it ("A",
// "current"; "T0" in kelvin); the vehicle-file loader and the API check with it alike.
struct ThermistorProblem {
  std::string field;
  std::string expected;
};
std::optional<ThermistorProblem> check_thermistor(const Thermistor& t);

// eq (4): R(T) = R0 exp[β (1/T0 - 1/T)] [Ω], T in kelvin.
double resistance(const Thermistor& p, double T);

// eq (5), corrected: the sensor voltage under constant current is U = R·I [V] (printed R/I).
double voltage(const Thermistor& p, double T);

// eqs (1)-(3): dT/dt = (I² R(T) - (A + B|v|ⁿ)(T - T∞)) / C [K/s]. The speed enters as its
// magnitude: a hot thermistor cannot tell the flow's direction.
double thermistor_derivative(const Thermistor& p, double T, double speed, double T_inf);

// ∂(dT/dt)/∂T [1/s]; negative for a stable operating point.
double thermistor_jacobian(const Thermistor& p, double T, double speed, double T_inf);

// The temperature where dT/dt = 0 [K], by bracketing and bisection (unique: heating falls and
// cooling rises with T).
double steady_temperature(const Thermistor& p, double speed, double T_inf);

// Small-signal time constant at temperature T: -1 / thermistor_jacobian [s].
double time_constant(const Thermistor& p, double T, double speed, double T_inf);

// dU/dv at the steady state for speed v > 0 [V/(m/s)] (implicit differentiation).
double steady_sensitivity(const Thermistor& p, double speed, double T_inf);

// Integrators over one physics step dt, the flow speed going from `speed0` at its start to
// `speed1` at its end: the conductance of eq (1) is interpolated linearly across the step, so
// that a flow changing smoothly is followed to second order in dt rather than lagging by half a
// step (as a speed held over the step would). With speed0 == speed1 the speed is constant.
inline constexpr double kPaperSubstep = 1e-5;  // §III: Euler steps of 0.01 ms [s]

// §III exactly: explicit Euler with n = round(dt / 0.01 ms) equal sub-steps of dt/n (0.01 ms
// when dt is a multiple of it), each with the conductance at its start.
double step_paper(const Thermistor& p, double T, double speed0, double speed1, double T_inf,
                  double dt);

// The same Euler scheme in closed form: over each half of dt the ODE is linearised at its start,
// f(T) ≈ f0 + J (T - T_start) with the conductance at the half's first sub-step, plus the
// forcing q per sub-step by which the conductance's rise lowers f; the N Euler sub-steps of
// length h on that linear ODE sum to T_start + h (f0 S1 + q S2), S1 = ((1 + J h)^N - 1)/(J h),
// S2 = (S1 - N)/(J h). Two evaluations per physics step instead of 100; agrees with step_paper
// to about 2 µV in the hardest step response (0 -> 0.1 m/s).
double step_fast(const Thermistor& p, double T, double speed0, double speed1, double T_inf,
                 double dt);

// The same with the speed constant over the step.
inline double step_paper(const Thermistor& p, double T, double speed, double T_inf, double dt) {
  return step_paper(p, T, speed, speed, T_inf, dt);
}
inline double step_fast(const Thermistor& p, double T, double speed, double T_inf, double dt) {
  return step_fast(p, T, speed, speed, T_inf, dt);
}

}  // namespace snookie::sensors
