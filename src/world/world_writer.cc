// The resolved world: every value the run used, the vehicle inline, loadable again.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <utility>
#include <variant>

#include "world/imu_keys.h"
#include "world/world_file.h"

namespace snookie::world {
namespace {

using math::Vec3;
using namespace geometry;  // the obstacle shapes

YAML::Emitter& vec(YAML::Emitter& e, const Vec3& v) {
  return e << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

void key_vec(YAML::Emitter& e, const char* key, const Vec3& v) {
  e << YAML::Key << key << YAML::Value;
  vec(e, v);
}

void vehicle(YAML::Emitter& e, const model::VehicleParams& p) {
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << p.name;
  e << YAML::Key << "geometry" << YAML::Value << YAML::BeginMap << YAML::Key << "radius"
    << YAML::Value << p.radius << YAML::Key << "length" << YAML::Value << p.length << YAML::EndMap;
  if (p.mass) e << YAML::Key << "mass_kg" << YAML::Value << *p.mass;
  key_vec(e, "cg_offset", p.cg_offset);
  e << YAML::Key << "drag" << YAML::Value << YAML::BeginMap << YAML::Key << "c_forward"
    << YAML::Value << p.c_forward << YAML::Key << "c_side" << YAML::Value << p.c_side << YAML::Key
    << "skin_friction" << YAML::Value << p.skin_friction << YAML::Key << "strip_theory"
    << YAML::Value << p.strip_theory << YAML::EndMap;
  e << YAML::Key << "thrusters" << YAML::Value << YAML::BeginSeq;
  for (const model::Thruster& t : p.thrusters) {
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << t.name;
    key_vec(e, "position", t.position);
    key_vec(e, "direction", t.direction);
    e << YAML::Key << "max_force" << YAML::Value << t.max_force << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "autopilot" << YAML::Value << YAML::BeginMap;
  const control::AutopilotGains& a = p.autopilot;
  for (auto [key, g] : {std::pair{"roll", &a.roll},
                        {"pitch", &a.pitch},
                        {"yaw", &a.yaw},
                        {"depth", &a.depth},
                        {"speed", &a.speed}}) {
    e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "kp"
      << YAML::Value << g->kp << YAML::Key << "kd" << YAML::Value << g->kd;
    if (std::isfinite(g->limit)) e << YAML::Key << "limit" << YAML::Value << g->limit;
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  if (!p.sensors.empty()) {
    e << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap << YAML::Key << "array"
      << YAML::Value << YAML::BeginSeq;
    for (const model::SensorSpec& s : p.sensors) {
      const Thermistor& t = s.thermistor;
      e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << s.name;
      e << YAML::Key << "polar_deg" << YAML::Value << math::rad_to_deg(s.polar);
      e << YAML::Key << "azimuth_deg" << YAML::Value << math::rad_to_deg(s.azimuth);
      if (s.direction) key_vec(e, "direction", *s.direction);
      e << YAML::Key << "thermistor" << YAML::Value << YAML::Flow << YAML::BeginMap;
      e << YAML::Key << "A" << YAML::Value << t.A << YAML::Key << "B" << YAML::Value << t.B;
      e << YAML::Key << "n" << YAML::Value << t.n << YAML::Key << "C" << YAML::Value << t.C;
      e << YAML::Key << "beta" << YAML::Value << t.beta << YAML::Key << "R0" << YAML::Value << t.R0;
      e << YAML::Key << "T0_c" << YAML::Value << t.T0 - 273.15;
      e << YAML::Key << "current" << YAML::Value << t.current << YAML::EndMap << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndMap;
}

void obstacle(YAML::Emitter& e, const Obstacle& o) {
  e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << o.name;
  e << YAML::Key << "type" << YAML::Value << shape_type_name(o.shape);
  if (const auto* w = std::get_if<Wall>(&o.shape)) {
    key_vec(e, "point", w->point);
    key_vec(e, "normal", w->normal);
  } else if (const auto* b = std::get_if<Box>(&o.shape)) {
    key_vec(e, "center", b->center);
    key_vec(e, "size", 2 * b->half_extents);
    key_vec(e, "rotation_deg", math::rad_to_deg(1.0) * math::rpy_from_quat(b->rotation));
  } else if (const auto* c = std::get_if<Cylinder>(&o.shape)) {
    key_vec(e, "center", c->center);
    key_vec(e, "axis", c->axis);
    e << YAML::Key << "radius" << YAML::Value << c->radius;
    e << YAML::Key << "length" << YAML::Value << c->length;
  } else if (const auto* s = std::get_if<Sphere>(&o.shape)) {
    key_vec(e, "center", s->center);
    e << YAML::Key << "radius" << YAML::Value << s->radius;
  } else if (const auto* m = std::get_if<Mesh>(&o.shape)) {
    // The file again (absolute, so the resolved world loads from anywhere) and its placement.
    e << YAML::Key << "file" << YAML::Value << m->file;
    e << YAML::Key << "units" << YAML::Value << m->units;
    key_vec(e, "scale", m->scale);
    key_vec(e, "position", m->position);
    key_vec(e, "rotation_deg", math::rad_to_deg(1.0) * math::rpy_from_quat(m->rotation));
  }
  e << YAML::EndMap;
}

}  // namespace

std::string resolved_world_yaml(const model::Model& m) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "water" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "density" << YAML::Value << m.water.density;
  e << YAML::Key << "kinematic_viscosity" << YAML::Value << m.water.kinematic_viscosity;
  e << YAML::Key << "temperature_c" << YAML::Value << m.water.temperature - 273.15;
  e << YAML::Key << "gravity" << YAML::Value << m.water.gravity << YAML::EndMap;

  e << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap << YAML::Key << "definition"
    << YAML::Value;
  vehicle(e, m.vehicle.params);
  e << YAML::EndMap;

  const Vec3 rpy = math::rad_to_deg(1.0) * math::rpy_from_quat(m.start.q_WB);
  e << YAML::Key << "start" << YAML::Value << YAML::BeginMap;
  key_vec(e, "position", m.start.p_WB);
  e << YAML::Key << "heading_deg" << YAML::Value << rpy.z();
  e << YAML::Key << "pitch_deg" << YAML::Value << rpy.y();
  e << YAML::Key << "roll_deg" << YAML::Value << rpy.x();
  key_vec(e, "velocity", m.start.v_B);
  key_vec(e, "angular_velocity_deg_s", math::rad_to_deg(1.0) * m.start.w_B);
  e << YAML::EndMap;

  e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const Obstacle& o : m.obstacles) obstacle(e, o);
  e << YAML::EndSeq;

  if (m.goal) {
    e << YAML::Key << "goal" << YAML::Value << YAML::BeginMap;
    if (m.goal->kind == model::Goal::Kind::kPoint) {
      key_vec(e, "point", m.goal->point);
      e << YAML::Key << "radius" << YAML::Value << m.goal->radius;
    } else {
      e << YAML::Key << "plane" << YAML::Value << YAML::BeginMap;
      key_vec(e, "point", m.goal->point);
      key_vec(e, "normal", m.goal->normal);
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }

  e << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "integrator" << YAML::Value << integrator_name(m.sensors.integrator);
  e << YAML::Key << "obstacle_range" << YAML::Value << m.sensors.obstacle_range;
  e << YAML::Key << "flow_model" << YAML::Value << m.sensors.flow->name() << YAML::EndMap;

  e << YAML::Key << "simulation" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "duration" << YAML::Value << m.sim.duration;
  e << YAML::Key << "dt" << YAML::Value << m.sim.dt;
  e << YAML::Key << "stop_on_contact" << YAML::Value << m.sim.stop_on_contact;
  e << YAML::Key << "limits" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "max_speed" << YAML::Value << m.sim.limits.max_speed;
  e << YAML::Key << "max_rate" << YAML::Value << m.sim.limits.max_rate;
  e << YAML::Key << "max_distance" << YAML::Value << m.sim.limits.max_distance;
  e << YAML::EndMap << YAML::EndMap;
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap << YAML::Key << "record_interval"
    << YAML::Value << m.sim.record_interval << YAML::EndMap;

  if (m.mission.enabled) {
    const control::SetPoints& sp = m.mission.initial;
    e << YAML::Key << "mission" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "speed" << YAML::Value << sp.speed;
    e << YAML::Key << "depth" << YAML::Value << sp.depth;
    e << YAML::Key << "bearing_deg" << YAML::Value << math::rad_to_deg(sp.bearing);
    e << YAML::Key << "pitch_deg" << YAML::Value << math::rad_to_deg(sp.pitch);
    e << YAML::Key << "control_rate_hz" << YAML::Value << m.mission.control_rate;
    const control::AvoidanceParams& a = m.mission.avoidance;
    e << YAML::Key << "avoidance" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "enabled" << YAML::Value << a.enabled;
    e << YAML::Key << "filter_tau" << YAML::Value << a.filter_tau;
    e << YAML::Key << "criterion" << YAML::Value << control::criterion_name(a.criterion);
    e << YAML::Key << "detector" << YAML::Value << control::detector_name(a.detector);
    e << YAML::Key << "estimator" << YAML::Value << control::estimator_name(a.estimator);
    e << YAML::Key << "difference_threshold_mv" << YAML::Value << 1e3 * a.difference_threshold;
    e << YAML::Key << "norm_threshold_mv" << YAML::Value << 1e3 * a.norm_threshold;
    e << YAML::Key << "reverse_speed" << YAML::Value << a.reverse_speed;
    e << YAML::Key << "bearing_tolerance_deg" << YAML::Value
      << math::rad_to_deg(a.bearing_tolerance);
    e << YAML::Key << "rate_tolerance" << YAML::Value << a.rate_tolerance;
    e << YAML::Key << "cruise_speed" << YAML::Value << a.cruise_speed;
    e << YAML::Key << "rearm_delay" << YAML::Value << a.rearm_delay;
    e << YAML::Key << "steering" << YAML::Value << control::steering_name(a.steering);
    e << YAML::Key << "rearm" << YAML::Value << control::rearm_name(a.rearm);
    e << YAML::Key << "settle_speed_tolerance" << YAML::Value << a.settle_speed_tolerance;
    if (a.resume_distance) e << YAML::Key << "resume_distance" << YAML::Value << *a.resume_distance;
    e << YAML::EndMap;
    {
      e << YAML::Key << "imu" << YAML::Value << YAML::BeginMap;
      for (const ImuChannelKey& key : kImuChannelKeys) {
        const control::ImuChannelNoise& c = m.mission.imu_noise.*key.channel;
        e << YAML::Key << key.key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
          << "bias" << YAML::Value << c.bias / key.to_si << YAML::Key << "stddev" << YAML::Value
          << c.stddev / key.to_si << YAML::EndMap;
      }
      e << YAML::Key << "seed" << YAML::Value << m.mission.imu_seed << YAML::EndMap;
    }
    if (!m.mission.changes.empty()) {
      e << YAML::Key << "changes" << YAML::Value << YAML::BeginSeq;
      for (const model::SetPointChange& c : m.mission.changes) {
        e << YAML::Flow << YAML::BeginMap << YAML::Key << "t" << YAML::Value << c.t;
        if (c.speed) e << YAML::Key << "speed" << YAML::Value << *c.speed;
        if (c.depth) e << YAML::Key << "depth" << YAML::Value << *c.depth;
        if (c.bearing)
          e << YAML::Key << "bearing_deg" << YAML::Value << math::rad_to_deg(*c.bearing);
        if (c.pitch) e << YAML::Key << "pitch_deg" << YAML::Value << math::rad_to_deg(*c.pitch);
        e << YAML::EndMap;
      }
      e << YAML::EndSeq;
    }
    e << YAML::EndMap;
  }
  if (!m.schedule.pieces.empty()) {
    e << YAML::Key << "schedule" << YAML::Value << YAML::BeginSeq;
    const char* keys[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    for (const control::SchedulePiece& p : m.schedule.pieces) {
      e << YAML::BeginMap << YAML::Key << "t" << YAML::Value << p.start;
      if (p.kind == control::SchedulePiece::Kind::kThrusters) {
        e << YAML::Key << "thrusters" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (Eigen::Index i = 0; i < p.forces.size(); ++i) e << p.forces[i];
        e << YAML::EndSeq;
      } else {
        for (int k = 0; k < 6; ++k) e << YAML::Key << keys[k] << YAML::Value << p.wrench[k];
      }
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace snookie::world
