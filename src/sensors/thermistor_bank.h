// The thermistors of a vehicle stepped together: the sensor stage's hot path, vectorised across
// sensors (structure of arrays). Same equations and schemes as thermistor.h, which stays the
// readable reference that the tests hold this against.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "sensors/thermistor.h"
#include "snookie/types.h"

namespace snookie::sensors {

struct ThermistorBank {
  // Per sensor, from Thermistor.
  Eigen::ArrayXd A, B, n;          // eq (1) [W/K], [W/(K (m/s)^n)], [-]
  Eigen::ArrayXd inv_C;            // 1/C [K/J]
  Eigen::ArrayXd beta;             // [K]
  Eigen::ArrayXd r_ref;            // R0 exp(β/T0), so that R(T) = r_ref exp(-β/T) [Ω]
  Eigen::ArrayXd i2;               // I² [A²]
  Eigen::ArrayXd current;          // I [A]
  std::vector<Thermistor> params;  // for the rare fallback to the scalar code

  static ThermistorBank from(const std::vector<Thermistor>& params);
  Eigen::Index size() const { return A.size(); }
};

// Every sensor at its steady state for its speed [m/s]: T [K] where dT/dt = 0, R = R(T) [Ω]
// (the scalar steady_temperature and resistance, sensor by sensor: a run's start).
void steady_state(const ThermistorBank& bank, const Eigen::VectorXd& speed, double T_inf,
                  Eigen::VectorXd& T, Eigen::VectorXd& R);

// eq (4) for every sensor [Ω].
void resistances(const ThermistorBank& bank, const Eigen::VectorXd& T, Eigen::VectorXd& R);

// One physics step of dt for every sensor, the speeds going from speed0 to speed1 across it
// (thermistor.h): T [K] is updated in place and R [Ω] set to R(T). `integrator` kPaper selects
// step_paper's scheme, else step_fast's; `fast` carries R through the step by eq (4)'s ratio
// R(T')/R(T) rather than recomputing it (a few ulp apart).
void step_bank(const ThermistorBank& bank, SensorIntegrator integrator,
               const Eigen::VectorXd& speed0, const Eigen::VectorXd& speed1, double T_inf,
               double dt, Eigen::VectorXd& T, Eigen::VectorXd& R);
// The same with the speeds constant over the step.
inline void step_bank(const ThermistorBank& bank, SensorIntegrator integrator,
                      const Eigen::VectorXd& speed, double T_inf, double dt, Eigen::VectorXd& T,
                      Eigen::VectorXd& R) {
  step_bank(bank, integrator, speed, speed, T_inf, dt, T, R);
}

}  // namespace snookie::sensors
