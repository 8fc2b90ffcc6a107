#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "command_support.h"
#include "commands.h"
#include "world/world_file.h"

namespace snookie::cli {
namespace {

nlohmann::json matrix(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json describe(const model::Model& m) {
  const model::Vehicle& v = m.vehicle;
  nlohmann::json j;
  j["world"] = m.world_file.string();
  j["vehicle_file"] = m.vehicle_file.string();
  j["mass_kg"] = v.mass;
  j["volume_m3"] = v.volume;
  j["inertia_kg_m2"] = matrix(v.inertia);
  j["lamb"] = {{"eccentricity", v.lamb.eccentricity}, {"alpha0", v.lamb.alpha0},
               {"beta0", v.lamb.beta0}, {"k1", v.lamb.k1}, {"k2", v.lamb.k2},
               {"k_prime", v.lamb.k_prime}};
  j["added_mass"] = matrix(v.added_mass);
  j["virtual_mass"] = matrix(v.mu);
  j["drag"] = {{"c_forward", v.drag.c_forward}, {"c_side", v.drag.c_side},
               {"area_forward_m2", v.drag.area_forward}, {"area_side_m2", v.drag.area_side}};
  nlohmann::json names = nlohmann::json::array();
  for (const auto& t : v.params.thrusters) names.push_back(t.name);
  j["thrusters"] = names;
  j["thruster_matrix"] = matrix(v.thruster_matrix);
  j["obstacles"] = m.obstacles.size();
  j["duration_s"] = m.sim.duration;
  j["dt_s"] = m.sim.dt;
  return j;
}

void print_matrix(const char* title, const Eigen::MatrixXd& m) {
  fmt::print("{}\n", title);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    fmt::print("  ");
    for (Eigen::Index j = 0; j < m.cols(); ++j) fmt::print("{:10.4f}", m(i, j));
    fmt::print("\n");
  }
}

}  // namespace

void add_info_options(CLI::App& app, InfoOptions& o) {
  app.add_option("world", o.world, "World file (YAML)")->required();
  app.add_flag("--json", o.json, "Print JSON instead of text");
}

int info_command(const InfoOptions& o) {
  const std::optional<model::Model> loaded = load_world_or_report(o.world);
  if (!loaded) return kUsageError;
  const model::Model& m = *loaded;
  if (o.json) {
    std::cout << describe(m).dump(2) << "\n";
    return 0;
  }
  const model::Vehicle& v = m.vehicle;
  fmt::print("world          {}\nvehicle        {} ({})\n", m.world_file.string(), v.params.name,
             m.vehicle_file.string());
  fmt::print("mass           {:.4f} kg (volume {:.6f} m³)\n", v.mass, v.volume);
  fmt::print("inertia        Ixx {:.5f}  Iyy {:.5f}  Izz {:.5f} kg m²\n", v.inertia(0, 0),
             v.inertia(1, 1), v.inertia(2, 2));
  fmt::print("Lamb (b/a={:.4f}) e {:.6f}  alpha0 {:.6f}  beta0 {:.6f}\n",
             v.params.length / 2 / v.params.radius, v.lamb.eccentricity, v.lamb.alpha0,
             v.lamb.beta0);
  fmt::print("               k1 {:.6f}  k2 {:.6f}  k' {:.6f}\n", v.lamb.k1, v.lamb.k2,
             v.lamb.k_prime);
  print_matrix("added mass M_A (about G; kg, kg m, kg m²)", v.added_mass);
  print_matrix("virtual mass mu = M_RB + M_A", v.mu);
  fmt::print("drag           c_fd {:.3f} A_f {:.6f} m²   c_sd {:.3f} A_s {:.6f} m²\n",
             v.drag.c_forward, v.drag.area_forward, v.drag.c_side, v.drag.area_side);
  fmt::print("thrusters      ");
  for (const auto& t : v.params.thrusters) fmt::print("{} ", t.name);
  fmt::print("\n");
  print_matrix("thruster matrix (rows Fx Fy Fz Mx My Mz per newton)", v.thruster_matrix);
  fmt::print("obstacles      {}\nsimulation     {} s at dt {} s\n", m.obstacles.size(),
             m.sim.duration, m.sim.dt);
  return 0;
}

}  // namespace snookie::cli
