// Running a batch: the same rows with any number of jobs, a run that throws is a row, and a
// batch killed mid-way and resumed ends with exactly the rows of one that was not.
#include "batch/batch_run.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "batch/results_store.h"
#include "batch/sampling.h"
#include "tests/support/temp_dir.h"
#include "world/field_spec.h"

namespace snookie::batch {
namespace {

namespace fs = std::filesystem;

// Two criteria (a grid) by a drawn norm threshold, over a short Fig. 9 run.
const std::string kSpec =
    "world:\n"
    "  vehicle: {file: vehicles/snookie.yaml}\n"
    "  start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}\n"
    "  obstacles:\n"
    "    - {name: wall, type: wall, point: [0.7, 0, 0], normal: [-0.7071067811865476, "
    "0.7071067811865476, 0]}\n"
    "  mission: {speed: 0.1, depth: 2.0, bearing_deg: 0, avoidance: {}}\n"
    "  simulation: {duration: 3, dt: 0.001}\n"
    "seed: 5\n"
    "runs_per_point: 6\n"
    "vary:\n"
    "  mission.avoidance.criterion: {grid: [both, norm]}\n"
    "  mission.avoidance.norm_threshold_mv: {uniform: [0.5, 3]}\n";

// Everything of a row but its wall-clock time.
std::string key_of(const RunRow& r) {
  auto opt = [](const std::optional<double>& x) { return x ? std::to_string(*x) : "-"; };
  return std::to_string(r.point) + " " + std::to_string(r.run) + " " + r.seed + " " + r.drawn +
         " " + r.grid + " " + r.outcome + " " + r.error + " " + opt(r.contact_time) + " " +
         r.contact_obstacle + " " + opt(r.detection_time) + " " + opt(r.angle_error_deg) + " " +
         opt(r.min_clearance) + " " + std::to_string(r.path_length) + " " +
         std::to_string(r.simulated_s) + " " + opt(r.detection_distance) + " " + opt(r.goal_time) +
         " " + opt(r.contact_x) + " " + opt(r.contact_y) + " " + opt(r.contact_z) + " " +
         std::to_string(r.detections) + " " + std::to_string(r.false_detections);
}

std::vector<std::string> run_all(const world::FieldSpec& spec, int jobs) {
  std::vector<RunRow> rows;
  BatchOptions o;
  o.jobs = jobs;
  run_batch(spec, o, {}, [&](const RunRow& r) { rows.push_back(r); });
  std::sort(rows.begin(), rows.end(), [](const RunRow& a, const RunRow& b) {
    return std::pair(a.point, a.run) < std::pair(b.point, b.run);
  });
  std::vector<std::string> keys;
  for (const RunRow& r : rows) keys.push_back(key_of(r));
  return keys;
}

// Every reverse manoeuvre is a detection; one without an obstacle in the sensors' range is false.
TEST(BatchRun, DetectionsAreCountedAndThoseWithNothingInRangeAreFalse) {
  Outcome o;
  for (const double distance : {0.3, std::numeric_limits<double>::infinity(), 0.2}) {
    AvoidanceEvent e;
    e.phase = Phase::kReverse;
    e.obstacle_distance = distance;
    o.events.push_back(e);
    e.phase = Phase::kTurn;
    o.events.push_back(e);
  }
  RunRow r;
  fill_outcome(r, o, 60);
  EXPECT_EQ(r.detections, 3);
  EXPECT_EQ(r.false_detections, 1);
  ASSERT_TRUE(r.detection_distance.has_value());
  EXPECT_DOUBLE_EQ(*r.detection_distance, 0.3);  // the first detection's
}

TEST(BatchRun, OneJobAndTwoGiveTheSameRows) {
  const world::FieldSpec spec = world::parse_field_spec(kSpec, "spec.yaml", SNOOKIE_WORLDS_DIR);
  const std::vector<std::string> one = run_all(spec, 1), two = run_all(spec, 2);
  ASSERT_EQ(one.size(), 12u);
  EXPECT_EQ(one, two);
  // The draws vary the runs: not every run of a point is alike.
  EXPECT_NE(one[0], one[1]);
}

TEST(BatchRun, ARunThatCannotBeBuiltIsAnErrorRow) {
  world::FieldSpec spec = world::parse_field_spec(kSpec, "spec.yaml", SNOOKIE_WORLDS_DIR);
  spec.vary[0].distribution.values = {"sometimes"};  // past the loader's checks
  const RunRow r = run_one(spec, 0, 0);
  EXPECT_EQ(r.outcome, "error");
  EXPECT_NE(r.error.find("mission.avoidance.criterion"), std::string::npos) << r.error;
}

// The tool's batch killed with SIGKILL once 20 of its 160 runs are in the file, then resumed
// with two jobs: the same rows as a batch run at once, none lost and none twice.
TEST(BatchRun, AKilledBatchResumedHasTheRowsOfAnUninterruptedOne) {
  test::TempDir dir("snookie-batch-test");
  const fs::path spec_file = dir.path() / "spec.yaml";
  std::string text = kSpec;
  text.replace(text.find("runs_per_point: 6"), 17, "runs_per_point: 80");
  text.replace(text.find("vehicles/snookie.yaml"), 21,
               std::string(SNOOKIE_WORLDS_DIR) + "/vehicles/snookie.yaml");
  std::ofstream(spec_file) << text;
  const fs::path killed = dir.path() / "killed.sqlite", whole = dir.path() / "whole.sqlite";

  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(SNOOKIE_CLI, SNOOKIE_CLI, "-q", "batch", "run", spec_file.c_str(), "-o", killed.c_str(),
            "--jobs", "1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  size_t rows_at_kill = 0;
  for (int i = 0; i < 3000 && rows_at_kill < 20; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    try {
      rows_at_kill = ResultsStore::open(killed.string()).finished().size();
    } catch (const std::exception&) {
      // not created yet
    }
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch ended before it was killed";
  const size_t after_kill = ResultsStore::open(killed.string()).finished().size();
  EXPECT_GE(after_kill, 20u);
  EXPECT_LT(after_kill, 160u);

  const std::string cli = std::string(SNOOKIE_CLI) + " -q batch run '" + spec_file.string() + "'";
  ASSERT_EQ(std::system((cli + " -o '" + killed.string() + "' --resume --jobs 2").c_str()), 0);
  ASSERT_EQ(std::system((cli + " -o '" + whole.string() + "' --jobs 2").c_str()), 0);
  // Without --resume an existing file is refused, and left as it is.
  EXPECT_NE(std::system((cli + " -o '" + whole.string() + "' 2>/dev/null").c_str()), 0);

  std::vector<std::string> a, b;
  for (const RunRow& r : ResultsStore::open(killed.string()).rows()) a.push_back(key_of(r));
  for (const RunRow& r : ResultsStore::open(whole.string()).rows()) b.push_back(key_of(r));
  ASSERT_EQ(a.size(), 160u);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace snookie::batch
