// The per-step work of snookie.env.AvoidanceEnv (python/snookie/env.py), in C++ so that a step
// costs little more than the simulation's own controller period: apply an action, step one
// period, high-pass filter the voltages, and write the observation, the reward and the flags.
// The environment's docstring defines them; this is their one implementation.
#pragma once

#include <memory>

#include "held_commands.h"
#include "snookie/simulation.h"

namespace snookie::python {

constexpr int kObservationSize = 16;  // filtered U (8), depth, roll, pitch, yaw, p, q, r, V1

struct TaskParams {
  double filter_tau = 2.0;        // [s]
  double progress_weight = 10.0;  // per metre along the start heading
  double clearance_weight = 0.1;  // per step, at zero tangent-plane distance
  double clearance_range = 0.3;   // [m]
  double collision_reward = -10.0;
  double goal_reward = 10.0;
};

class AvoidanceTask {
 public:
  // `commands` set: actions are thruster commands; else autopilot set points. The simulation
  // must outlive the task.
  AvoidanceTask(Simulation& sim, std::shared_ptr<HeldCommands> commands, const TaskParams& p);

  // The observation now, into obs[kObservationSize] (at the start: the filter at zero).
  void observe(double* obs);
  // One step: the action (2 set-point numbers or one command per thruster), one controller
  // period, then the observation, the reward and the flags.
  void step(const double* action, double* obs, double& reward, bool& terminated, bool& truncated);
  int action_size() const;
  double time() const { return sim_.time(); }
  Result result() const;

  // The episode's place in its field spec, for the environment's info.
  long point = 0, run = 0;

 private:
  Simulation& sim_;
  std::shared_ptr<HeldCommands> commands_;
  TaskParams p_;
  int ticks_ = 1;
  double decay_ = 0;
  double heading_x_ = 1, heading_y_ = 0, start_x_ = 0, start_y_ = 0;
  double progress_ = 0, yaw_ = 0;
  std::vector<double> filtered_, last_voltage_;
};

}  // namespace snookie::python
