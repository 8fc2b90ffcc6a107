#include "command_support.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "commands.h"
#include "snookie/error.h"

namespace snookie::cli {

std::vector<Override> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<Override> out;
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw Error("--set " + s, 0, 0, "", "expected KEY=VALUE, e.g. --set mission.speed=0.2");
    }
    out.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  return out;
}

std::optional<World> load_world_or_report(const std::string& world_file,
                                          const std::vector<std::string>& sets) {
  try {
    return World::load(world_file, parse_overrides(sets));
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return std::nullopt;
  }
}

std::optional<Simulation> simulation_or_report(const std::string& world_file,
                                               const std::vector<std::string>& sets,
                                               const SimulationOptions& options) {
  const std::optional<World> world = load_world_or_report(world_file, sets);
  if (!world) return std::nullopt;
  try {
    return Simulation(*world, options);
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return std::nullopt;
  }
}

std::unique_ptr<io::OutputDir> stage_output_or_report(const std::filesystem::path& out) {
  try {
    return std::make_unique<io::OutputDir>(out);
  } catch (const std::exception& e) {  // an -o that would replace a folder that is no run
    spdlog::error("{}", e.what());
    return nullptr;
  }
}

double run_logged(Simulation& s, const std::string& label) {
  spdlog::info("running {} for {} s at dt = {} s", label, s.duration(), s.dt());
  const auto t0 = std::chrono::steady_clock::now();
  while (!s.done()) {
    s.run_for(10);
    if (s.done()) break;
    const State st = s.state();
    const double speed = std::hypot(st.velocity[0], st.velocity[1], st.velocity[2]);
    spdlog::info("t = {:.0f} s  position ({:.3f}, {:.3f}, {:.3f}) m  speed {:.3f} m/s", st.time,
                 st.position[0], st.position[1], st.position[2], speed);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int report_outcome(const Simulation& s, double wall_seconds, const std::filesystem::path& out) {
  const Outcome& o = s.outcome();
  if (o.first_contact) {
    spdlog::warn("collision with '{}' at t = {:.3f} s", o.first_contact->obstacle,
                 o.first_contact->time);
  }
  spdlog::info("outcome {}: {:.1f} s simulated in {:.3f} s ({:.0f}x real time); wrote {}",
               result_name(o.result), o.time, wall_seconds,
               wall_seconds > 0 ? o.time / wall_seconds : 0.0, out.string());
  if (o.result == Result::kDiverged) {
    spdlog::error("{}", o.diverged_reason);
    return kDiverged;
  }
  return 0;
}

}  // namespace snookie::cli
