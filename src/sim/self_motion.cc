#include "sim/self_motion.h"

#include <algorithm>
#include <cmath>

#include "hydro/hull_motion.h"
#include "sensors/thermistor_bank.h"
#include "sim/data.h"

namespace snookie::sim {
namespace {

// The depth gauge corrects the model's vertical position and velocity as an alpha-beta filter:
// of the innovation e = measured - predicted height, the position takes kAlpha·e and the
// vertical velocity kBeta·e/h at each tick of h. At 100 Hz these are a critically damped
// correction with a time constant of about 1 s, slow enough that the gauge's noise (1 mm gives
// 1e-5 m/s a tick) does not reach the velocity the flow prediction needs. The horizontal rests
// on the model alone.
constexpr double kAlpha = 0.02, kBeta = 1e-4;
// The observer's sub-step within a tick [s].
constexpr double kSubstep = 1e-3;

// v_s of each sensor for the nose moving with the estimated velocity through still water.
void predict_flow(const model::Model& m, SelfMotion& s) {
  static const std::vector<flow::TangentPlane> kNoPlanes;
  body_sensor_speeds(m, s.v_B + s.w_B.cross(m.vehicle.r_GN), kNoPlanes, s.speed);
}

}  // namespace

void body_sensor_speeds(const model::Model& m, const math::Vec3& nose_velocity_B,
                        const std::vector<flow::TangentPlane>& planes, Eigen::VectorXd& speed) {
  const model::Vehicle& v = m.vehicle;
  const flow::Nose nose{math::Vec3::Zero(), nose_velocity_B, v.params.radius};
  const auto n = static_cast<Eigen::Index>(v.sensors.size());
  speed.resize(n);
  for (Eigen::Index start = 0; start < n; start += flow::kBatch) {
    const Eigen::Index count = std::min<Eigen::Index>(flow::kBatch, n - start);
    const model::Vehicle::SensorBatch& batch =
        v.sensor_batches[static_cast<size_t>(start / flow::kBatch)];
    flow::PointBatch flow;
    m.sensors.flow->velocities(nose, planes, batch.position_N, flow);
    for (Eigen::Index i = 0; i < count; ++i) {  // eq (7)
      speed[start + i] =
          (flow.row(i).transpose() - nose.velocity).dot(batch.direction.row(i).transpose());
    }
  }
}

void estimate_self_motion(const model::Model& m, Data& d) {
  SelfMotion& s = d.self_motion;
  const control::ImuReading& imu = d.imu;
  const math::Quat q_imu = math::quat_from_rpy(imu.roll, imu.pitch, imu.yaw);
  const math::Vec3 w_imu(imu.p, imu.q, imu.r);
  const sensors::ThermistorBank& bank = m.vehicle.thermistors;
  if (!s.started) {
    // Launched with a known velocity, from the IMU's pose; the predicted thermistors start in
    // their steady state, as the real ones do.
    s.started = true;
    s.v_B = m.start.v_B;
    s.p_WB = math::Vec3(0, 0, -imu.depth);
    s.q_WB = q_imu;
    s.w_B = w_imu;
    predict_flow(m, s);
    sensors::steady_state(bank, s.speed, m.water.temperature, s.temperature, s.resistance);
  } else if (d.t > s.t) {
    // The tick in sub-steps of at most kSubstep: the predicted flow changes fast where a
    // sensor's flow passes through zero in a turn (eq (1)'s |v|ⁿ is steepest there), and the
    // thermistors follow it between sub-steps as they do between physics steps.
    const double h = d.t - s.t;
    const long n = std::max(1L, static_cast<long>(std::ceil(h / kSubstep - 1e-9)));
    const hydro::HullPlant plant = model::hull_plant(m);
    hydro::HullState x;
    x.p_WB = s.p_WB;
    x.q_WB = s.q_WB;
    x.nu << s.v_B, s.w_B;
    for (long k = 0; k < n; ++k) {
      const math::Vec6 nu_dot = hydro::hull_acceleration(plant, x.q_WB, x.nu, d.tau_thrust);
      x = hydro::rk4_step(plant, x, d.tau_thrust, nu_dot, h / static_cast<double>(n));
      s.v_B = x.nu.head<3>();
      s.w_B = x.nu.tail<3>();
      s.speed_before = s.speed;
      predict_flow(m, s);
      sensors::step_bank(bank, m.sensors.integrator, s.speed_before, s.speed, m.water.temperature,
                         h / static_cast<double>(n), s.temperature, s.resistance);
    }
    // The IMU's attitude and rates replace the prediction's; the depth gauge corrects the
    // height and the vertical velocity (world z up).
    const double innovation = -imu.depth - x.p_WB.z();
    s.v_B = x.nu.head<3>() + (kBeta / h) * innovation * (q_imu.conjugate() * math::Vec3::UnitZ());
    s.p_WB = x.p_WB + math::Vec3(0, 0, kAlpha * innovation);
    s.q_WB = q_imu;
    s.w_B = w_imu;
    // The next tick's thermistors start from the flow of the corrected estimate.
    predict_flow(m, s);
  }
  s.t = d.t;
  s.voltage = s.resistance.array() * bank.current;  // eq (5)
  s.residual = d.sensor_voltage - s.voltage;
}

}  // namespace snookie::sim
