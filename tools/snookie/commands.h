// Subcommands of the `snookie` tool.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace snookie::cli {

// Exit status for bad input: a malformed world or vehicle file, bad options.
inline constexpr int kUsageError = 2;
// Exit status for a run whose simulation diverged.
inline constexpr int kDiverged = 3;

// `--set KEY=VALUE` (repeatable) into `sets`.
void add_overrides_option(CLI::App& app, std::vector<std::string>& sets);

struct RunOptions {
  std::string world;
  std::string out_dir;            // default: out/<world stem>
  std::string sensor_integrator;  // "", fast or paper: overrides the world's sensors.integrator
  bool render = false;            // images and a video into the run folder
  std::vector<std::string> set;   // KEY=VALUE overrides of world-file values
};
void add_run_options(CLI::App& app, RunOptions& o);
int run_command(const RunOptions& o);

struct InfoOptions {
  std::string world;
  bool json = false;
  std::vector<std::string> set;
};
void add_info_options(CLI::App& app, InfoOptions& o);
int info_command(const InfoOptions& o);

struct SensorOptions {
  bool json = false;
  std::vector<std::string> params;  // KEY=VALUE
};
void add_sensor_options(CLI::App& app, SensorOptions& o);
int sensor_command(const SensorOptions& o);

struct FigureOptions {
  std::string figure;  // fig7, fig8, fig9
  std::string world;   // fig9's world file
  std::string out_dir;
  bool paper_integrator = false;
  std::string flow = "mirror";   // fig7, fig8: the flow model shown beside the mirror model
  std::vector<std::string> set;  // fig9: KEY=VALUE overrides of the world
};
void add_figure_options(CLI::App& app, FigureOptions& o);
int figure_command(const FigureOptions& o);

struct FlowOptions {
  std::string world;  // whose vehicle
  bool json = false;
  std::string plots;  // folder for PNG plots
  bool hull = false;  // also the hull by the panel method
  CLI::App* compare = nullptr;
};
void add_flow_options(CLI::App& app, FlowOptions& o);
int flow_command(const FlowOptions& o);

struct RenderOptions {
  std::string run_dir;
  std::string image, video, dashboard, dashboard_video,
      path_plot;  // outputs; none: RUN_DIR/views.png
  int width = 1280, height = 720, samples = 4;
  double fps = 30, speedup = 1;
  std::string camera = "follow", color = "phase";
  double azimuth = -130, elevation = 31;  // perspective view direction [deg]
  bool quiet = false;
};
void add_render_options(CLI::App& app, RenderOptions& o);
int render_command(const RenderOptions& o);
// Writes views.png, path.png, dashboard.png and run.mp4 into a run folder (captioned `name`);
// throws on failure.
void render_run_folder(const std::filesystem::path& dir, const std::string& name, bool quiet);

struct BatchOptions {
  std::string spec, results;
  long runs = 0;  // 0: the spec's runs per point
  int jobs = 0;   // 0: the machine's cores
  bool resume = false, json = false;
  long point = 0, run_index = 0;  // replay: which run
  std::string out_dir;            // replay: its run folder
  CLI::App* run = nullptr;        // which of `batch run`, `report` and `replay` was given
  CLI::App* report = nullptr;
  CLI::App* replay = nullptr;
  CLI::App* export_ = nullptr;
  bool csv = false;
  std::string shard;                 // run: "I/N"
  std::vector<std::string> by;       // report: group by these drawn values
  int bins = 10;                     // report: bins of a numeric --by key
  std::vector<std::string> compare;  // report: two results files
  std::string plots;                 // report: a folder for its plots
  bool render = false;               // replay: pictures and video into its run folder
  std::vector<std::string> inputs;   // merge: the shards' files
  CLI::App* merge = nullptr;
};
void add_batch_options(CLI::App& app, BatchOptions& o);
int batch_command(const BatchOptions& o);

}  // namespace snookie::cli
