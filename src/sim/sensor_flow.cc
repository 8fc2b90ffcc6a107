// Stage 2: the flow velocity along each sensor (eqs 6-7).
#include <algorithm>
#include <limits>

#include "sim/stages.h"

namespace snookie::sim {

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

}  // namespace snookie::sim
