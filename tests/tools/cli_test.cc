// The `snookie` command-line program, run as a separate process: exit statuses, messages on
// stderr, and what it leaves on disk.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/temp_dir.h"
#include "tests/support/video_probe.h"
#include "world/world_file.h"

namespace snookie::cli {
namespace {

namespace fs = std::filesystem;

const fs::path kWorlds = SNOOKIE_WORLDS_DIR;
const fs::path kCorpus = fs::path(SNOOKIE_TEST_DATA_DIR) / "malformed";

struct Result {
  int status = -1;  // exit status; -1 when killed by a signal
  std::string out, err;
};

std::string read(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// 1-based line and column of the first occurrence of `token` in `text`.
std::pair<int, int> position_of(const std::string& text, const std::string& token) {
  const size_t at = text.find(token);
  EXPECT_NE(at, std::string::npos) << token;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const size_t line_start = text.rfind('\n', at);
  const int column = static_cast<int>(line_start == std::string::npos ? at + 1 : at - line_start);
  return {line, column};
}

class CliTest : public testing::Test {
 protected:
  test::TempDir tmp_{"snookie-cli-test"};

  // Runs `snookie <args>` (args already quoted) with stdout and stderr captured in files, and
  // with `env` put before the command: variables ("NAME=value ...", quoted), or a shell prefix
  // such as "cd DIR &&".
  Result snookie(const std::string& args, const std::string& env = "") const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = env + " " + quote(SNOOKIE_CLI) + " " + args + " >" +
                            quote(out.string()) + " 2>" + quote(err.string()) + " </dev/null";
    const int raw = std::system(cmd.c_str());
    Result r;
    if (raw != -1 && WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
    r.out = read(out);
    r.err = read(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  fs::path write_world(const std::string& name, const std::string& text) const {
    const fs::path file = dir_ / name;
    std::ofstream(file) << text;
    return file;
  }

  // Whether dir_ holds a staging folder (".<name>.staging-<pid>") of any target.
  bool has_staging_folder() const {
    for (const auto& e : fs::directory_iterator(dir_)) {
      if (e.path().filename().string().find(".staging-") != std::string::npos) return true;
    }
    return false;
  }

  std::string vehicle_line() const {
    return "vehicle: {file: " + (kWorlds / "vehicles" / "snookie.yaml").string() + "}\n";
  }

  const fs::path dir_ = tmp_.path();
};

TEST_F(CliTest, MalformedWorldExitsTwoNamesFileLineAndKeyAndWritesNothing) {
  const std::string text = vehicle_line() +
                           "obstacles:\n"
                           "  - {name: wall, type: wall, point: [2, 0, 0], normal: [-1, 0, 0]}\n"
                           "  - name: ball\n"
                           "    type: sphere\n"
                           "    center: [3, 0, -2]\n"
                           "    radius: -0.5\n";
  const fs::path world = write_world("bad.yaml", text);
  const fs::path out = dir_ / "run";
  const Result r = snookie("run " + quote(world.string()) + " -o " + quote(out.string()));
  EXPECT_EQ(r.status, 2) << r.err;
  const auto [line, column] = position_of(text, "-0.5");
  EXPECT_NE(r.err.find(world.string() + ":" + std::to_string(line) + ":" + std::to_string(column)),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("obstacles[1].radius"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("positive"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(has_staging_folder());
}

TEST_F(CliTest, MalformedWorldLeavesAPreviousRunUntouched) {
  const fs::path out = dir_ / "run";
  fs::create_directory(out);
  std::ofstream(out / "summary.json") << "{\"outcome\": \"ok\"}\n";
  const fs::path world = write_world("bad.yaml", vehicle_line() + "simulation: {dt: 0.5}\n");
  const Result r = snookie("run " + quote(world.string()) + " -o " + quote(out.string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("simulation.dt"), std::string::npos) << r.err;
  EXPECT_EQ(read(out / "summary.json"), "{\"outcome\": \"ok\"}\n");
  EXPECT_FALSE(has_staging_folder());
}

// tests/world/malformed_test.cc checks every message of the corpus; here every fourth file (a
// process each) goes through the program, and every one that names a vehicle file.
TEST_F(CliTest, CorpusFilesExitTwoAndWriteNothing) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kCorpus)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 20U);
  const fs::path out = dir_ / "out";
  for (size_t i = 0; i < files.size(); ++i) {
    const fs::path& f = files[i];
    if (i % 4 != 0 && read(f).find("# file:") == std::string::npos) continue;
    const Result r = snookie("-q run " + quote(f.string()) + " -o " + quote(out.string()));
    EXPECT_EQ(r.status, 2) << f << "\n" << r.err;
    // The message names the world file or, for an error inside it, the vehicle file.
    EXPECT_TRUE(r.err.find(f.string()) != std::string::npos ||
                r.err.find("vehicles/") != std::string::npos)
        << f << "\n"
        << r.err;
    EXPECT_FALSE(fs::exists(out)) << f;
  }
  EXPECT_FALSE(has_staging_folder());
}

TEST_F(CliTest, MissingWorldFileExitsTwo) {
  const fs::path world = dir_ / "no_such_world.yaml";
  const Result r = snookie("run " + quote(world.string()) + " -o " + quote((dir_ / "o").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(world.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  EXPECT_EQ(snookie("info " + quote(world.string())).status, 2);
}

// A spec named without a directory (run from the folder it is in) runs like any other.
TEST_F(CliTest, BatchRunOfASpecInTheWorkingDirectory) {
  write_world("walls.yaml", "base: " + (kWorlds / "fig9_wall45.yaml").string() +
                                "\nruns_per_point: 2\nvary:\n  mission.speed: {uniform: [0.08, "
                                "0.12]}\n");
  const Result run =
      snookie("-q batch run walls.yaml -o walls.sqlite", "cd " + quote(dir_.string()) + " &&");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(fs::exists(dir_ / "walls.sqlite"));
}

// A generated field: each run's piles are placed again by replay from the results file's spec
// and seed alone, the drawn speed has a REAL column of its own, and a region too full for its
// count fails at its generator before any results file is written.
TEST_F(CliTest, BatchRunOfAGeneratedForestReplaysEachRun) {
  const std::string world =
      "world:\n  vehicle: {file: " + (kWorlds / "vehicles" / "snookie.yaml").string() +
      "}\n  start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}\n"
      "  mission: {speed: 0.1, depth: 2, avoidance: {criterion: norm}}\n"
      "  simulation: {duration: 8, dt: 0.002}\n";
  const fs::path spec = write_world(
      "forest.yaml",
      world +
          "seed: 9\nruns_per_point: 4\nvary:\n  mission.speed: {uniform: [0.08, 0.12]}\n"
          "generate:\n  - {type: cylinders, count: 12, radius: {uniform: [0.05, 0.1]},"
          " region: {min: [0.4, -1, -3], max: [1.6, 1, -1]}, spacing: 0.1}\n");
  const fs::path results = dir_ / "forest.sqlite";
  const Result run =
      snookie("-q batch run " + quote(spec.string()) + " -o " + quote(results.string()));
  ASSERT_EQ(run.status, 0) << run.err;
  for (int r = 0; r < 4; ++r) {
    const Result replay =
        snookie("batch replay " + quote(results.string()) + " 0 " + std::to_string(r));
    EXPECT_EQ(replay.status, 0) << replay.err;
    EXPECT_NE(replay.out.find("as recorded"), std::string::npos) << replay.out;
  }
  const fs::path query =
      write_world("query.py",
                  "import sqlite3, sys\n"
                  "c = sqlite3.connect(sys.argv[1])\n"
                  "print(c.execute('SELECT count(*), min(typeof(\"mission.speed\")), "
                  "min(\"mission.speed\") >= 0.08 FROM runs').fetchone())\n");
  FILE* p =
      ::popen(("python3 " + quote(query.string()) + " " + quote(results.string())).c_str(), "r");
  ASSERT_NE(p, nullptr);
  char line[256] = {0};
  ASSERT_NE(std::fgets(line, sizeof line, p), nullptr);
  ::pclose(p);
  EXPECT_STREQ(line, "(4, 'real', 1)\n");

  // Grouped by the drawn speed (four values: a group each), and a batch compared with itself:
  // every pair concordant, McNemar's p = 1. A key no run drew exits 2.
  const Result by =
      snookie("batch report " + quote(results.string()) + " --by mission.speed --json");
  ASSERT_EQ(by.status, 0) << by.err;
  EXPECT_EQ(nlohmann::json::parse(by.out).size(), 4u);
  EXPECT_EQ(snookie("batch report " + quote(results.string()) + " --by colour").status, 2);
  const Result same = snookie("batch report --compare " + quote(results.string()) + " " +
                              quote(results.string()) + " --json");
  ASSERT_EQ(same.status, 0) << same.err;
  const nlohmann::json all = nlohmann::json::parse(same.out).at("all");
  EXPECT_EQ(all.at("pairs"), 4);
  EXPECT_EQ(all.at("only_a_succeeds"), 0);
  EXPECT_DOUBLE_EQ(all.at("mcnemar_exact_p").get<double>(), 1.0);

  // Plots: a PNG of each, the rate against the drawn speed (its first numeric key).
  const fs::path plots = dir_ / "plots";
  const Result plotted = snookie("-q batch report " + quote(results.string()) +
                                 " --by mission.speed --plots " + quote(plots.string()));
  ASSERT_EQ(plotted.status, 0) << plotted.err;
  for (const char* png : {"success_rate.png", "failures.png"}) {
    const std::string bytes = read(plots / png);
    ASSERT_GT(bytes.size(), 8u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }
  // --render needs the folder to put the video in.
  const Result no_dir = snookie("batch replay " + quote(results.string()) + " 0 0 --render");
  EXPECT_EQ(no_dir.status, 2);
  EXPECT_NE(no_dir.err.find("expected -o DIR too"), std::string::npos) << no_dir.err;

  const fs::path full = write_world(
      "full.yaml", world +
                       "generate:\n  - {type: spheres, count: 100, radius: 0.2, spacing: 0.1,\n"
                       "     region: {min: [0.5, -1, -3], max: [2, 1, -1]}}\n");
  const Result crowded = snookie("batch run " + quote(full.string()) + " -o " +
                                 quote((dir_ / "full.sqlite").string()));
  EXPECT_EQ(crowded.status, 2);
  EXPECT_NE(crowded.err.find(full.string() + ":7:"), std::string::npos) << crowded.err;
  EXPECT_NE(crowded.err.find("key 'generate[0]'"), std::string::npos) << crowded.err;
  EXPECT_NE(crowded.err.find("too full"), std::string::npos) << crowded.err;
  EXPECT_FALSE(fs::exists(dir_ / "full.sqlite"));
}

// `snookie batch`: a malformed spec exits 2 naming its line and key and writes no results
// file; the wall-incidence example's report has a row per grid point whose outcomes add up to
// its runs, with the head-on wall under the paper's criterion the one collision (docs/control.md).
TEST_F(CliTest, BatchRunRefusesABadSpecAndReportsTheWallIncidenceField) {
  const fs::path bad = write_world("bad.yaml", "base: " + (kWorlds / "fig9_wall45.yaml").string() +
                                                   "\nvary:\n  mission.speed: {uniform: [1, 0]}\n");
  const Result r =
      snookie("batch run " + quote(bad.string()) + " -o " + quote((dir_ / "bad.sqlite").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad.string() + ":3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("key 'vary.mission.speed.uniform'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad.sqlite"));

  const fs::path results = dir_ / "walls.sqlite";
  ASSERT_EQ(snookie("-q batch run " + quote((kWorlds / "fields" / "wall_incidence.yaml").string()) +
                    " -o " + quote(results.string()))
                .status,
            0);
  const Result report = snookie("batch report " + quote(results.string()) + " --json");
  ASSERT_EQ(report.status, 0) << report.err;
  const nlohmann::json j = nlohmann::json::parse(report.out);
  ASSERT_EQ(j.size(), 18u);  // 9 incidences by 2 criteria
  long collisions = 0;
  for (const nlohmann::json& g : j) {
    long sum = 0;
    for (const auto& [outcome, n] : g.at("outcomes").items()) sum += n.get<long>();
    EXPECT_EQ(sum, g.at("runs").get<long>());
    collisions += g.at("outcomes").value("collision", 0L);
  }
  EXPECT_EQ(collisions, 1);
  EXPECT_EQ(j[0].at("grid").at("mission.avoidance.criterion"), "both");
  EXPECT_EQ(j[0].at("outcomes").value("collision", 0L), 1);

  // Replay rebuilds a run from the results file alone and gets its row again; a row that the
  // run does not give back is reported.
  const fs::path run_dir = dir_ / "replayed";
  const Result replay =
      snookie("batch replay " + quote(results.string()) + " 0 0 -o " + quote(run_dir.string()));
  ASSERT_EQ(replay.status, 0) << replay.err;
  EXPECT_EQ(replay.out, "point 0 run 0: collision, as recorded\n");
  EXPECT_EQ(nlohmann::json::parse(read(run_dir / "summary.json")).at("outcome"), "collision");
  for (int p = 1; p < 18; ++p) {
    EXPECT_EQ(
        snookie("batch replay " + quote(results.string()) + " " + std::to_string(p) + " 0").status,
        0)
        << p;
  }
  ASSERT_EQ(std::system(("python3 -c \"import sqlite3; c = sqlite3.connect('" + results.string() +
                         "'); c.execute('UPDATE runs SET min_clearance = 1 WHERE point = 3'); "
                         "c.commit()\"")
                            .c_str()),
            0);
  const Result tampered = snookie("batch replay " + quote(results.string()) + " 3 0");
  EXPECT_EQ(tampered.status, 1);
  EXPECT_NE(tampered.err.find("differs from its row"), std::string::npos) << tampered.err;
  EXPECT_EQ(snookie("batch replay " + quote(results.string()) + " 0 9").status, 2);

  // Export: a header and a row per run, each with the header's number of fields (the drawn
  // normal is a list, quoted).
  const Result csv = snookie("batch export " + quote(results.string()) + " --csv");
  ASSERT_EQ(csv.status, 0) << csv.err;
  std::istringstream lines(csv.out);
  std::string header, line;
  ASSERT_TRUE(std::getline(lines, header));
  EXPECT_EQ(header.rfind("point,run,seed,outcome,", 0), 0u) << header;
  EXPECT_NE(header.find(",obstacles[0].normal,mission.avoidance.criterion"), std::string::npos);
  int rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    EXPECT_NE(line.find(",\"[-"), std::string::npos) << line;  // the quoted normal
  }
  EXPECT_EQ(rows, 18);
  EXPECT_EQ(csv.out.find("0,0,"), header.size() + 1);
}

// The world's meshes are read by the snookie-mesh-import of this build; one named by
// SNOOKIE_MESH_IMPORTER that cannot be run is an input error naming the mesh, the program and
// the variable.
TEST_F(CliTest, AMeshImporterThatCannotBeStartedExitsTwoNamingIt) {
  const std::string world = quote((kWorlds / "tank.yaml").string());
  EXPECT_EQ(snookie("info " + world).status, 0);
  const Result r =
      snookie("info " + world, "SNOOKIE_MESH_IMPORTER=" + quote((dir_ / "no-importer").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("tank.obj: cannot start the mesh importer " +
                       (dir_ / "no-importer").string() + ": No such file or directory"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("SNOOKIE_MESH_IMPORTER"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(CliTest, InfoPrintsTheModelAsJson) {
  const Result r = snookie("info " + quote((kWorlds / "open_water.yaml").string()) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // §V-A, neutral buoyancy: m = ρπ[4a³/3 + a²(L - 2a)], ρ = 1000 kg/m³, a = 0.125 m, L = 0.74 m.
  const double a = 0.125, length = 0.74, rho = 1000;
  const double mass = rho * std::numbers::pi * (4 * a * a * a / 3 + a * a * (length - 2 * a));
  EXPECT_NEAR(mass, 32.23, 0.005);
  EXPECT_NEAR(j.at("mass_kg").get<double>(), mass, 1e-9);
  EXPECT_NEAR(j.at("volume_m3").get<double>(), mass / rho, 1e-12);
  EXPECT_EQ(j.at("thrusters").size(), 6U);
  EXPECT_EQ(j.at("duration_s"), 60);
  EXPECT_EQ(j.at("obstacles"), 0);
  // Text output too.
  const Result t = snookie("info " + quote((kWorlds / "wall_ahead.yaml").string()));
  EXPECT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("mass"), std::string::npos);
}

TEST_F(CliTest, FlowCompareAsJsonAndOnAMalformedWorld) {
  const Result r = snookie("flow compare --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("sensors").size(), 8U);
  EXPECT_EQ(j.at("points").size(), 70U);  // 10 gaps from 1 mm to 1 m, 7 incidences
  EXPECT_EQ(j.at("points").front().at("gap_m"), 0.001);
  EXPECT_EQ(j.at("points").back().at("gap_m"), 1.0);
  EXPECT_EQ(j.at("added_mass").size(), 7U);
  EXPECT_NE(j.at("baseline").get<std::string>().find("free"), std::string::npos);
  const fs::path world = kCorpus / "unknown_top_level_key.yaml";
  const Result bad = snookie("flow compare --world " + quote(world.string()));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find(world.string() + ":6:1"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.out, "");
}

TEST_F(CliTest, InfoOnAMalformedWorldExitsTwo) {
  const fs::path world = kCorpus / "unknown_top_level_key.yaml";
  const Result r = snookie("info " + quote(world.string()) + " --json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(world.string() + ":6:1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("colour"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // no half-printed model
}

TEST_F(CliTest, RunWallAheadWritesTheRunFolder) {
  const fs::path out = dir_ / "wall_ahead";
  const fs::path world = kWorlds / "wall_ahead.yaml";
  const Result r = snookie("-q run " + quote(world.string()) + " -o " + quote(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(has_staging_folder());
  ASSERT_TRUE(fs::is_regular_file(out / "trajectory.csv"));
  ASSERT_TRUE(fs::is_regular_file(out / "summary.json"));
  ASSERT_TRUE(fs::is_regular_file(out / "world.resolved.yaml"));

  const nlohmann::json s = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(s.at("outcome"), "collision");
  EXPECT_EQ(s.at("first_contact").at("obstacle"), "wall");
  // The wall is 1 m ahead of the nose; at well under 1 m/s that takes more than a second.
  EXPECT_GT(s.at("first_contact").at("time_s").get<double>(), 1.0);

  // 30 s recorded every 0.01 s (the default): 3001 rows below the header, all equally wide.
  std::istringstream csv(read(out / "trajectory.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  const auto columns = std::count(line.begin(), line.end(), ',');
  long rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    ASSERT_EQ(std::count(line.begin(), line.end(), ','), columns) << "row " << rows;
  }
  EXPECT_EQ(rows, 3001);

  // The resolved world loads and describes the same world.
  const model::Model m =
      world::load_world_string(read(out / "world.resolved.yaml"), "resolved", dir_);
  ASSERT_EQ(m.obstacles.size(), 2U);
  EXPECT_EQ(m.obstacles[0].name, "wall");
  EXPECT_EQ(m.obstacles[1].name, "pillar");
  EXPECT_EQ(m.sim.duration, 30);

  // The summary names what made it: coreutils' SHA-256 of the resolved world beside it, and
  // the version and revision that `snookie --version` prints.
  std::string sha(64, '\0');
  FILE* p = ::popen(("sha256sum " + quote((out / "world.resolved.yaml").string())).c_str(), "r");
  ASSERT_NE(p, nullptr);
  sha.resize(std::fread(sha.data(), 1, sha.size(), p));
  ::pclose(p);
  EXPECT_EQ(s.at("world_sha256"), sha);
  const Result v = snookie("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out, "snookie " + s.at("snookie").at("version").get<std::string>() + " (" +
                       s.at("snookie").at("revision").get<std::string>() + ")\n");
}

TEST_F(CliTest, VersionIsTheProjectsAndTheRevisionTheSourceTrees) {
  const Result v = snookie("--version");
  ASSERT_EQ(v.status, 0) << v.err;
  EXPECT_EQ(v.out.rfind(std::string("snookie ") + SNOOKIE_VERSION_STRING + " (", 0), 0u) << v.out;
  EXPECT_EQ(v.out.find("(unknown)"), std::string::npos) << "built from a git checkout: " << v.out;
}

// `snookie figure fig9` runs the 45° wall world closed-loop and reports the figure's numbers:
// avoided, and the path to the full stop from the start, which is the path to the detection
// plus the stop itself (a few mm from 0.1 m/s under full reverse).
TEST_F(CliTest, FigureFig9ReportsAvoidanceAndThePathToTheStop) {
  const fs::path out = dir_ / "fig9";
  const Result r = snookie("-q figure fig9 -o " + quote(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read(out / "fig9.json"));
  EXPECT_TRUE(j.at("avoided").get<bool>());
  const double to_stop = j.at("path_from_start_to_full_stop_m").get<double>();
  const double stop_only = j.at("path_from_detection_to_full_stop_m").get<double>();
  EXPECT_GT(stop_only, 0);
  EXPECT_LT(stop_only, 0.01);
  // Straight on at the start: the path to the stop is the stop point's distance from (0, 0).
  const auto& p = j.at("stop_point_m");
  EXPECT_NEAR(to_stop, std::hypot(p[0].get<double>(), p[1].get<double>()), 1e-3);
  EXPECT_TRUE(fs::is_regular_file(out / "trajectory.csv"));
  EXPECT_EQ(nlohmann::json::parse(read(out / "summary.json")).at("outcome"), "ok");
}

TEST_F(CliTest, RefusesAnOutputFolderThatIsNotARun) {
  const fs::path out = dir_ / "thesis";
  fs::create_directory(out);
  std::ofstream(out / "chapter1.tex") << "precious";
  const Result r = snookie("-q run " + quote((kWorlds / "wall_ahead.yaml").string()) + " -o " +
                           quote(out.string()));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  EXPECT_EQ(read(out / "chapter1.tex"), "precious");
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(has_staging_folder());
}

TEST_F(CliTest, BadCommandLinesExitTwo) {
  const std::string world = quote((kWorlds / "wall_ahead.yaml").string());
  const std::string out = quote((dir_ / "o").string());
  EXPECT_EQ(snookie("").status, 2);            // no subcommand
  EXPECT_EQ(snookie("frobnicate").status, 2);  // unknown subcommand
  EXPECT_EQ(snookie("--frobnicate run " + world).status, 2);
  EXPECT_EQ(snookie("run " + world + " --frobnicate -o " + out).status, 2);  // unknown option
  EXPECT_EQ(snookie("run").status, 2);                                       // missing world file
  EXPECT_EQ(snookie("info").status, 2);
  EXPECT_EQ(snookie("run " + world + " -o").status, 2);  // option without its value
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(CliTest, HelpExitsZeroForEverySubcommand) {
  const Result top = snookie("--help");
  ASSERT_EQ(top.status, 0) << top.err;
  // The subcommands as the top-level help lists them (at least run and info).
  std::vector<std::string> subcommands;
  std::istringstream help(top.out);
  bool in_list = false;
  for (std::string line; std::getline(help, line);) {
    std::string lower = line;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower.rfind("subcommands", 0) == 0) {
      in_list = true;
    } else if (in_list && line.size() > 2 && line[0] == ' ' && line[2] != ' ') {
      subcommands.push_back(line.substr(2, line.find(' ', 2) - 2));
    } else if (in_list && !line.empty() && line[0] != ' ') {
      in_list = false;
    }
  }
  for (const char* required : {"run", "info"}) {
    EXPECT_NE(std::find(subcommands.begin(), subcommands.end(), required), subcommands.end())
        << required << " missing from:\n"
        << top.out;
  }
  for (const std::string& sub : subcommands) {
    const Result r = snookie(quote(sub) + " --help");
    EXPECT_EQ(r.status, 0) << sub << "\n" << r.err;
    EXPECT_FALSE(r.out.empty()) << sub;
  }
}

}  // namespace
}  // namespace snookie::cli

#ifdef SNOOKIE_HAVE_RENDER
namespace snookie::cli {
namespace {

// Width and height from a PNG's IHDR chunk; {0, 0} when the file is not a PNG.
std::pair<int, int> png_size(const fs::path& file) {
  const std::string b = read(file);
  if (b.size() < 24 || b.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&](size_t at) {
    int v = 0;
    for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

using testing_support::probe_video;

TEST_F(CliTest, FlowComparePlots) {
  const fs::path out = dir_ / "flow";
  const Result r = snookie("-q flow compare --plots " + quote(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* png : {"flow_change_ratio.png", "flow_change.png", "added_mass.png"})
    EXPECT_EQ(png_size(out / png), std::make_pair(1100, 700)) << png;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

TEST_F(CliTest, RenderWritesPlotsAndViewsOfTheRequestedSize) {
  const fs::path run = dir_ / "fig9";
  ASSERT_EQ(snookie("-q run " + quote((kWorlds / "fig9_wall45.yaml").string()) + " -o " +
                    quote(run.string()))
                .status,
            0);
  const Result r = snookie("-q render " + quote(run.string()) + " --dashboard " +
                           quote((dir_ / "d.png").string()) + " --path " +
                           quote((dir_ / "p.png").string()) + " --width 640 --height 360");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(png_size(dir_ / "d.png"), std::make_pair(640, 360));
  EXPECT_EQ(png_size(dir_ / "p.png"), std::make_pair(640, 360));

  const Result v =
      snookie("-q render " + quote(run.string()) + " --image " + quote((dir_ / "v.png").string()) +
              " --width 400 --height 300 --samples 1");
#ifdef SNOOKIE_HAVE_OSMESA
  ASSERT_EQ(v.status, 0) << v.err;
  EXPECT_EQ(png_size(dir_ / "v.png"), std::make_pair(400, 300));
#else
  EXPECT_EQ(v.status, 1);
  EXPECT_NE(v.err.find("without OSMesa"), std::string::npos) << v.err;
  EXPECT_FALSE(fs::exists(dir_ / "v.png"));
#endif
}

// 15 s at 4 frames per second: frames at t = 0, 0.25, ..., 15.
TEST_F(CliTest, RenderVideosHaveOneFramePerInterval) {
  const fs::path run = dir_ / "fig9";
  ASSERT_EQ(snookie("-q run " + quote((kWorlds / "fig9_wall45.yaml").string()) + " -o " +
                    quote(run.string()))
                .status,
            0);
  const Result d =
      snookie("-q render " + quote(run.string()) + " --dashboard-video " +
              quote((dir_ / "d.mp4").string()) + " --fps 4 --width 480 --height 320 --no-progress");
  ASSERT_EQ(d.status, 0) << d.err;
  const std::string pd = probe_video(dir_ / "d.mp4");
  EXPECT_NE(pd.find("width=480"), std::string::npos) << pd;
  EXPECT_NE(pd.find("height=320"), std::string::npos) << pd;
  EXPECT_NE(pd.find("nb_read_frames=61"), std::string::npos) << pd;
#ifdef SNOOKIE_HAVE_OSMESA
  const Result v =
      snookie("-q render " + quote(run.string()) + " --video " + quote((dir_ / "v.mp4").string()) +
              " --fps 4 --width 320 --height 240 --samples 1 --camera fixed --no-progress");
  ASSERT_EQ(v.status, 0) << v.err;
  const std::string pv = probe_video(dir_ / "v.mp4");
  EXPECT_NE(pv.find("width=320"), std::string::npos) << pv;
  EXPECT_NE(pv.find("nb_read_frames=61"), std::string::npos) << pv;
#endif
  // An odd size cannot be a yuv420p video: bad input, nothing written.
  const Result odd = snookie("-q render " + quote(run.string()) + " --video " +
                             quote((dir_ / "odd.mp4").string()) + " --width 321 --height 240");
  EXPECT_EQ(odd.status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "odd.mp4"));
}

TEST_F(CliTest, RenderOfAFolderThatIsNotARunExitsTwo) {
  fs::create_directories(dir_ / "empty");
  const Result r = snookie("-q render " + quote((dir_ / "empty").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("has no world.resolved.yaml"), std::string::npos) << r.err;
  const Result m = snookie("-q render " + quote((dir_ / "missing").string()));
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("is not a run folder"), std::string::npos) << m.err;
}

#ifdef SNOOKIE_HAVE_OSMESA
// The README's main job: the Fig. 9 world, rendered into the run folder.
TEST_F(CliTest, RunWithRenderWritesPicturesAndAVideo) {
  const fs::path run = dir_ / "demo";
  const Result r = snookie("-q run " + quote((kWorlds / "fig9_wall45.yaml").string()) + " -o " +
                           quote(run.string()) + " --render");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"views.png", "path.png", "dashboard.png"})
    EXPECT_NE(png_size(run / f).first, 0) << f;
  const std::string p = probe_video(run / "run.mp4");
  EXPECT_NE(p.find("nb_read_frames=451"), std::string::npos) << p;  // 15 s at 30 fps
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().find(".staging"), std::string::npos) << e.path();
  }
}
#endif

}  // namespace
}  // namespace snookie::cli
#endif

namespace snookie::cli {
namespace {

TEST_F(CliTest, SetOverridesWorldFileValues) {
  const std::string world = quote((kWorlds / "fig9_wall45.yaml").string());
  const Result info = snookie("info " + world + " --json --set vehicle.overrides.mass_kg=30");
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out).at("mass_kg"), 30.0);

  const fs::path out = dir_ / "short";
  const Result run = snookie("-q run " + world + " -o " + quote(out.string()) +
                             " --set simulation.duration=0.5 --set mission.speed=0.2");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(read(out / "world.resolved.yaml").find("speed: 0.2"), std::string::npos);
  const nlohmann::json s = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_NEAR(s.at("simulated_s").get<double>(), 0.5, 1e-9);
}

TEST_F(CliTest, BadOverridesExitTwoNamingTheOverride) {
  const std::string world = quote((kWorlds / "fig9_wall45.yaml").string());
  const fs::path out = dir_ / "bad";
  const Result r =
      snookie("run " + world + " -o " + quote(out.string()) + " --set mission.speed=fast");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("<override mission.speed=fast>: key 'mission.speed': expected a number"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  const Result no_eq = snookie("info " + world + " --set mission.speed");
  EXPECT_EQ(no_eq.status, 2);
  EXPECT_NE(no_eq.err.find("expected KEY=VALUE"), std::string::npos) << no_eq.err;
}

}  // namespace
}  // namespace snookie::cli

namespace snookie::cli {
namespace {

TEST_F(CliTest, SensorPrintsTheCharacteristicAndRejectsBadConstants) {
  const Result r = snookie("sensor --json --param R0=1790 --param current=0.018");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("params").at("R0"), 1790.0);
  // Still water: I²R = A (T - T∞).
  const double T = j.at("still_water").at("temperature_c").get<double>() + 273.15;
  const double R = 1790 * std::exp(-3090 * (1 / 293.15 - 1 / T));
  EXPECT_NEAR(0.018 * 0.018 * R, 1.03e-3 * (T - 293.15), 1e-9);
  EXPECT_EQ(j.at("table").size(), 12u);

  const Result bad = snookie("sensor --param A=-1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("key 'A'"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.out, "");
  EXPECT_EQ(snookie("sensor --param colour=1").status, 2);
}

TEST_F(CliTest, FigureFig7WritesItsTraceAndSummary) {
  const fs::path out = dir_ / "fig7";
  const Result r = snookie("-q figure fig7 -o " + quote(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = read(out / "fig7.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t_s,U_V,vs_m_s");
  // 10 s at 1 ms: 10001 rows and the header.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10002);
  const nlohmann::json j = nlohmann::json::parse(read(out / "fig7.json"));
  EXPECT_EQ(j.at("setup").at("sensor_gap_m"), 0.015);
  EXPECT_GT(j.at("sensor").at("peak_change_v").get<double>(), 0.01);  // tens of millivolts
#ifdef SNOOKIE_HAVE_RENDER
  EXPECT_TRUE(fs::is_regular_file(out / "fig7.png"));
#endif
  // --flow exact: both models, side by side.
  const fs::path both = dir_ / "fig7-exact";
  const Result e = snookie("-q figure fig7 --flow exact -o " + quote(both.string()));
  ASSERT_EQ(e.status, 0) << e.err;
  const std::string csv2 = read(both / "fig7.csv");
  EXPECT_EQ(csv2.substr(0, csv2.find('\n')), "t_s,U_mirror_V,vs_mirror_m_s,U_exact_V,vs_exact_m_s");
  const nlohmann::json j2 = nlohmann::json::parse(read(both / "fig7.json"));
  EXPECT_EQ(j2.at("flow_models").at("mirror"), j.at("sensor"));
  EXPECT_GT(j2.at("flow_models").at("exact").at("peak_change_v").get<double>(),
            j.at("sensor").at("peak_change_v").get<double>());
  EXPECT_NE(j2.at("baseline").get<std::string>().find("first sample"), std::string::npos);
  EXPECT_EQ(snookie("figure fig7 --flow panel -o " + quote((dir_ / "x").string())).status, 2);
}

}  // namespace
}  // namespace snookie::cli
