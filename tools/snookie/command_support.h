// What several subcommands do alike: load a world and stage an output folder, reporting
// failures the same way (a located message on stderr; the caller exits with kUsageError).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "io/output_dir.h"
#include "model/model.h"
#include "sim/data.h"

namespace snookie::cli {

// The model of a world file, or nullopt after logging its InputError.
std::optional<model::Model> load_world_or_report(const std::string& world_file);

// A staged output folder, or nullptr after logging why `out` may not be replaced.
std::unique_ptr<io::OutputDir> stage_output_or_report(const std::filesystem::path& out);

// A finished run and its summary.json content.
struct FinishedRun {
  sim::Data data;
  nlohmann::json summary;
  double wall_seconds = 0;
};

// Logs the time, position and speed of a run in progress.
void log_progress(const sim::Data& d);

// Writes trajectory.csv, world.resolved.yaml and summary.json of a finished run into `folder`;
// returns the summary.
nlohmann::json write_run_files(const model::Model& m, const sim::Data& d, double wall_seconds,
                               const std::filesystem::path& folder);

// Runs m to its end, logging progress, and writes its run files into `folder`.
FinishedRun simulate_into(const model::Model& m, const std::string& label,
                          const std::filesystem::path& folder);

// Logs the outcome of a run written to `out`; the exit status (kDiverged when it diverged).
int report_outcome(const model::Model& m, const sim::Data& d, double wall_seconds,
                   const std::filesystem::path& out);
int report_outcome(const model::Model& m, const FinishedRun& run, const std::filesystem::path& out);

}  // namespace snookie::cli
