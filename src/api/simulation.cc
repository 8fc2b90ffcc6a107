#include "snookie/simulation.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

#include "api/access.h"
#include "io/run_files.h"
#include "math/arrays.h"
#include "model/hull_clearance.h"
#include "sim/stages.h"
#include "sim/step.h"
#include "snookie/error.h"
#include "world/world_file.h"

namespace snookie {

struct Simulation::Impl {
  World world;          // the world with the options applied
  model::Model& model;  // world's; before data: data's Bullet world refers to it
  sim::Data data;
  long total_steps = 0;
  std::shared_ptr<Controller> controller;
  ControllerInput input;  // reused at every tick
  Outcome outcome;
  long outcome_step = -1;  // step_count at which `outcome` was last filled

  Impl() : model(Access::model(world)) {}
  void call(double t, const control::ImuReading& imu, const Eigen::VectorXd& voltage,
            Eigen::VectorXd& commands);
};

namespace {

[[noreturn]] void bad_option(const std::string& key, const std::string& what) {
  throw Error("<options>", 0, 0, key, what);
}

double checked_positive(const std::string& key, double x) {
  if (!(x > 0) || !std::isfinite(x)) bad_option(key, "expected a positive finite number");
  return x;
}

// As the world-file loader checks it (a world built in code has not been).
void check_start_clearance(const model::Model& m) {
  if (const auto overlap = model::start_overlap(m)) {
    throw Error("<world>", 0, 0, "start.position", model::start_overlap_message(*overlap));
  }
}

// The world's model with the options applied, finalized again (the vehicle may have changed).
model::Model apply(const World& world, const SimulationOptions& o) {
  model::Model m = Access::model(world);
  if (o.duration) m.sim.duration = checked_positive("duration", *o.duration);
  if (o.dt) {
    m.sim.dt = checked_positive("dt", *o.dt);
    if (m.sim.dt > 0.1) bad_option("dt", "expected a physics step of at most 0.1 s");
  }
  if (m.sim.duration / m.sim.dt > 1e9) bad_option("duration", "expected at most 1e9 steps of dt");
  if (o.stop_on_contact) m.sim.stop_on_contact = *o.stop_on_contact;
  if (o.record_interval) {
    const double r = *o.record_interval;
    if (!(r >= 0) || !std::isfinite(r))
      bad_option("record_interval", "expected a finite number >= 0 [s]");
    m.sim.record_interval = r;
  }
  if (o.sensor_integrator) {
    m.sensors.integrator = *o.sensor_integrator;
  }

  const MissionOverrides& mo = o.mission;
  if (mo.set_points) {
    const SetPoints& sp = *mo.set_points;
    for (double x : {sp.speed, sp.depth, sp.bearing, sp.pitch}) {
      if (!std::isfinite(x)) bad_option("mission.set_points", "expected finite set points");
    }
    m.mission.enabled = true;
    m.mission.initial = control::SetPoints{sp.speed, sp.depth, sp.bearing, sp.pitch};
  }
  if (mo.avoidance) {
    m.mission.avoidance.enabled = *mo.avoidance;
    if (*mo.avoidance) m.mission.enabled = true;
  }
  if (mo.control_rate)
    m.mission.control_rate = checked_positive("mission.control_rate", *mo.control_rate);
  if (m.mission.control_rate * m.sim.dt > 1) {
    bad_option("mission.control_rate", "expected at most one controller tick per physics step");
  }

  const VehicleOverrides& vo = o.vehicle;
  model::VehicleParams p = m.vehicle.params;
  if (vo.mass) p.mass = checked_positive("vehicle.mass", *vo.mass);
  if (vo.cg_offset) {
    const Vec3& c = *vo.cg_offset;
    if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2])) {
      bad_option("vehicle.cg_offset", "expected three finite numbers [m]");
    }
    p.cg_offset = math::from_array(c);
  }
  if (vo.c_forward) p.c_forward = checked_positive("vehicle.c_forward", *vo.c_forward);
  if (vo.c_side) p.c_side = checked_positive("vehicle.c_side", *vo.c_side);
  if (vo.max_thrust) {
    const double f = checked_positive("vehicle.max_thrust", *vo.max_thrust);
    for (model::Thruster& t : p.thrusters) t.max_force = f;
  }
  try {
    model::finalize(m, p);
  } catch (const std::invalid_argument& e) {
    bad_option("vehicle", e.what());
  }
  check_start_clearance(m);
  return m;
}

}  // namespace

// Calls the user's controller with the public types; checks what it returns.
void Simulation::Impl::call(double t, const control::ImuReading& imu,
                            const Eigen::VectorXd& voltage, Eigen::VectorXd& commands) {
  input.time = t;
  input.imu = Imu{imu.depth, imu.roll, imu.pitch, imu.yaw, imu.p, imu.q, imu.r};
  input.sensor_voltages.assign(voltage.data(), voltage.data() + voltage.size());
  const std::vector<double> out = controller->update(input);
  if (out.size() != static_cast<size_t>(commands.size())) {
    throw Error("<controller>", 0, 0, "commands",
                "expected " + std::to_string(commands.size()) +
                    " thruster commands, one per thruster, got " + std::to_string(out.size()));
  }
  for (size_t i = 0; i < out.size(); ++i) commands[static_cast<Eigen::Index>(i)] = out[i];
}

