// One run of a World: step it, or run it to its end, read the state and the outcome.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "snookie/controller.h"
#include "snookie/outcome.h"
#include "snookie/types.h"
#include "snookie/world.h"

namespace snookie {

// The state of the body frame B (centre of gravity).
struct State {
  double time = 0;              // [s]
  Vec3 position{};              // world frame [m]
  Quat orientation{1, 0, 0, 0}; // body to world
  double roll = 0, pitch = 0, yaw = 0;  // of the orientation [rad], as Imu
  Vec3 velocity{};              // body frame [m/s]
  Vec3 angular_velocity{};      // body frame [rad/s]
};

enum class SensorIntegrator {
  kFast,   // closed-form thermistor step (default)
  kPaper,  // the paper's explicit Euler at 0.01 ms (§III)
};

// Overrides of the vehicle's parameters; unset members keep the world's.
struct VehicleOverrides {
  std::optional<double> mass;       // [kg]
  std::optional<Vec3> cg_offset;    // centre of gravity minus centre of buoyancy [m]
  std::optional<double> c_forward;  // forward drag coefficient c_fd, eq (15) [-]
  std::optional<double> c_side;     // sideward drag coefficient c_sd, eq (16) [-]
  std::optional<double> max_thrust; // every thruster's force limit [N]
};

// Overrides of the mission; unset members keep the world's.
struct MissionOverrides {
  std::optional<SetPoints> set_points;  // initial set points; turns the autopilot on
  std::optional<bool> avoidance;        // §VI wall avoidance; on turns the autopilot on
  std::optional<double> control_rate;   // [Hz], at most one tick per physics step
};

struct SimulationOptions {
  std::optional<double> duration;       // [s]
  std::optional<double> dt;             // physics step [s], at most 0.1
  std::optional<bool> stop_on_contact;  // end the run at the first hull contact
  std::optional<SensorIntegrator> sensor_integrator;
  VehicleOverrides vehicle;
  MissionOverrides mission;
  // In place of the autopilot (and of an open-loop schedule), at the control rate. Set points
  // and avoidance then have no effect.
  std::shared_ptr<Controller> controller;
};

class Simulation {
 public:
  // Copies the world. Throws Error (file "<options>") for an option out of range.
  explicit Simulation(const World& world, const SimulationOptions& options = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // One physics step of dt(). Returns false, without stepping, once the run is over: at its
  // duration, at a divergence, or at the first contact with stop_on_contact.
  bool step();
  // Steps to the end of the run; returns the outcome.
  const Outcome& run();
  // Steps for `seconds` (rounded to whole steps) or to the end, whichever comes first.
  void run_for(double seconds);
  bool done() const;

  double time() const;  // [s]
  long step_count() const;
  double dt() const;        // [s]
  double duration() const;  // [s]

  State state() const;
  std::vector<double> sensor_voltages() const;  // U [V], vehicle-file order
  std::vector<double> thrust() const;           // per thruster [N], vehicle-file order
  Phase phase() const;
  SetPoints set_points() const;
  // Takes effect at the next controller tick; the world's timed set-point changes still apply
  // at their times.
  void set_set_points(const SetPoints& sp);

  // The outcome so far (final once done()).
  const Outcome& outcome() const;

 private:
  friend struct Access;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace snookie
