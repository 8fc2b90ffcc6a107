#include "model/vehicle.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "hydro/capsule.h"

namespace snookie::model {

math::Mat6 shift_mass_matrix(const math::Mat6& m_C, const math::Vec3& r_GC) {
  math::Mat6 h = math::Mat6::Identity();
  h.block<3, 3>(0, 3) = -math::skew(r_GC);
  return h.transpose() * m_C * h;
}

Sensor place_sensor(const SensorSpec& spec, double nose_radius) {
  const double ct = std::cos(spec.polar), st = std::sin(spec.polar);
  const double cp = std::cos(spec.azimuth), sp = std::sin(spec.azimuth);
  const math::Vec3 n(ct, st * cp, st * sp);  // outward normal of the nose sphere
  math::Vec3 s = spec.direction.value_or(math::Vec3(-st, ct * cp, ct * sp));  // d n / dθ
  s -= s.dot(n) * n;  // the bow holds the sensor tangent to the surface
  if (!(s.norm() > 1e-9))
    throw std::invalid_argument("sensor '" + spec.name + "': direction is normal to the nose");
  Sensor out;
  out.name = spec.name;
  out.position_N = nose_radius * n;
  out.direction = s.normalized();
  out.thermistor = spec.thermistor;
  return out;
}

Vehicle build_vehicle(const VehicleParams& p, double water_density) {
  if (!(p.radius > 0)) throw std::invalid_argument("radius must be positive");
  if (!(p.length >= 2 * p.radius)) throw std::invalid_argument("length must be at least 2·radius");
  if (p.mass && !(*p.mass > 0)) throw std::invalid_argument("mass must be positive");
  Vehicle v;
  v.params = p;
  const double a = p.radius, length = p.length, pi = std::numbers::pi;
  v.volume = hydro::capsule_volume(a, length);
  // §V-A: neutral buoyancy, m = ρπ[4a³/3 + a²(L - 2a)] unless the file sets the mass.
  v.mass = p.mass.value_or(water_density * v.volume);
  v.r_GB = -p.cg_offset;
  v.r_GN = v.r_GB + math::Vec3(length / 2 - a, 0, 0);

  // Rigid body about G, the centre of gravity: the paper's M (§V-B) with c = 0, no
  // linear-angular coupling. The inertia is the uniform capsule's about its centre: a ballast
  // that moves G by cg_offset is taken to leave the inertia unchanged.
  v.rigid_mass.block<3, 3>(0, 0) = v.mass * math::Mat3::Identity();
  v.rigid_mass.block<3, 3>(3, 3) = hydro::capsule_inertia(a, length, v.mass);
  v.inertia = v.rigid_mass.block<3, 3>(3, 3);

  // §V-D: added mass of the spheroid with the hull's length and diameter, about its centre.
  const double b = length / 2;
  v.lamb = hydro::lamb_coefficients(b, a);
  v.added_mass = shift_mass_matrix(hydro::spheroid_added_mass(b, a, water_density), v.r_GB);
  v.mu = v.rigid_mass + v.added_mass;
  v.mu_inv = v.mu.inverse();

  v.drag.c_forward = p.c_forward;
  v.drag.c_side = p.c_side;
  v.drag.area_forward = pi * a * a;                          // A_f, eq (15)
  v.drag.area_side = pi * a * a + 2 * a * (length - 2 * a);  // A_s, eq (16)
  v.drag.strip_theory = p.strip_theory;
  v.drag.radius = a;
  v.drag.length = length;

  v.thruster_matrix.resize(6, static_cast<Eigen::Index>(p.thrusters.size()));
  for (size_t i = 0; i < p.thrusters.size(); ++i) {
    const Thruster& t = p.thrusters[i];
    if (!(t.max_force > 0)) throw std::invalid_argument("thruster max_force must be positive");
    const double n = t.direction.norm();
    if (!(n > 0)) throw std::invalid_argument("thruster direction must be non-zero");
    const math::Vec3 d = t.direction / n;
    const math::Vec3 r_G = t.position + v.r_GB;
    const auto col = static_cast<Eigen::Index>(i);
    v.thruster_matrix.block<3, 1>(0, col) = d;
    v.thruster_matrix.block<3, 1>(3, col) = r_G.cross(d);
    v.params.thrusters[i].direction = d;
  }
  std::vector<Thermistor> thermistors;
  for (const SensorSpec& spec : p.sensors) {
    v.sensors.push_back(place_sensor(spec, a));
    thermistors.push_back(spec.thermistor);
  }
  v.thermistors = sensors::ThermistorBank::from(thermistors);
  for (size_t start = 0; start < v.sensors.size(); start += flow::kBatch) {
    Vehicle::SensorBatch& batch = v.sensor_batches.emplace_back();
    for (size_t k = 0; k < static_cast<size_t>(flow::kBatch); ++k) {
      const Sensor& s = v.sensors[start + k < v.sensors.size() ? start + k : start];
      batch.position_N.row(static_cast<Eigen::Index>(k)) = s.position_N.transpose();
      batch.direction.row(static_cast<Eigen::Index>(k)) = s.direction.transpose();
    }
  }
  return v;
}

}  // namespace snookie::model
