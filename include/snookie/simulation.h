// One run of a World: step it, or run it to its end, read the state and the outcome.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "snookie/controller.h"
#include "snookie/outcome.h"
#include "snookie/types.h"
#include "snookie/world.h"

namespace snookie {

// The state of the body frame B (centre of gravity).
struct State {
  double time = 0;                      // [s]
  Vec3 position{};                      // world frame [m]
  Quat orientation{1, 0, 0, 0};         // body to world
  double roll = 0, pitch = 0, yaw = 0;  // of the orientation [rad], as Imu
  Vec3 velocity{};                      // body frame [m/s]
  Vec3 angular_velocity{};              // body frame [rad/s]
};

// One recorded row of the trajectory (the rows of trajectory.csv), at the record interval.
struct Sample {
  double time = 0;                      // [s]
  Vec3 position{};                      // centre of gravity, world frame [m]
  Quat orientation{1, 0, 0, 0};         // body to world
  double roll = 0, pitch = 0, yaw = 0;  // [rad]
  Vec3 velocity{};                      // body frame [m/s]
  Vec3 angular_velocity{};              // body frame [rad/s]
  std::vector<double> thrust;           // per thruster [N]
  // Per sensor, in voltage order: flow speed along the preferred direction v_s [m/s],
  // thermistor temperature [K], voltage U [V], distance to the nearest obstacle's tangent
  // plane [m] (infinity when none is in range), and the high-pass filtered voltage [V] (empty
  // without a mission).
  std::vector<double> sensor_speed, sensor_temperature, sensor_voltage, sensor_plane_distance;
  std::vector<double> sensor_filtered;
  Phase phase = Phase::kCruise;
};

// Overrides of the vehicle's parameters; unset members keep the world's.
struct VehicleOverrides {
  std::optional<double> mass;        // [kg]
  std::optional<Vec3> cg_offset;     // centre of gravity minus centre of buoyancy [m]
  std::optional<double> c_forward;   // forward drag coefficient c_fd, eq (15) [-]
  std::optional<double> c_side;      // sideward drag coefficient c_sd, eq (16) [-]
  std::optional<double> max_thrust;  // every thruster's force limit [N]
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
  std::optional<double> record_interval;  // trajectory sampling [s]; 0 records every step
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

  // The recorded trajectory so far: the start state, then a row every record interval.
  std::vector<Sample> trajectory() const;
  // The world this run flies, with the options applied (its resolved_yaml() is the run's).
  const World& world() const;

  // Writes the run folder of docs/world-format.md into `folder` (created when missing; these
  // files replaced): trajectory.csv, world.resolved.yaml and summary.json. `wall_seconds`, the
  // time the run took, goes into the summary. Throws std::runtime_error when a file cannot be
  // written.
  void write_run_folder(const std::string& folder, double wall_seconds = 0) const;

 private:
  friend struct Access;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace snookie
