#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include "command_support.h"
#include "commands.h"
#include "io/output_dir.h"
#include "io/run_files.h"
#include "sim/step.h"
#include "world/world_file.h"

namespace snookie::cli {

void add_run_options(CLI::App& app, RunOptions& o) {
  app.add_option("world", o.world, "World file (YAML)")->required();
  app.add_option("-o,--out", o.out_dir, "Run folder to write (default: out/<world name>)");
  app.add_option("--sensor-integrator", o.sensor_integrator,
                 "Thermistor integrator: fast, or paper (0.01 ms Euler steps); overrides the world")
      ->check(CLI::IsMember({"fast", "paper"}));
}

int run_command(const RunOptions& o) {
  namespace fs = std::filesystem;
  std::optional<model::Model> loaded = load_world_or_report(o.world);
  if (!loaded) return kUsageError;
  model::Model& m = *loaded;
  if (!o.sensor_integrator.empty()) {
    m.sensors.integrator = o.sensor_integrator == "paper" ? model::SensorSettings::Integrator::kPaper
                                                          : model::SensorSettings::Integrator::kFast;
  }
  const fs::path out = o.out_dir.empty() ? fs::path("out") / fs::path(o.world).stem() : fs::path(o.out_dir);
  const std::unique_ptr<io::OutputDir> staged = stage_output_or_report(out);
  if (!staged) return kUsageError;
  try {
    io::OutputDir& dir = *staged;
    spdlog::info("running {} for {} s at dt = {} s", o.world, m.sim.duration, m.sim.dt);
    sim::Data d = sim::make_data(m);
    const auto t0 = std::chrono::steady_clock::now();
    sim::run(m, d, [&](const sim::Data& s) {
      if (s.step_count % std::max(1L, std::lround(10.0 / m.sim.dt)) == 0) {
        spdlog::info("t = {:.0f} s  position ({:.3f}, {:.3f}, {:.3f}) m  speed {:.3f} m/s", s.t,
                     s.p_WB.x(), s.p_WB.y(), s.p_WB.z(), s.v_B.norm());
      }
    });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const nlohmann::json summary = io::run_summary(m, d, wall);
    io::write_trajectory_csv(dir.staging() / "trajectory.csv", m, d);
    io::write_text(dir.staging() / "world.resolved.yaml", world::resolved_world_yaml(m));
    io::write_text(dir.staging() / "summary.json", summary.dump(2) + "\n");
    dir.commit();
    if (d.first_contact) {
      spdlog::warn("collision with '{}' at t = {:.3f} s",
                   m.obstacles[static_cast<size_t>(d.first_contact->obstacle)].name,
                   d.first_contact->time);
    }
    spdlog::info("outcome {}: {:.1f} s simulated in {:.3f} s ({:.0f}x real time); wrote {}",
                 sim::outcome_name(d.outcome), d.t, wall, wall > 0 ? d.t / wall : 0.0,
                 out.string());
    if (d.outcome == sim::Outcome::kDiverged) {
      spdlog::error("{}", d.diverged_reason);
      return kDiverged;
    }
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

}  // namespace snookie::cli
