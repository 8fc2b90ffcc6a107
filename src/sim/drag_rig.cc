#include "sim/drag_rig.h"

#include <cmath>

#include "geometry/nearest_surface.h"
#include "sensors/thermistor.h"

namespace snookie::sim {

double offset_for_sensor_gap(double sphere_radius, double cylinder_radius, double gap) {
  return sphere_radius + gap + cylinder_radius;
}

DragRigTrace run_drag_rig(const DragRig& rig, const flow::FlowModel& flow) {
  std::vector<model::Sensor> sensors;
  for (const RigSensor& s : rig.sensors) {
    // Preferred direction along the meridian, backwards: the vehicle's default.
    sensors.push_back(model::place_sensor({s.name, s.polar, s.azimuth, std::nullopt, s.thermistor},
                                          rig.sphere_radius));
  }
  geometry::Cylinder cylinder;
  cylinder.center = math::Vec3(0, rig.cylinder_offset, 0);
  cylinder.axis = math::Vec3::UnitZ();
  cylinder.radius = rig.cylinder_radius;
  cylinder.length = 100;  // a tall cylinder: the rig's water column
  const geometry::Shape shape = cylinder;

  DragRigTrace out;
  const size_t n = sensors.size();
  out.voltage.assign(n, {});
  out.speed.assign(n, {});
  std::vector<double> T(n, 0.0);
  const long steps = std::lround(2 * rig.half_window / rig.dt);
  for (long k = 0; k <= steps; ++k) {
    const double t = -rig.half_window + static_cast<double>(k) * rig.dt;
    flow::Nose nose{math::Vec3(rig.speed * t, 0, 0), math::Vec3(rig.speed, 0, 0),
                    rig.sphere_radius};
    const geometry::SurfacePoint sp = geometry::nearest_surface(shape, nose.center);
    const std::vector<flow::TangentPlane> planes{{0, sp.point, sp.normal}};
    out.time.push_back(t);
    for (size_t i = 0; i < n; ++i) {
      const math::Vec3 r = nose.center + sensors[i].position_N;
      const double vs = (flow.velocity(nose, planes, r) - nose.velocity).dot(sensors[i].direction);
      const Thermistor& p = sensors[i].thermistor;
      const double speed = std::abs(vs);
      if (k == 0) {
        T[i] = sensors::steady_temperature(p, speed, rig.water_temperature);
      } else {  // over the step from the previous sample's flow to this one's, as stage 3
        const double before = std::abs(out.speed[i].back());
        T[i] = rig.integrator == SensorIntegrator::kPaper
                   ? sensors::step_paper(p, T[i], before, speed, rig.water_temperature, rig.dt)
                   : sensors::step_fast(p, T[i], before, speed, rig.water_temperature, rig.dt);
      }
      out.speed[i].push_back(vs);
      out.voltage[i].push_back(sensors::voltage(p, T[i]));
    }
  }
  return out;
}

TraceSummary summarize(const std::vector<double>& t, const std::vector<double>& u) {
  TraceSummary s;
  if (u.empty()) return s;
  s.baseline = u.front();
  for (size_t k = 0; k < u.size(); ++k) {
    const double change = u[k] - s.baseline;
    if (std::abs(change) > std::abs(s.peak_change)) {
      s.peak_change = change;
      s.peak_time = t[k];
    }
  }
  return s;
}

}  // namespace snookie::sim
