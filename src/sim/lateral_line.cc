// Stages 1-3: obstacles near the nose, the flow at the sensors, the thermistors.
#include <algorithm>
#include <limits>

#include "geometry/nearest_surface.h"
#include "sensors/thermistor.h"
#include "sim/stages.h"

namespace snookie::sim {

void find_nearby_obstacles(const model::Model& m, Data& d) {
  const model::Vehicle& v = m.vehicle;
  d.p_WN = d.p_WB + d.q_WB * v.r_GN;
  d.v_WN = d.q_WB * (d.v_B + d.w_B.cross(v.r_GN));  // N moves with G plus Ω × r_GN
  d.nearby.clear();
  if (d.surface_hint.size() != m.obstacles.size()) d.surface_hint.assign(m.obstacles.size(), -1);
  const double reach = v.params.radius + m.sensors.obstacle_range;
  const bool cull = m.obstacle_bounds.size() == m.obstacles.size();  // set by model::finalize
  for (size_t i = 0; i < m.obstacles.size(); ++i) {
    if (cull) {  // skip what its bounding sphere puts out of reach
      const geometry::BoundingSphere& b = m.obstacle_bounds[i];
      if ((d.p_WN - b.center).squaredNorm() > (reach + b.radius) * (reach + b.radius)) continue;
    }
    const geometry::SurfacePoint s =
        geometry::nearest_surface(m.obstacles[i].shape, d.p_WN, d.surface_hint[i]);
    if (s.distance > reach) continue;
    // The obstacle becomes its tangent plane at the point nearest N (§IV, generalised).
    d.nearby.push_back({static_cast<int>(i), s.point, s.normal});
  }
}

void compute_sensor_flow(const model::Model& m, Data& d) {
  const model::Vehicle& v = m.vehicle;
  const flow::Nose nose{d.p_WN, d.v_WN, v.params.radius};
  const auto n = static_cast<Eigen::Index>(v.sensors.size());
  d.sensor_speed.resize(n);
  d.sensor_plane_distance.resize(n);
  const math::Mat3 R = d.q_WB.toRotationMatrix();
  using Column = Eigen::Array<double, flow::kBatch, 1>;
  // The sensors in batches of flow::kBatch, structure of arrays, packed with the vehicle; a
  // partial last batch repeats its first sensor and discards the copies.
  for (Eigen::Index start = 0; start < n; start += flow::kBatch) {
    const Eigen::Index count = std::min<Eigen::Index>(flow::kBatch, n - start);
    const model::Vehicle::SensorBatch& batch =
        v.sensor_batches[static_cast<size_t>(start / flow::kBatch)];
    const flow::PointBatch& p_N = batch.position_N;  // body axes
    const flow::PointBatch& s_N = batch.direction;
    // World positions r = N + R p and directions R s, a row of R at a time.
    flow::PointBatch r_W, s_W, flow;
    for (int i = 0; i < 3; ++i) {
      r_W.col(i).array() =
          d.p_WN[i] + ((R(i, 0) * p_N.col(0).array() + R(i, 1) * p_N.col(1).array()) +
                       R(i, 2) * p_N.col(2).array());
      s_W.col(i).array() = (R(i, 0) * s_N.col(0).array() + R(i, 1) * s_N.col(1).array()) +
                           R(i, 2) * s_N.col(2).array();
    }
    m.sensors.flow->velocities(nose, d.nearby, r_W, flow);
    // eq (7): the sensor reads the relative flow along s.
    const Column speed = ((flow.col(0).array() - d.v_WN.x()) * s_W.col(0).array() +
                          (flow.col(1).array() - d.v_WN.y()) * s_W.col(1).array()) +
                         (flow.col(2).array() - d.v_WN.z()) * s_W.col(2).array();
    Column nearest = Column::Constant(std::numeric_limits<double>::infinity());
    for (const flow::TangentPlane& p : d.nearby) {
      const Column dist = (p.normal.x() * (r_W.col(0).array() - p.point.x()) +
                           p.normal.y() * (r_W.col(1).array() - p.point.y())) +
                          p.normal.z() * (r_W.col(2).array() - p.point.z());
      nearest = nearest.min(dist);
    }
    d.sensor_speed.segment(start, count) = speed.head(count).matrix();
    d.sensor_plane_distance.segment(start, count) = nearest.head(count).matrix();
  }
}

void update_sensors(const model::Model& m, Data& d) {
  const sensors::ThermistorBank& bank = m.vehicle.thermistors;
  // eqs (1)-(4) for all sensors at once; eq (1) takes |v_s|, which the bank applies.
  sensors::step_bank(bank, m.sensors.integrator, d.sensor_speed, m.water.temperature, m.sim.dt,
                     d.sensor_temperature, d.sensor_resistance);
  d.sensor_voltage.array() = d.sensor_resistance.array() * bank.current;  // eq (5): U = R·I
}

void settle_sensors(const model::Model& m, Data& d) {
  find_nearby_obstacles(m, d);
  compute_sensor_flow(m, d);
  const auto n = d.sensor_speed.size();
  d.sensor_temperature.resize(n);
  d.sensor_resistance.resize(n);
  d.sensor_voltage.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const sensors::ThermistorParams& p = m.vehicle.sensors[static_cast<size_t>(i)].thermistor;
    d.sensor_temperature[i] =
        sensors::steady_temperature(p, std::abs(d.sensor_speed[i]), m.water.temperature);
    d.sensor_resistance[i] = sensors::resistance(p, d.sensor_temperature[i]);
    d.sensor_voltage[i] = sensors::voltage(p, d.sensor_temperature[i]);
  }
}

}  // namespace snookie::sim
