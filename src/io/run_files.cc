#include "io/run_files.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <tuple>

#include "io/digest.h"
#include "snookie/version.h"

namespace snookie::io {

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
}

std::vector<TrajectoryColumn> trajectory_columns(const model::Model& m) {
  std::vector<TrajectoryColumn> c;
  c.push_back({"t_s", 0});
  for (const char* name : {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz", "roll_rad", "pitch_rad",
                           "yaw_rad", "u_m_s", "v_m_s", "w_m_s", "p_rad_s", "q_rad_s", "r_rad_s"})
    c.push_back({name, 9});
  for (const model::Thruster& t : m.vehicle.params.thrusters) {
    std::string name = "thrust_";
    c.push_back({name.append(t.name).append("_N"), 6});
  }
  for (const model::Sensor& x : m.vehicle.sensors) {
    for (const auto& [prefix, suffix, digits] :
         {std::tuple{"vs_", "_m_s", 9}, {"T_", "_K", 9}, {"U_", "_V", 10}, {"dplane_", "_m", 9}}) {
      // Voltages to 0.1 µV: wall signals are millivolts on a ~5 V baseline.
      std::string name = prefix;
      c.push_back({name.append(x.name).append(suffix), digits});
    }
  }
  c.push_back({"phase", 1});  // a number keeps every cell numeric
  for (const model::Sensor& x : m.vehicle.sensors) {
    std::string name = "Uhp_";
    c.push_back({name.append(x.name).append("_V"), 6});
  }
  return c;
}

void trajectory_values(const model::Model& m, const sim::Sample& r, std::vector<double>& out) {
  out.clear();
  out.insert(out.end(), {r.t, r.p_WB.x(), r.p_WB.y(), r.p_WB.z(), r.q_WB.w(), r.q_WB.x(),
                         r.q_WB.y(), r.q_WB.z(), r.rpy.x(), r.rpy.y(), r.rpy.z(), r.v_B.x(),
                         r.v_B.y(), r.v_B.z(), r.w_B.x(), r.w_B.y(), r.w_B.z()});
  out.insert(out.end(), r.thrust.begin(), r.thrust.end());
  const Eigen::Index n = static_cast<Eigen::Index>(m.vehicle.sensors.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    out.insert(out.end(), {r.sensor_speed[i], r.sensor_temperature[i], r.sensor_voltage[i],
                           r.sensor_plane_distance[i]});
  }
  out.push_back(static_cast<int>(r.phase));
  for (Eigen::Index i = 0; i < n; ++i)
    out.push_back(i < r.sensor_filtered.size() ? r.sensor_filtered[i] : 0.0);
}

void write_trajectory_csv(const std::filesystem::path& file, const model::Model& m,
                          const sim::Data& d) {
  const std::vector<TrajectoryColumn> columns = trajectory_columns(m);
  std::string s;
  for (const TrajectoryColumn& c : columns) s.append(s.empty() ? "" : ",").append(c.name);
  s += '\n';
  auto out = std::back_inserter(s);
  std::vector<double> values;
  for (const sim::Sample& r : d.trajectory) {
    trajectory_values(m, r, values);
    for (size_t i = 0; i < values.size(); ++i) {
      if (i > 0) s += ',';
      if (columns[i].digits == 0) {
        fmt::format_to(out, "{:.6f}", values[i]);
      } else {
        fmt::format_to(out, "{:.{}g}", values[i], columns[i].digits);
      }
    }
    s += '\n';
  }
  write_text(file, s);
}

nlohmann::json run_summary(const model::Model& m, const sim::Data& d, double wall_seconds,
                           const std::string& resolved_world) {
  using nlohmann::json;
  auto vec = [](const math::Vec3& v) { return json::array({v.x(), v.y(), v.z()}); };
  auto arr = [](const snookie::Vec3& v) { return json::array({v[0], v[1], v[2]}); };
  json j;
  j["outcome"] = result_name(d.outcome.result);
  if (d.outcome.first_contact) {
    const Contact& c = *d.outcome.first_contact;
    j["first_contact"] = {{"time_s", c.time},
                          {"obstacle", c.obstacle},
                          {"point_m", arr(c.point)},
                          {"depth_m", c.depth}};
  } else {
    j["first_contact"] = nullptr;
  }
  j["contact_steps"] = d.outcome.contact_steps;
  if (m.goal)
    j["goal_reached_s"] = d.outcome.goal_time ? json(*d.outcome.goal_time) : json(nullptr);
  if (d.outcome.result == Result::kDiverged) j["diverged"] = d.outcome.diverged_reason;
  j["simulated_s"] = d.t;
  j["steps"] = d.step_count;
  j["dt_s"] = m.sim.dt;
  j["distance_travelled_m"] = d.outcome.distance_travelled;
  j["max_speed_m_s"] = d.outcome.max_speed;
  j["final"] = {{"position_m", vec(d.p_WB)},
                {"rpy_rad", vec(math::rpy_from_quat(d.q_WB))},
                {"velocity_body_m_s", vec(d.v_B)}};
  if (m.mission.enabled && m.mission.avoidance.enabled) {
    json events = json::array();
    for (const AvoidanceEvent& e : d.outcome.events) {
      json ev = {
          {"time_s", e.time}, {"phase", phase_name(e.phase)}, {"position_m", arr(e.position)}};
      if (e.phase == Phase::kReverse) {  // a detection
        ev["estimated_direction"] = arr(e.estimated_direction);
        ev["true_direction"] = arr(e.true_direction);
        ev["angle_to_true_deg"] = math::rad_to_deg(e.angle_error);
        ev["desired_bearing_deg"] = math::rad_to_deg(e.desired_bearing);
        ev["obstacle_distance_m"] =
            std::isfinite(e.obstacle_distance) ? json(e.obstacle_distance) : json(nullptr);
      }
      events.push_back(ev);
    }
    j["avoidance"] = {
        {"events", events},
        {"stop_point_m", d.outcome.stop_point ? arr(*d.outcome.stop_point) : json(nullptr)},
        {"path_to_stop_m",
         d.outcome.stop_point ? json(d.outcome.path_detection_to_stop) : json(nullptr)},
        {"reverse_speed_m_s", m.mission.avoidance.reverse_speed}};
  }
  j["min_clearance_m"] =
      std::isfinite(d.outcome.min_clearance) ? json(d.outcome.min_clearance) : json(nullptr);
  j["wall_clock_s"] = wall_seconds;
  j["real_time_factor"] = wall_seconds > 0 ? d.t / wall_seconds : 0.0;
  j["snookie"] = {{"version", version()}, {"revision", revision()}};
  j["world_sha256"] = sha256_hex(resolved_world);
  return j;
}

}  // namespace snookie::io
