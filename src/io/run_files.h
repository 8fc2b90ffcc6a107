// The files of a run directory: trajectory.csv and summary.json.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/model.h"
#include "sim/data.h"

namespace snookie::io {

// A column of trajectory.csv: its name (with its unit) and the significant digits it is
// written with (0: the time, six decimals).
struct TrajectoryColumn {
  std::string name;
  int digits = 9;
};

// The columns of trajectory.csv, in order: time, pose, velocities, per thruster its force, per
// sensor v_s, T, U and the tangent-plane distance, the avoidance phase (0 cruise, 1 reverse,
// 2 turn), per sensor the filtered voltage.
std::vector<TrajectoryColumn> trajectory_columns(const model::Model& m);

// One sample's values in the columns' order, into `out` (resized).
void trajectory_values(const model::Model& m, const sim::Sample& r, std::vector<double>& out);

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
