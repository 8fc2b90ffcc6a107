#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "command_support.h"
#include "commands.h"
#include "io/output_dir.h"
#include "snookie/simulation.h"

namespace snookie::cli {

void add_overrides_option(CLI::App& app, std::vector<std::string>& sets) {
  app.add_option("--set", sets,
                 "KEY=VALUE: set a world-file value, KEY as error messages print it "
                 "(mission.speed=0.2, obstacles[0].radius=0.1, vehicle.overrides.mass_kg=33); "
                 "repeatable")
      ->allow_extra_args(false);
}

void add_run_options(CLI::App& app, RunOptions& o) {
  app.add_option("world", o.world, "World file (YAML)")->required();
  app.add_option("-o,--out", o.out_dir, "Run folder to write (default: out/<world name>)");
  app.add_option("--sensor-integrator", o.sensor_integrator,
                 "Thermistor integrator: fast, or paper (0.01 ms Euler steps); the same as "
                 "--set sensors.integrator=...")
      ->check(CLI::IsMember({"fast", "paper"}));
  add_overrides_option(app, o.set);
#ifdef SNOOKIE_HAVE_RENDER
  app.add_flag("--render", o.render,
               "Also write views.png, path.png, dashboard.png and run.mp4 into the run folder");
#endif
}

// A client of the public API: the Simulation runs, the tool logs and writes the run folder.
int run_command(const RunOptions& o) {
  namespace fs = std::filesystem;
  // --sensor-integrator X is --set sensors.integrator=X, given last.
  std::vector<std::string> set = o.set;
  if (!o.sensor_integrator.empty()) set.push_back("sensors.integrator=" + o.sensor_integrator);
  std::optional<Simulation> simulation = simulation_or_report(o.world, set, {});
  if (!simulation) return kUsageError;
  Simulation& s = *simulation;
  const fs::path out =
      o.out_dir.empty() ? fs::path("out") / fs::path(o.world).stem() : fs::path(o.out_dir);
  const std::unique_ptr<io::OutputDir> staged = stage_output_or_report(out);
  if (!staged) return kUsageError;
  try {
    const double wall = run_logged(s, o.world);
    s.write_run_folder(staged->staging().string(), wall);
#ifdef SNOOKIE_HAVE_RENDER
    // Rendered before the folder is committed, so a failed render leaves no half-written run.
    if (o.render)
      render_run_folder(staged->staging(), fs::absolute(out / "").parent_path().filename().string(),
                        false);
#endif
    staged->commit();
    return report_outcome(s, wall, out);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

}  // namespace snookie::cli
