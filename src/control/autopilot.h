// The autopilot of §V-D: separate PD controllers for roll, pitch, yaw (bearing), depth and
// forward speed, giving the body wrench that the mixer turns into thruster forces.
#pragma once

#include <limits>

#include "control/imu.h"
#include "control/pd.h"
#include "math/rotation.h"

namespace snookie::control {

// Gains from the vehicle file. Outputs: moments [N m] for roll, pitch, yaw; forces [N] for
// depth (heave) and speed (surge).
struct AutopilotGains {
  PdGains roll{1.0, 0.5, 2.0};  // [N m/rad], [N m s/rad], limit [N m]
  PdGains pitch{2.0, 2.5, 3.0};
  PdGains yaw{2.0, 2.5, 3.0};
  PdGains depth{20.0, 40.0, 12.0};  // [N/m], [N s/m], limit [N]
  PdGains speed{50.0, 0.0, 28.0};   // [N/(m/s)], [N s²/m], limit [N]
};

struct SetPoints {
  double speed = 0.1;  // forward speed V1 [m/s] (§V-E: 0.1 m/s for obstacle avoidance)
  double depth = 0;    // [m]
  double bearing = 0;  // desired yaw [rad]
  double pitch = 0;    // [rad]
};

// What the controller remembers between its ticks: the previous depth and speed, whose
// differences give the derivative terms (the IMU measures neither rate).
struct AutopilotState {
  double last_depth = std::numeric_limits<double>::quiet_NaN();  // [m]
  double last_speed = std::numeric_limits<double>::quiet_NaN();  // [m/s]
};

// The desired body wrench (surge, sway, heave [N]; roll, pitch, yaw [N m]) at one controller
// tick of length dt [s]. forward_speed [m/s] is the body x velocity (the paper's controller
// is fed "translational data" by the IMU unit). Derivatives act on the measurement, so a set-point
// step does not kick. `drag_feedforward` [N s²/m²] adds ½ρ c_fd A_f V_d|V_d| to the surge force,
// so the speed loop does not settle below its set point.
math::Vec6 autopilot(const AutopilotGains& g, const SetPoints& sp, const ImuReading& imu,
                     double forward_speed, double drag_feedforward, double dt, AutopilotState& s);

}  // namespace snookie::control
