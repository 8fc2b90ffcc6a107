#include "snookie/flow.h"

#include <cmath>

#include "api/access.h"
#include "flow/flow_model.h"
#include "flow/sphere_wall.h"
#include "snookie/error.h"

namespace snookie {
namespace {

void check(const FlowComparisonOptions& o) {
  const auto fail = [](const std::string& key, const std::string& what) {
    throw Error("<flow comparison>", 0, 0, key, what);
  };
  for (double g : o.gaps)
    if (!(g > 0) || !std::isfinite(g)) fail("gaps", "expected gaps > 0 [m]");
  for (double a : o.incidences_deg)
    if (!(a >= 0 && a <= 90)) fail("incidences_deg", "expected incidences from 0 to 90 degrees");
  if (!(o.speed > 0) || !std::isfinite(o.speed)) fail("speed", "expected a speed > 0 [m/s]");
  for (double h : o.added_mass_h)
    if (!(h > 1) || !std::isfinite(h)) fail("added_mass_h", "expected h > 1");
}

// v_s of every sensor (eq 7) under `flow` with the nose at N moving with V, heading `yaw`.
std::vector<double> readings(const model::Vehicle& v, const flow::FlowModel& flow,
                             const flow::Nose& nose, const std::vector<flow::TangentPlane>& planes,
                             double yaw) {
  const math::Mat3 R = Eigen::AngleAxisd(yaw, math::Vec3::UnitZ()).toRotationMatrix();
  std::vector<double> out;
  // In batches, as the sensor stage asks (the untabulated exact flow solves once a batch); a
  // partial batch repeats its first sensor.
  for (size_t start = 0; start < v.sensors.size(); start += flow::kBatch) {
    flow::PointBatch r, u;
    for (int i = 0; i < flow::kBatch; ++i) {
      const size_t k = start + i < v.sensors.size() ? start + i : start;
      r.row(i) = (nose.center + R * v.sensors[k].position_N).transpose();
    }
    flow.velocities(nose, planes, r, u);
    for (size_t k = start; k < v.sensors.size() && k < start + flow::kBatch; ++k) {
      const math::Vec3 vk = u.row(static_cast<Eigen::Index>(k - start)).transpose();
      out.push_back((vk - nose.velocity).dot(R * v.sensors[k].direction));
    }
  }
  return out;
}

double added_mass(double h, flow::WallMotion m, bool exact) {
  return flow::sphere_wall_added_mass(exact ? flow::solve_sphere_wall(h, m)
                                            : flow::reflect_sphere_wall(h, m, 1, 0));
}

}  // namespace

FlowComparison compare_flow_models(const World& world, const FlowComparisonOptions& o) {
  check(o);
  const model::Vehicle& v = Access::model(world).vehicle;
  FlowComparison c;
  for (const model::Sensor& s : v.sensors) c.sensors.push_back(s.name);
  c.radius = v.params.radius;
  c.speed = o.speed;
  const flow::MirrorSphereFlow mirror;
  const flow::ExactSphereFlow exact(false);  // a direct solve at each gap
  // The wall x = 0 with its normal along -x; the nose on its water side.
  flow::TangentPlane wall{0, math::Vec3::Zero(), -math::Vec3::UnitX()};
  for (double gap : o.gaps) {
    for (double incidence : o.incidences_deg) {
      const double yaw = incidence * M_PI / 180;
      const flow::Nose nose{math::Vec3(-(c.radius + gap), 0, 0),
                            o.speed * math::Vec3(std::cos(yaw), std::sin(yaw), 0), c.radius};
      FlowComparisonPoint p;
      p.gap = gap;
      p.incidence_deg = incidence;
      p.free = readings(v, mirror, nose, {}, yaw);
      p.mirror = readings(v, mirror, nose, {wall}, yaw);
      p.exact = readings(v, exact, nose, {wall}, yaw);
      c.points.push_back(std::move(p));
    }
  }
  for (double h : o.added_mass_h) {
    AddedMassPoint a;
    a.h = h;
    a.mirror_normal = added_mass(h, flow::WallMotion::kNormal, false);
    a.exact_normal = added_mass(h, flow::WallMotion::kNormal, true);
    a.series_normal = 0.5 * (1 + 3.0 / 8 / (h * h * h));
    a.mirror_parallel = added_mass(h, flow::WallMotion::kParallel, false);
    a.exact_parallel = added_mass(h, flow::WallMotion::kParallel, true);
    a.series_parallel = 0.5 * (1 + 3.0 / 16 / (h * h * h));
    c.added_mass.push_back(a);
  }
  return c;
}

}  // namespace snookie
