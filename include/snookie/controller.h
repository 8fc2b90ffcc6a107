// A controller of your own in place of the built-in autopilot: it sees what the vehicle's
// hardware would see (the IMU and the flow-sensor voltages) at the control rate and commands
// the thrusters.
#pragma once

#include <functional>
#include <memory>
#include <vector>

namespace snookie {

// The IMU reading (paper §V-D: exact unless noise is configured).
struct Imu {
  double depth = 0;            // depth of the centre of gravity below the surface, -z [m]
  double roll = 0;             // about body x [rad], (-π, π]
  double pitch = 0;            // about body y (left), positive nose down [rad], [-π/2, π/2]
  double yaw = 0;              // heading from world +x towards +y [rad], (-π, π]
  double p = 0, q = 0, r = 0;  // body angular velocity about x, y, z [rad/s]
};
// Angles compose as R_WB = Rz(yaw) Ry(pitch) Rx(roll).

struct ControllerInput {
  double time = 0;  // [s]
  Imu imu;
  std::vector<double> sensor_voltages;  // U = R·I of each flow sensor, vehicle-file order [V]
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Called once every 1/control_rate seconds (rounded to whole physics steps; 100 Hz by
  // default), starting at t = 0. Returns one command per thruster in vehicle-file order
  // (Snookie: six): the fraction of full thrust, +1 full forward, -1 full reverse; values
  // outside [-1, 1] are clipped. The commands are held until the next call.
  virtual std::vector<double> update(const ControllerInput& input) = 0;
};

// A Controller that calls `f`.
std::shared_ptr<Controller> make_controller(
    std::function<std::vector<double>(const ControllerInput&)> f);

}  // namespace snookie
