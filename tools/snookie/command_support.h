// What several subcommands do alike: load a world and stage an output folder, run a simulation
// with progress logs, and report failures the same way (a located message on stderr; the
// caller exits with kUsageError).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/output_dir.h"
#include "snookie/simulation.h"
#include "snookie/world.h"

namespace snookie::cli {

// `--set KEY=VALUE` arguments as overrides; throws Error for one without '='.
std::vector<Override> parse_overrides(const std::vector<std::string>& sets);

// The world of a world file with `--set` overrides, or nullopt after logging its Error.
std::optional<World> load_world_or_report(const std::string& world_file,
                                          const std::vector<std::string>& sets = {});

// A Simulation of a world file with `--set` overrides and `options`, or nullopt after logging
// the Error of the world or the options.
std::optional<Simulation> simulation_or_report(const std::string& world_file,
                                               const std::vector<std::string>& sets,
                                               const SimulationOptions& options);

// A staged output folder, or nullptr after logging why `out` may not be replaced.
std::unique_ptr<io::OutputDir> stage_output_or_report(const std::filesystem::path& out);

// Runs s to its end, logging the time, position and speed every 10 simulated seconds; returns
// the wall-clock seconds it took.
double run_logged(Simulation& s, const std::string& label);

// Logs the outcome of a run written to `out`; the exit status (kDiverged when it diverged).
int report_outcome(const Simulation& s, double wall_seconds, const std::filesystem::path& out);

}  // namespace snookie::cli
