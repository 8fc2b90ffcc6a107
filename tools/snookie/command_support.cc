#include "command_support.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "commands.h"
#include "io/run_files.h"
#include "sim/step.h"
#include "world/world_file.h"

namespace snookie::cli {

std::optional<model::Model> load_world_or_report(const std::string& world_file) {
  try {
    return world::load_world(world_file);
  } catch (const world::InputError& e) {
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

void log_progress(const sim::Data& s) {
  spdlog::info("t = {:.0f} s  position ({:.3f}, {:.3f}, {:.3f}) m  speed {:.3f} m/s", s.t,
               s.p_WB.x(), s.p_WB.y(), s.p_WB.z(), s.v_B.norm());
}

nlohmann::json write_run_files(const model::Model& m, const sim::Data& d, double wall_seconds,
                               const std::filesystem::path& folder) {
  nlohmann::json summary = io::run_summary(m, d, wall_seconds);
  io::write_trajectory_csv(folder / "trajectory.csv", m, d);
  io::write_text(folder / "world.resolved.yaml", world::resolved_world_yaml(m));
  io::write_text(folder / "summary.json", summary.dump(2) + "\n");
  return summary;
}

FinishedRun simulate_into(const model::Model& m, const std::string& label,
                          const std::filesystem::path& folder) {
  spdlog::info("running {} for {} s at dt = {} s", label, m.sim.duration, m.sim.dt);
  FinishedRun r{sim::make_data(m), {}, 0};
  const long every = std::max(1L, std::lround(10.0 / m.sim.dt));  // log every 10 s
  const auto t0 = std::chrono::steady_clock::now();
  sim::run(m, r.data, [&](const sim::Data& s) {
    if (s.step_count % every == 0) log_progress(s);
  });
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.summary = write_run_files(m, r.data, r.wall_seconds, folder);
  return r;
}

int report_outcome(const model::Model& m, const FinishedRun& r, const std::filesystem::path& out) {
  return report_outcome(m, r.data, r.wall_seconds, out);
}

int report_outcome(const model::Model& m, const sim::Data& d, double wall_seconds,
                   const std::filesystem::path& out) {
  if (d.first_contact) {
    spdlog::warn("collision with '{}' at t = {:.3f} s",
                 m.obstacles[static_cast<size_t>(d.first_contact->obstacle)].name,
                 d.first_contact->time);
  }
  spdlog::info("outcome {}: {:.1f} s simulated in {:.3f} s ({:.0f}x real time); wrote {}",
               sim::outcome_name(d.outcome), d.t, wall_seconds,
               wall_seconds > 0 ? d.t / wall_seconds : 0.0, out.string());
  if (d.outcome == sim::Outcome::kDiverged) {
    spdlog::error("{}", d.diverged_reason);
    return kDiverged;
  }
  return 0;
}

}  // namespace snookie::cli
