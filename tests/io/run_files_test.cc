#include "io/run_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/step.h"
#include "tests/support/temp_dir.h"
#include "world/world_file.h"

namespace snookie::io {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, sep)) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Snookie in open water for 0.2 s, or heading into a wall 3 cm ahead of its nose tip.
model::Model short_model(bool wall_ahead) {
  std::string yaml = R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], velocity: [0.3, 0, 0]}
simulation: {duration: 0.2, dt: 0.001, stop_on_contact: true}
output: {record_interval: 0.01}
schedule:
  - {t: 0, surge: 2}
)";
  // The hull's nose tip is L/2 = 0.37 m ahead of the centre of gravity.
  if (wall_ahead)
    yaml += "obstacles:\n  - {name: quay, type: wall, point: [0.40, 0, 0], normal: [-1, 0, 0]}\n";
  return world::load_world_string(yaml, "short.yaml", SNOOKIE_WORLDS_DIR);
}

class RunFilesTest : public testing::Test {
 protected:
  test::TempDir tmp_{"snookie-run-files-test"};
  const fs::path dir_ = tmp_.path();
};

TEST_F(RunFilesTest, TrajectoryHasOneRowPerSampleUnderAMatchingHeader) {
  const model::Model m = short_model(false);
  sim::Data d = sim::make_data(m);
  sim::run(m, d);
  // Samples at t = 0, 0.01, ..., 0.2.
  ASSERT_EQ(d.trajectory.size(), 21U);

  const fs::path file = dir_ / "trajectory.csv";
  write_trajectory_csv(file, m, d);
  const std::vector<std::string> lines = lines_of(file);
  ASSERT_EQ(lines.size(), 1 + d.trajectory.size());
  const std::vector<std::string> header = split(lines[0], ',');
  EXPECT_EQ(header.front(), "t_s");
  for (const std::string& name : header) EXPECT_FALSE(name.empty()) << lines[0];

  // One column per thruster, named after it, in vehicle-file order.
  const auto& thrusters = m.vehicle.params.thrusters;
  ASSERT_EQ(thrusters.size(), 6U);
  auto first = std::find(header.begin(), header.end(), "thrust_" + thrusters[0].name + "_N");
  ASSERT_NE(first, header.end()) << lines[0];
  for (size_t i = 0; i < thrusters.size(); ++i) {
    ASSERT_LT(first + static_cast<long>(i), header.end());
    EXPECT_EQ(*(first + static_cast<long>(i)), "thrust_" + thrusters[i].name + "_N");
  }
  const size_t thrust_col = static_cast<size_t>(first - header.begin());

  for (size_t r = 1; r < lines.size(); ++r) {
    const std::vector<std::string> cells = split(lines[r], ',');
    ASSERT_EQ(cells.size(), header.size()) << "row " << r << ": " << lines[r];
    for (const std::string& c : cells) {
      size_t used = 0;
      const double x = std::stod(c, &used);
      EXPECT_EQ(used, c.size()) << c;
      EXPECT_FALSE(std::isnan(x)) << c;  // (a distance to no obstacle at all is inf)
    }
    EXPECT_NEAR(std::stod(cells[0]), 0.01 * static_cast<double>(r - 1), 1e-6) << lines[r];
  }
  // A surge request of 2 N spreads over the four forward thrusters; the vertical ones idle.
  const std::vector<std::string> last = split(lines.back(), ',');
  double surge = 0;
  for (size_t i = 0; i < 4; ++i) surge += std::stod(last[thrust_col + i]);
  EXPECT_NEAR(surge, 2.0, 1e-5);
  EXPECT_NEAR(std::stod(last[thrust_col + 4]), 0.0, 1e-5);
  EXPECT_NEAR(std::stod(last[thrust_col + 5]), 0.0, 1e-5);
}

TEST_F(RunFilesTest, SummaryOfARunWithoutContact) {
  const model::Model m = short_model(false);
  sim::Data d = sim::make_data(m);
  sim::run(m, d);
  const nlohmann::json j = run_summary(m, d, 0.25, "");
  EXPECT_EQ(j.at("outcome"), "ok");
  EXPECT_TRUE(j.at("first_contact").is_null());
  EXPECT_EQ(j.at("contact_steps"), 0);
  EXPECT_NEAR(j.at("simulated_s").get<double>(), 0.2, 1e-9);
  EXPECT_EQ(j.at("steps"), 200);
  EXPECT_EQ(j.at("dt_s"), 0.001);
  EXPECT_EQ(j.at("wall_clock_s"), 0.25);
  EXPECT_NEAR(j.at("real_time_factor").get<double>(), 0.2 / 0.25, 1e-9);
  // About 0.3 m/s for 0.2 s.
  EXPECT_NEAR(j.at("distance_travelled_m").get<double>(), 0.06, 0.01);
  EXPECT_EQ(j.at("final").at("position_m").size(), 3U);
  EXPECT_NEAR(j.at("final").at("position_m")[0].get<double>(), d.p_WB.x(), 1e-12);
  EXPECT_FALSE(j.contains("diverged"));
  // FIPS 180-2's digest of the empty text, and this library's version.
  EXPECT_EQ(j.at("world_sha256"),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(j.at("snookie").at("version"), SNOOKIE_VERSION_STRING);
}

TEST_F(RunFilesTest, SummaryOfARunThatHitsAWall) {
  const model::Model m = short_model(true);
  sim::Data d = sim::make_data(m);
  sim::run(m, d);
  const nlohmann::json j = run_summary(m, d, 0.5, "abc");
  EXPECT_EQ(j.at("outcome"), "collision");
  const nlohmann::json& c = j.at("first_contact");
  ASSERT_TRUE(c.is_object()) << j.dump(2);
  EXPECT_EQ(c.at("obstacle"), "quay");
  // FIPS 180-2's example "abc".
  EXPECT_EQ(j.at("world_sha256"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // 3 cm at about 0.3 m/s: contact after about 0.1 s, and the run stops there.
  const double t = c.at("time_s").get<double>();
  EXPECT_GT(t, 0.05);
  EXPECT_LT(t, 0.15);
  EXPECT_NEAR(j.at("simulated_s").get<double>(), t, 1.5e-3);
  ASSERT_EQ(c.at("point_m").size(), 3U);
  EXPECT_NEAR(c.at("point_m")[0].get<double>(), 0.40, 1e-3);  // on the wall plane
  EXPECT_GE(c.at("depth_m").get<double>(), 0.0);
  EXPECT_GE(j.at("contact_steps").get<long>(), 1);
  EXPECT_NEAR(j.at("real_time_factor").get<double>(), j.at("simulated_s").get<double>() / 0.5,
              1e-12);
}

TEST_F(RunFilesTest, WriteTextFailsLoudlyAndCreatesNothing) {
  const fs::path file = dir_ / "no_such_folder" / "summary.json";
  EXPECT_THROW(write_text(file, "{}"), std::runtime_error);
  EXPECT_FALSE(fs::exists(file));
  write_text(dir_ / "ok.txt", "line\n");
  EXPECT_EQ(lines_of(dir_ / "ok.txt"), std::vector<std::string>{"line"});
}

}  // namespace
}  // namespace snookie::io