Simulation::Simulation(const World& world, const SimulationOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.model = apply(world, options);
  s.data = sim::make_data(s.model);
  s.total_steps = std::lround(s.model.sim.duration / s.model.sim.dt);
  if (options.controller) {
    s.controller = options.controller;
    Impl* self = impl_.get();  // stable: the Impl moves with the unique_ptr, not by value
    s.data.external_controller = [self](double t, const control::ImuReading& imu,
                                        const Eigen::VectorXd& u, Eigen::VectorXd& commands) {
      self->call(t, imu, u, commands);
    };
  }
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

bool Simulation::step() {
  Impl& s = *impl_;
  sim::Data& d = s.data;
  if (d.done || d.step_count >= s.total_steps) {
    d.done = true;
    return false;
  }
  if (d.step_count == 0 && d.trajectory.empty()) sim::record(s.model, d);  // as sim::run does
  sim::step(s.model, d);
  if (d.step_count >= s.total_steps) d.done = true;
  return true;
}

const Outcome& Simulation::run() {
  while (step()) {
  }
  return outcome();
}

void Simulation::run_for(double seconds) {
  const long n = std::lround(seconds / impl_->model.sim.dt);
  for (long i = 0; i < n && step(); ++i) {
  }
}

bool Simulation::done() const {
  return impl_->data.done || impl_->data.step_count >= impl_->total_steps;
}
double Simulation::time() const { return impl_->data.t; }
long Simulation::step_count() const { return impl_->data.step_count; }
double Simulation::dt() const { return impl_->model.sim.dt; }
double Simulation::duration() const { return impl_->model.sim.duration; }

State Simulation::state() const {
  const sim::Data& d = impl_->data;
  const math::Vec3 rpy = math::rpy_from_quat(d.q_WB);  // as the exact IMU gives them
  State st;
  st.time = d.t;
  st.position = math::to_array(d.p_WB);
  st.orientation = math::to_array(d.q_WB);
  st.roll = rpy.x();
  st.pitch = rpy.y();
  st.yaw = rpy.z();
  st.velocity = math::to_array(d.v_B);
  st.angular_velocity = math::to_array(d.w_B);
  return st;
}

std::vector<double> Simulation::sensor_voltages() const {
  const Eigen::VectorXd& u = impl_->data.sensor_voltage;
  return {u.data(), u.data() + u.size()};
}

std::vector<double> Simulation::thrust() const {
  const Eigen::VectorXd& f = impl_->data.thrust;
  return {f.data(), f.data() + f.size()};
}

namespace {

std::vector<double> to_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

Phase Simulation::phase() const { return impl_->data.phase; }

SetPoints Simulation::set_points() const {
  const control::SetPoints& sp = impl_->data.set_points;
  return {sp.speed, sp.depth, sp.bearing, sp.pitch};
}

void Simulation::set_set_points(const SetPoints& sp) {
  for (double x : {sp.speed, sp.depth, sp.bearing, sp.pitch}) {
    if (!std::isfinite(x)) bad_option("set_points", "expected finite set points");
  }
  impl_->data.set_points = control::SetPoints{sp.speed, sp.depth, sp.bearing, sp.pitch};
}

const Outcome& Simulation::outcome() const {
  Impl& s = *impl_;
  const sim::Data& d = s.data;
  if (s.outcome_step == d.step_count) return s.outcome;
  s.outcome = d.outcome;
  s.outcome.time = d.t;
  s.outcome_step = d.step_count;
  return s.outcome;
}

std::vector<Sample> Simulation::trajectory() const {
  std::vector<Sample> out;
  out.reserve(impl_->data.trajectory.size());
  for (const sim::Sample& r : impl_->data.trajectory) {
    Sample x;
    x.time = r.t;
    x.position = math::to_array(r.p_WB);
    x.orientation = math::to_array(r.q_WB);
    x.roll = r.rpy.x();
    x.pitch = r.rpy.y();
    x.yaw = r.rpy.z();
    x.velocity = math::to_array(r.v_B);
    x.angular_velocity = math::to_array(r.w_B);
    x.thrust = to_vector(r.thrust);
    x.sensor_speed = to_vector(r.sensor_speed);
    x.sensor_temperature = to_vector(r.sensor_temperature);
    x.sensor_voltage = to_vector(r.sensor_voltage);
    x.sensor_plane_distance = to_vector(r.sensor_plane_distance);
    x.sensor_filtered = to_vector(r.sensor_filtered);
    x.phase = r.phase;
    out.push_back(std::move(x));
  }
  return out;
}

const World& Simulation::world() const { return impl_->world; }

void Simulation::write_run_folder(const std::string& folder, double wall_seconds) const {
  const Impl& s = *impl_;
  const std::filesystem::path dir(folder);
  std::filesystem::create_directories(dir);
  io::write_trajectory_csv(dir / "trajectory.csv", s.model, s.data);
  const std::string resolved = world::resolved_world_yaml(s.model);
  io::write_text(dir / "world.resolved.yaml", resolved);
  io::write_text(dir / "summary.json",
                 io::run_summary(s.model, s.data, wall_seconds, resolved).dump(2) + "\n");
}

const model::Model& Access::model(const Simulation& s) { return s.impl_->model; }
const sim::Data& Access::data(const Simulation& s) { return s.impl_->data; }

}  // namespace snookie
