// `snookie`: the command-line tool. Subcommands live in their own files.
#include <malloc.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.h"
#include "snookie/version.h"

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_st("snookie"));
  spdlog::set_pattern("[%l] %v");

  CLI::App app{"snookie: a simulator of the lateral-line underwater vehicle Snookie"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every subcommand");
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "Log warnings and errors only");
  app.set_version_flag(
      "--version", std::string("snookie ") + snookie::version() + " (" + snookie::revision() + ")");

  snookie::cli::RunOptions run_opts;
  CLI::App* run = app.add_subcommand("run", "Simulate a world file and write a run folder");
  snookie::cli::add_run_options(*run, run_opts);

  snookie::cli::InfoOptions info_opts;
  CLI::App* info = app.add_subcommand("info", "Validate a world file and print the resolved model");
  snookie::cli::add_info_options(*info, info_opts);

  snookie::cli::SensorOptions sensor_opts;
  CLI::App* sensor = app.add_subcommand("sensor", "Thermistor static characteristic against speed");
  snookie::cli::add_sensor_options(*sensor, sensor_opts);

  snookie::cli::FigureOptions figure_opts;
  CLI::App* figure =
      app.add_subcommand("figure", "Reproduce a figure of the paper (fig7, fig8, fig9)");
  snookie::cli::add_figure_options(*figure, figure_opts);

  snookie::cli::FlowOptions flow_opts;
  CLI::App* flow = app.add_subcommand("flow", "The nose's flow models side by side");
  snookie::cli::add_flow_options(*flow, flow_opts);

  snookie::cli::BatchOptions batch_opts;
  CLI::App* batch =
      app.add_subcommand("batch", "Evaluate over many worlds drawn from a field spec");
  snookie::cli::add_batch_options(*batch, batch_opts);

#ifdef SNOOKIE_HAVE_RENDER
  snookie::cli::RenderOptions render_opts;
  CLI::App* render =
      app.add_subcommand("render", "Images, videos and the dashboard of a run folder");
  snookie::cli::add_render_options(*render, render_opts);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : snookie::cli::kUsageError;
  }
  if (quiet) spdlog::set_level(spdlog::level::warn);
  // The commands report bad input themselves; anything else that escapes is a fault of the
  // program, said as such with exit status 1 rather than an abort.
  try {
    if (*run) return snookie::cli::run_command(run_opts);
    if (*info) return snookie::cli::info_command(info_opts);
    if (*sensor) return snookie::cli::sensor_command(sensor_opts);
    if (*figure) return snookie::cli::figure_command(figure_opts);
    if (*batch) return snookie::cli::batch_command(batch_opts);
    if (*flow) return snookie::cli::flow_command(flow_opts);
#ifdef SNOOKIE_HAVE_RENDER
    if (*render) return snookie::cli::render_command(render_opts);
#endif
  } catch (const std::exception& e) {
    spdlog::error("internal error: {}", e.what());
    return 1;
  }
  return snookie::cli::kUsageError;
}
