#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "api/access.h"
#include "command_support.h"
#include "commands.h"
#include "io/output_dir.h"
#include "snookie/error.h"
#include "snookie/simulation.h"

namespace snookie::cli {

void add_run_options(CLI::App& app, RunOptions& o) {
  app.add_option("world", o.world, "World file (YAML)")->required();
  app.add_option("-o,--out", o.out_dir, "Run folder to write (default: out/<world name>)");
  app.add_option("--sensor-integrator", o.sensor_integrator,
                 "Thermistor integrator: fast, or paper (0.01 ms Euler steps); overrides the world")
      ->check(CLI::IsMember({"fast", "paper"}));
#ifdef SNOOKIE_HAVE_RENDER
  app.add_flag("--render", o.render,
               "Also write views.png, path.png, dashboard.png and run.mp4 into the run folder");
#endif
}

// A client of the public API: the Simulation runs, the tool logs and writes the run folder.
int run_command(const RunOptions& o) {
  namespace fs = std::filesystem;
  std::optional<Simulation> simulation;
  try {
    SimulationOptions options;
    if (!o.sensor_integrator.empty()) {
      options.sensor_integrator =
          o.sensor_integrator == "paper" ? SensorIntegrator::kPaper : SensorIntegrator::kFast;
    }
    simulation.emplace(World::load(o.world), options);
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return kUsageError;
  }
  Simulation& s = *simulation;
  const model::Model& m = Access::model(s);
  const sim::Data& d = Access::data(s);
  const fs::path out = o.out_dir.empty() ? fs::path("out") / fs::path(o.world).stem() : fs::path(o.out_dir);
  const std::unique_ptr<io::OutputDir> staged = stage_output_or_report(out);
  if (!staged) return kUsageError;
  try {
    spdlog::info("running {} for {} s at dt = {} s", o.world, s.duration(), s.dt());
    const auto t0 = std::chrono::steady_clock::now();
    while (!s.done()) {
      s.run_for(10);
      if (!s.done()) log_progress(d);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_run_files(m, d, wall, staged->staging());
#ifdef SNOOKIE_HAVE_RENDER
    // Rendered before the folder is committed, so a failed render leaves no half-written run.
    if (o.render) render_run_folder(staged->staging(), fs::absolute(out / "").parent_path().filename().string(), false);
#endif
    staged->commit();
    return report_outcome(m, d, wall, out);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

}  // namespace snookie::cli
