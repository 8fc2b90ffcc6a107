#include "run_record.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "world/world_file.h"

namespace snookie::render {

bool Table::has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& Table::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::runtime_error("trajectory has no column '" + name + "'");
  return columns[static_cast<size_t>(it - names.begin())];
}

Table read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read '" + file.string() + "'");
  Table t;
  std::string line;
  if (!std::getline(in, line) || line.empty()) {
    throw std::runtime_error(file.string() + ":1: expected a header row");
  }
  {
    std::istringstream header(line);
    for (std::string name; std::getline(header, name, ',');) t.names.push_back(name);
  }
  t.columns.resize(t.names.size());
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    size_t col = 0, pos = 0;
    while (pos <= line.size()) {
      const size_t end = std::min(line.find(',', pos), line.size());
      if (col >= t.names.size()) {
        throw std::runtime_error(file.string() + ":" + std::to_string(line_no) +
                                 ": more cells than the header's " +
                                 std::to_string(t.names.size()));
      }
      const std::string cell = line.substr(pos, end - pos);
      char* stop = nullptr;
      const double v = std::strtod(cell.c_str(), &stop);
      if (cell.empty() || *stop != '\0') {
        throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": column '" +
                                 t.names[col] + "': expected a number, got '" + cell + "'");
      }
      t.columns[col++].push_back(v);
      pos = end + 1;
    }
    if (col != t.names.size()) {
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": " +
                               std::to_string(col) + " cells, the header has " +
                               std::to_string(t.names.size()));
    }
  }
  return t;
}

math::Vec3 RunRecord::position(size_t i) const {
  return {trajectory.column("x_m")[i], trajectory.column("y_m")[i], trajectory.column("z_m")[i]};
}

math::Quat RunRecord::orientation(size_t i) const {
  return math::Quat(trajectory.column("qw")[i], trajectory.column("qx")[i],
                    trajectory.column("qy")[i], trajectory.column("qz")[i])
      .normalized();
}

double RunRecord::time(size_t i) const { return trajectory.column("t_s")[i]; }

int RunRecord::phase(size_t i) const {
  return trajectory.has("phase") ? static_cast<int>(std::lround(trajectory.column("phase")[i])) : 0;
}

double RunRecord::speed(size_t i) const {
  return math::Vec3(trajectory.column("u_m_s")[i], trajectory.column("v_m_s")[i],
                    trajectory.column("w_m_s")[i])
      .norm();
}

size_t RunRecord::index_at(double t) const {
  const std::vector<double>& ts = trajectory.column("t_s");
  const auto it = std::upper_bound(ts.begin(), ts.end(), t + 1e-9);
  return it == ts.begin() ? 0 : static_cast<size_t>(it - ts.begin()) - 1;
}

RunRecord load_run(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw std::runtime_error("'" + dir.string() +
                             "' is not a run folder (expected the folder `snookie run` wrote)");
  }
  for (const char* f : {"world.resolved.yaml", "trajectory.csv", "summary.json"}) {
    if (!std::filesystem::is_regular_file(dir / f)) {
      throw std::runtime_error("run folder '" + dir.string() + "' has no " + f);
    }
  }
  RunRecord r;
  r.dir = dir;
  // "out/fig9/" and "out/fig9" are both named "fig9".
  r.name = std::filesystem::absolute(dir / "").lexically_normal().parent_path().filename().string();
  r.model = world::load_world(dir / "world.resolved.yaml");
  r.trajectory = read_csv(dir / "trajectory.csv");
  for (const char* c :
       {"t_s", "x_m", "y_m", "z_m", "qw", "qx", "qy", "qz", "u_m_s", "v_m_s", "w_m_s"}) {
    r.trajectory.column(c);  // throws naming the missing column
  }
  if (r.samples() == 0)
    throw std::runtime_error("'" + (dir / "trajectory.csv").string() + "' has no samples");
  std::ifstream in(dir / "summary.json");
  try {
    r.summary = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("'" + (dir / "summary.json").string() + "': " + e.what());
  }
  return r;
}

}  // namespace snookie::render
