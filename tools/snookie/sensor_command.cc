// `snookie sensor`: the thermistor's static characteristic against flow speed.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "snookie/error.h"
#include "snookie/sensor.h"

namespace snookie::cli {
namespace {

constexpr double kKelvin = 273.15;
// The paper (§III) says I = 19 mA heats the bead to "about 70 °C" in still water.
constexpr double kPaperStillWaterCelsius = 70;

// Applies k=v pairs; returns false (after logging) for an unknown key or a bad number. The
// API checks the values.
bool apply_params(const std::vector<std::string>& pairs, Thermistor& p, double& t_inf) {
  double t0_c = p.T0 - kKelvin, t_inf_c = t_inf - kKelvin;
  const std::map<std::string, double*> keys{
      {"A", &p.A},          {"B", &p.B},   {"n", &p.n},     {"C", &p.C},
      {"beta", &p.beta},    {"R0", &p.R0}, {"T0_c", &t0_c}, {"current", &p.current},
      {"T_inf_c", &t_inf_c}};
  for (const std::string& kv : pairs) {
    const auto eq = kv.find('=');
    const std::string key = kv.substr(0, eq);
    const auto it = keys.find(key);
    if (eq == std::string::npos || it == keys.end()) {
      spdlog::error(
          "--param '{}': expected KEY=VALUE with KEY one of A, B, n, C, beta, R0, T0_c, "
          "current, T_inf_c",
          kv);
      return false;
    }
    char* end = nullptr;
    const std::string value = kv.substr(eq + 1);
    const double x = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(x)) {
      spdlog::error("--param '{}': expected a finite number after '='", kv);
      return false;
    }
    *it->second = x;
  }
  p.T0 = t0_c + kKelvin;
  t_inf = t_inf_c + kKelvin;
  return true;
}

}  // namespace

void add_sensor_options(CLI::App& app, SensorOptions& o) {
  app.add_flag("--json", o.json, "Print JSON instead of a table");
  app.add_option("--param", o.params,
                 "Override a thermistor constant, KEY=VALUE (A, B [W/K...], n, C [J/K], beta [K], "
                 "R0 [ohm], T0_c, current [A], T_inf_c water temperature [degC])");
}

int sensor_command(const SensorOptions& o) {
  Thermistor p;
  double t_inf = 20 + kKelvin;
  if (!apply_params(o.params, p, t_inf)) return kUsageError;
  const double speeds[] = {0, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0};
  nlohmann::json rows = nlohmann::json::array();
  SteadyState still;
  try {
    for (double v : speeds) {
      const SteadyState st = thermistor_steady_state(p, v, t_inf);
      if (v == 0) still = st;
      nlohmann::json r;
      r["speed_m_s"] = v;
      r["temperature_c"] = st.temperature - kKelvin;
      r["resistance_ohm"] = st.resistance;
      r["voltage_v"] = st.voltage;
      r["du_dv_v_per_m_s"] = v > 0 ? nlohmann::json(st.sensitivity) : nullptr;
      r["time_constant_s"] = st.time_constant;
      rows.push_back(r);
    }
  } catch (const Error& e) {
    const std::string key = e.key() == "water_temperature" ? "T_inf_c"
                            : e.key() == "T0"              ? "T0_c"
                                                           : e.key();
    spdlog::error("--param: key '{}': {}", key, e.message());
    return kUsageError;
  }
  const double T_still = still.temperature;
  nlohmann::json j;
  j["params"] = {{"A", p.A},
                 {"B", p.B},
                 {"n", p.n},
                 {"C", p.C},
                 {"beta", p.beta},
                 {"R0", p.R0},
                 {"T0_c", p.T0 - kKelvin},
                 {"current", p.current},
                 {"T_inf_c", t_inf - kKelvin}};
  j["still_water"] = {{"temperature_c", T_still - kKelvin},
                      {"voltage_v", still.voltage},
                      {"paper_claims_c", kPaperStillWaterCelsius}};
  j["table"] = rows;
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  fmt::print("{:>9} {:>9} {:>10} {:>9} {:>12} {:>8}\n", "v [m/s]", "T [°C]", "R [Ω]", "U [V]",
             "dU/dv [V·s/m]", "τ [ms]");
  for (const auto& r : rows) {
    const std::string dudv = r["du_dv_v_per_m_s"].is_null()
                                 ? "-"
                                 : fmt::format("{:.4f}", r["du_dv_v_per_m_s"].get<double>());
    fmt::print("{:9.3f} {:9.3f} {:10.3f} {:9.5f} {:>12} {:8.3f}\n", r["speed_m_s"].get<double>(),
               r["temperature_c"].get<double>(), r["resistance_ohm"].get<double>(),
               r["voltage_v"].get<double>(), dudv, 1e3 * r["time_constant_s"].get<double>());
  }
  fmt::print(
      "\nstill water (v = 0): T = {:.2f} °C, U = {:.4f} V. The paper (§III) says about {:.0f} °C;\n"
      "its stated parameters give the value above (see docs/sensors.md).\n",
      T_still - kKelvin, still.voltage, kPaperStillWaterCelsius);
  return 0;
}

}  // namespace snookie::cli
