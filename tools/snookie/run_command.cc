#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>

#include "command_support.h"
#include "commands.h"
#include "io/output_dir.h"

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
    const FinishedRun r = simulate_into(m, o.world, staged->staging());
    staged->commit();
    return report_outcome(m, r, out);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

}  // namespace snookie::cli
