// A finished run read back from its folder: the model (world.resolved.yaml), the trajectory
// (trajectory.csv) and the summary (summary.json). What renderers and plots draw from.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/model.h"

namespace snookie::render {

// Numeric CSV with a header row.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;

  bool has(const std::string& name) const;
  // Throws std::runtime_error naming the column when it is absent.
  const std::vector<double>& column(const std::string& name) const;
  size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

// Throws std::runtime_error with file and line on a malformed table.
Table read_csv(const std::filesystem::path& file);

struct RunRecord {
  std::filesystem::path dir;
  std::string name;  // the folder's name
  model::Model model;
  Table trajectory;
  nlohmann::json summary;

  size_t samples() const { return trajectory.rows(); }
  math::Vec3 position(size_t i) const;
  math::Quat orientation(size_t i) const;
  double time(size_t i) const;
  int phase(size_t i) const;     // 0 cruise, 1 reverse, 2 turn
  double speed(size_t i) const;  // |v_B| [m/s]
  // The sample at or just before time t.
  size_t index_at(double t) const;
};

// Loads a run folder; throws Error for a broken world file, std::runtime_error for
// missing or malformed run files.
RunRecord load_run(const std::filesystem::path& dir);

}  // namespace snookie::render
