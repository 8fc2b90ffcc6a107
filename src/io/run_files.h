// The files of a run directory: trajectory.csv and summary.json.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "model/model.h"
#include "sim/data.h"

namespace snookie::io {

// One row per recorded sample, a header row with units, SI throughout.
void write_trajectory_csv(const std::filesystem::path& file, const model::Model& m,
                          const sim::Data& d);

// Outcome and metrics of a finished run; wall_seconds is the time the run took. It names what
// made it: snookie's version and revision, and the SHA-256 of `resolved_world`, the text of
// the world.resolved.yaml written beside it.
nlohmann::json run_summary(const model::Model& m, const sim::Data& d, double wall_seconds,
                           const std::string& resolved_world);

void write_text(const std::filesystem::path& file, const std::string& text);

}  // namespace snookie::io
