#include "snookie/flow.h"

#include <cmath>
#include <optional>

#include "api/access.h"
#include "flow/flow_model.h"
#include "flow/panel_method.h"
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
  if (!(o.hull_min_gap > 0)) fail("hull_min_gap", "expected a gap > 0 [m]");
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

// The panel method's v_s for every sensor: the body (the hull, or the nose sphere alone) as
// panels in body axes about the nose centre, turned by `yaw` and put at the nose, moving with
// the nose; each sensor reads the surface velocity of the panel whose centroid is nearest it.
// The nose's rings are 10 degrees apart with one centred on 45 degrees, the azimuths 11.25
// degrees apart with one centred on 22.5 (Snookie's sensors sit on panel centres).
std::vector<double> panel_readings(const model::Vehicle& v, bool hull, const flow::Nose& nose,
                                   const std::optional<flow::WallPlane>& wall, double yaw) {
  const double a = v.params.radius, L = v.params.length;
  const int segments = 32, nose_rings = 9;
  flow::Profile profile =
      hull ? flow::capsule_profile(a, L, nose_rings, 12) : flow::sphere_profile(a, 2 * nose_rings);
  if (hull)
    for (double& x : profile.x) x -= L / 2 - a;  // about the nose centre
  std::vector<flow::SourcePanel> panels =
      flow::body_of_revolution(profile, segments, 22.5 * M_PI / 180);
  const math::Mat3 R = Eigen::AngleAxisd(yaw, math::Vec3::UnitZ()).toRotationMatrix();
  for (flow::SourcePanel& p : panels) {
    for (math::Vec3& x : p.vertex) x = nose.center + R * x;
    p = p.count == 3 ? flow::make_source_panel(p.vertex[0], p.vertex[1], p.vertex[2])
                     : flow::make_source_panel(p.vertex[0], p.vertex[1], p.vertex[2], p.vertex[3]);
  }
  const flow::PanelSolution solution(std::move(panels), nose.velocity, wall);
  std::vector<double> out;
  for (const model::Sensor& s : v.sensors) {
    const math::Vec3 r = nose.center + R * s.position_N;
    size_t best = 0;
    for (size_t i = 1; i < solution.panels().size(); ++i)
      if ((solution.panels()[i].centroid - r).squaredNorm() <
          (solution.panels()[best].centroid - r).squaredNorm())
        best = i;
    const math::Vec3 u = solution.surface_velocity(static_cast<int>(best));
    out.push_back((u - nose.velocity).dot(R * s.direction));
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
  std::vector<double> hull_free, sphere_free;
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
      if (o.hull && gap >= o.hull_min_gap) {
        const flow::WallPlane plane{wall.point, wall.normal};
        p.hull = panel_readings(v, true, nose, plane, yaw);
        p.panel_sphere = panel_readings(v, false, nose, plane, yaw);
        if (hull_free.empty()) {  // in body axes the free flow is the same at every heading
          hull_free = panel_readings(v, true, nose, std::nullopt, yaw);
          sphere_free = panel_readings(v, false, nose, std::nullopt, yaw);
        }
        p.hull_free = hull_free;
        p.panel_sphere_free = sphere_free;
      }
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
