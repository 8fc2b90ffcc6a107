#include "avoidance_task.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "api/access.h"
#include "sim/stages.h"

namespace snookie::python {

namespace {
double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }
}  // namespace

AvoidanceTask::AvoidanceTask(Simulation& sim, std::shared_ptr<HeldCommands> commands,
                             const TaskParams& p)
    : sim_(sim), commands_(std::move(commands)), p_(p) {
  ticks_ = static_cast<int>(sim::steps_per_tick(Access::model(sim)));  // the controller's period
  decay_ = std::exp(-ticks_ * sim.dt() / p_.filter_tau);
  const State s = sim.state();
  heading_x_ = std::cos(s.yaw);
  heading_y_ = std::sin(s.yaw);
  start_x_ = s.position[0];
  start_y_ = s.position[1];
  yaw_ = s.yaw;
  const Eigen::VectorXd& u = Access::data(sim).sensor_voltage;
  last_voltage_.assign(u.data(), u.data() + u.size());
  filtered_.assign(last_voltage_.size(), 0.0);
}

int AvoidanceTask::action_size() const {
  return commands_ ? static_cast<int>(commands_->commands().size()) : 2;
}

Result AvoidanceTask::result() const { return Access::data(sim_).outcome.result; }

void AvoidanceTask::observe(double* obs) {
  const State s = sim_.state();
  yaw_ = s.yaw;
  const size_t n = std::min<size_t>(filtered_.size(), 8);
  for (size_t i = 0; i < 8; ++i) obs[i] = i < n ? filtered_[i] : 0.0;
  obs[8] = -s.position[2];
  obs[9] = s.roll;
  obs[10] = s.pitch;
  obs[11] = s.yaw;
  obs[12] = s.angular_velocity[0];
  obs[13] = s.angular_velocity[1];
  obs[14] = s.angular_velocity[2];
  obs[15] = s.velocity[0];
}

void AvoidanceTask::step(const double* action, double* obs, double& reward, bool& terminated,
                         bool& truncated) {
  if (commands_) {
    std::vector<double>& c = commands_->commands();
    for (size_t i = 0; i < c.size(); ++i) c[i] = std::clamp(action[i], -1.0, 1.0);
  } else {
    SetPoints sp = sim_.set_points();
    sp.bearing = wrap(yaw_ + std::clamp(action[0], -M_PI, M_PI));
    sp.speed = std::clamp(action[1], 0.0, 0.2);
    sim_.set_set_points(sp);
  }
  for (int k = 0; k < ticks_ && sim_.step(); ++k) {
  }
  const sim::Data& d = Access::data(sim_);
  for (size_t i = 0; i < filtered_.size(); ++i) {
    const double u = d.sensor_voltage[static_cast<Eigen::Index>(i)];
    filtered_[i] = decay_ * filtered_[i] + (u - last_voltage_[i]);
    last_voltage_[i] = u;
  }
  observe(obs);
  const double progress =
      heading_x_ * (d.p_WB.x() - start_x_) + heading_y_ * (d.p_WB.y() - start_y_);
  reward = p_.progress_weight * (progress - progress_);
  progress_ = progress;
  const double gap = d.sensor_plane_distance.size() == 0 ? std::numeric_limits<double>::infinity()
                                                         : d.sensor_plane_distance.minCoeff();
  if (gap < p_.clearance_range) reward -= p_.clearance_weight * (1.0 - gap / p_.clearance_range);
  const Result r = d.outcome.result;
  terminated = r == Result::kCollision || r == Result::kReached || r == Result::kDiverged;
  if (r == Result::kCollision) reward += p_.collision_reward;
  if (r == Result::kReached) reward += p_.goal_reward;
  truncated = sim_.done() && !terminated;
}

}  // namespace snookie::python
