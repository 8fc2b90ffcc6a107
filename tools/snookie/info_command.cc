#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "command_support.h"
#include "commands.h"

namespace snookie::cli {
namespace {

template <size_t R, size_t C>
nlohmann::json matrix(const std::array<std::array<double, C>, R>& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : m) rows.push_back(r);
  return rows;
}

// Rows Fx Fy Fz Mx My Mz, a column per thruster.
nlohmann::json thruster_matrix(const VehicleInfo& v) {
  nlohmann::json rows = nlohmann::json::array();
  for (size_t i = 0; i < 6; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (const Wrench& w : v.thruster_wrench) row.push_back(w[i]);
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json describe(const World& w) {
  const VehicleInfo v = w.vehicle();
  nlohmann::json j;
  j["world"] = w.file();
  j["vehicle_file"] = w.vehicle_file();
  j["mass_kg"] = v.mass;
  j["volume_m3"] = v.volume;
  j["inertia_kg_m2"] = matrix(v.inertia);
  j["lamb"] = {{"eccentricity", v.lamb.eccentricity},
               {"alpha0", v.lamb.alpha0},
               {"beta0", v.lamb.beta0},
               {"k1", v.lamb.k1},
               {"k2", v.lamb.k2},
               {"k_prime", v.lamb.k_prime}};
  j["added_mass"] = matrix(v.added_mass);
  j["virtual_mass"] = matrix(v.virtual_mass);
  j["drag"] = {{"c_forward", v.c_forward},
               {"c_side", v.c_side},
               {"area_forward_m2", v.area_forward},
               {"area_side_m2", v.area_side}};
  j["thrusters"] = v.thrusters;
  j["thruster_matrix"] = thruster_matrix(v);
  j["obstacles"] = w.obstacles().size();
  j["duration_s"] = w.duration();
  j["dt_s"] = w.dt();
  return j;
}

template <size_t R, size_t C>
void print_matrix(const char* title, const std::array<std::array<double, C>, R>& m) {
  fmt::print("{}\n", title);
  for (const auto& row : m) {
    fmt::print("  ");
    for (double x : row) fmt::print("{:10.4f}", x);
    fmt::print("\n");
  }
}

}  // namespace

void add_info_options(CLI::App& app, InfoOptions& o) {
  app.add_option("world", o.world, "World file (YAML)")->required();
  app.add_flag("--json", o.json, "Print JSON instead of text");
  add_overrides_option(app, o.set);
}

int info_command(const InfoOptions& o) {
  const std::optional<World> loaded = load_world_or_report(o.world, o.set);
  if (!loaded) return kUsageError;
  const World& w = *loaded;
  if (o.json) {
    std::cout << describe(w).dump(2) << "\n";
    return 0;
  }
  const VehicleInfo v = w.vehicle();
  fmt::print("world          {}\nvehicle        {} ({})\n", w.file(), v.name,
             w.vehicle_file().empty() ? "inline" : w.vehicle_file());
  fmt::print("mass           {:.4f} kg (volume {:.6f} m³)\n", v.mass, v.volume);
  fmt::print("inertia        Ixx {:.5f}  Iyy {:.5f}  Izz {:.5f} kg m²\n", v.inertia[0][0],
             v.inertia[1][1], v.inertia[2][2]);
  fmt::print("Lamb (b/a={:.4f}) e {:.6f}  alpha0 {:.6f}  beta0 {:.6f}\n", v.length / 2 / v.radius,
             v.lamb.eccentricity, v.lamb.alpha0, v.lamb.beta0);
  fmt::print("               k1 {:.6f}  k2 {:.6f}  k' {:.6f}\n", v.lamb.k1, v.lamb.k2,
             v.lamb.k_prime);
  print_matrix("added mass M_A (about G; kg, kg m, kg m²)", v.added_mass);
  print_matrix("virtual mass mu = M_RB + M_A", v.virtual_mass);
  fmt::print("drag           c_fd {:.3f} A_f {:.6f} m²   c_sd {:.3f} A_s {:.6f} m²\n", v.c_forward,
             v.area_forward, v.c_side, v.area_side);
  fmt::print("thrusters      {}\n", fmt::join(v.thrusters, " "));
  fmt::print("thruster matrix (rows Fx Fy Fz Mx My Mz per newton)\n");
  for (size_t i = 0; i < 6; ++i) {
    fmt::print("  ");
    for (const Wrench& t : v.thruster_wrench) fmt::print("{:10.4f}", t[i]);
    fmt::print("\n");
  }
  fmt::print("obstacles      {}\nsimulation     {} s at dt {} s\n", w.obstacles().size(),
             w.duration(), w.dt());
  return 0;
}

}  // namespace snookie::cli
