// snookie::Error: bad input through the public API carries the file, line, column and key, and
// the very message the `snookie` tool prints (which Error formats).
#include "snookie/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "snookie/simulation.h"
#include "snookie/world.h"
#include "world/world_file.h"

namespace snookie {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(SNOOKIE_TEST_DATA_DIR) / "malformed";

// The value of a `# NAME: value` directive in the corpus file's leading comments, or "".
std::string directive(const fs::path& file, const std::string& name) {
  std::ifstream in(file);
  std::string line;
  const std::string prefix = "# " + name + ": ";
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  }
  return "";
}

TEST(Error, NegativeRadiusNamesFileLineColumnAndKey) {
  const fs::path file = kCorpus / "negative_radius.yaml";
  try {
    (void)World::load(file.string());
    FAIL() << "loaded";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), 10);
    EXPECT_EQ(e.column(), 13);
    EXPECT_EQ(e.key(), "obstacles[1].radius");
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string() + ":10:13: key 'obstacles[1].radius': "), std::string::npos)
        << what;
    EXPECT_NE(what.find("expected a positive number, got -0.5"), std::string::npos) << what;
  }
}

// Every world of the corpus: the API raises with the corpus' key, the loader's line, and the
// same text as the loader the tool reports from.
TEST(Error, EveryMalformedWorldRaisesTheToolsMessage) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kCorpus)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 20u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    std::string expected;
    int expected_line = -1;
    try {
      (void)world::load_world(file);
    } catch (const Error& e) {
      expected = e.what();
      expected_line = e.line();
    }
    ASSERT_FALSE(expected.empty());
    try {
      (void)World::load(file.string());
      ADD_FAILURE() << "loaded";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), expected);
      // tests/world/malformed_test.cc holds the corpus to its stated lines; here the API must
      // agree with the loader, and name the key the corpus states.
      const std::string key = directive(file, "key");
      if (!key.empty()) {
        EXPECT_EQ(e.key(), key);
      }
      EXPECT_EQ(e.line(), expected_line);
      if (e.line() > 0) {
        EXPECT_NE(std::string(e.what()).find(":" + std::to_string(e.line()) + ":"),
                  std::string::npos);
      }
      const std::string other_file = directive(file, "file");
      if (other_file.empty()) {
        EXPECT_EQ(e.file(), file.string());
      } else {
        EXPECT_NE(e.file().find(other_file), std::string::npos) << e.file();
      }
    }
  }
}

TEST(Error, ParsedTextIsNamedInTheMessage) {
  try {
    (void)World::parse("vehicle: {file: vehicles/snookie.yaml}\nsimulation: {dt: 0.5}\n",
                       "inline.yaml", SNOOKIE_WORLDS_DIR);
    FAIL() << "parsed";
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "simulation.dt");
    EXPECT_EQ(std::string(e.what()).rfind("inline.yaml:2:", 0), 0u) << e.what();
  }
}

TEST(Error, BadOptionsNameTheOption) {
  const World w;
  SimulationOptions o;
  o.dt = 0.5;
  try {
    Simulation s(w, o);
    FAIL() << "constructed";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "dt");
    EXPECT_EQ(e.file(), "<options>");
    EXPECT_NE(std::string(e.what()).find("at most 0.1 s"), std::string::npos) << e.what();
  }
  o = {};
  o.vehicle.c_forward = -1;
  EXPECT_THROW(Simulation(w, o), Error);
  o = {};
  o.mission.control_rate = 2000;  // above one tick per 1 ms step
  EXPECT_THROW(Simulation(w, o), Error);
}

// A world built in code gets the world files' check of the start pose.
TEST(Error, AVehicleStartingInsideAnObstacleIsBadInput) {
  World w;
  w.add_sphere("ball", {0.3, 0, 0}, 0.5);
  try {
    Simulation s(w);
    FAIL() << "constructed";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "start.position");
    EXPECT_NE(std::string(e.what()).find("'ball'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace snookie
