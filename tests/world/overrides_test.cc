#include "world/overrides.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <variant>

#include "world/world_file.h"

namespace snookie::world {
using namespace geometry;  // the obstacle shapes
namespace {

namespace fs = std::filesystem;
const fs::path kWorld = fs::path(SNOOKIE_WORLDS_DIR) / "fig9_wall45.yaml";

// The Error of loading the fig9 world with `overrides`; fails the test when it loads.
Error error_of(const std::vector<Override>& overrides) {
  try {
    load_world(kWorld, overrides);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "loaded without an error";
  return Error("", 0, 0, "", "");
}

TEST(Overrides, SetValuesAsIfTheFileHadThem) {
  const model::Model plain = load_world(kWorld);
  ASSERT_DOUBLE_EQ(plain.mission.initial.speed, 0.1);
  const model::Model m = load_world(kWorld, {{"mission.speed", "0.25"},
                                             {"start.position", "[0.1, 0.2, -3]"},
                                             {"obstacles[0].point", "[2, 0, 0]"},
                                             {"simulation.duration", "4"},
                                             {"vehicle.overrides.mass_kg", "30"}});
  EXPECT_DOUBLE_EQ(m.mission.initial.speed, 0.25);
  EXPECT_EQ(m.start.p_WB, math::Vec3(0.1, 0.2, -3));
  EXPECT_EQ(std::get<Wall>(m.obstacles.at(0).shape).point, math::Vec3(2, 0, 0));
  EXPECT_DOUBLE_EQ(m.sim.duration, 4);
  EXPECT_DOUBLE_EQ(m.vehicle.mass, 30);
  // Untouched values stay the file's.
  EXPECT_DOUBLE_EQ(m.mission.initial.depth, plain.mission.initial.depth);
  EXPECT_EQ(std::get<Wall>(m.obstacles.at(0).shape).normal,
            std::get<Wall>(plain.obstacles.at(0).shape).normal);
}

TEST(Overrides, CreateMissingMapsAndTheLastOneWins) {
  // The fig9 world has no `sensors` or `water` section.
  const model::Model m = load_world(kWorld, {{"sensors.integrator", "paper"},
                                             {"water.temperature_c", "15"},
                                             {"water.temperature_c", "12"}});
  EXPECT_EQ(m.sensors.integrator, SensorIntegrator::kPaper);
  EXPECT_DOUBLE_EQ(m.water.temperature, 273.15 + 12);
}

TEST(Overrides, AWholeMapReplacesTheFilesMap) {
  const model::Model m = load_world(kWorld, {{"mission", "{speed: 0.05, depth: 1}"}});
  EXPECT_DOUBLE_EQ(m.mission.initial.speed, 0.05);
  EXPECT_DOUBLE_EQ(m.mission.initial.depth, 1);
  EXPECT_FALSE(m.mission.avoidance.enabled);  // the file's `avoidance: {}` went with its map
}

TEST(Overrides, BadValuesNameTheOverrideNotTheFile) {
  const Error e = error_of({{"mission.speed", "fast"}});
  EXPECT_EQ(e.file(), "<override mission.speed=fast>");
  EXPECT_EQ(e.key(), "mission.speed");
  EXPECT_NE(e.message().find("expected a number"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), 0);

  const Error unknown = error_of({{"mission.sped", "0.2"}});
  EXPECT_EQ(unknown.file(), "<override mission.sped=0.2>");
  EXPECT_NE(unknown.message().find("unknown key"), std::string::npos) << unknown.what();

  // A value inside an overridden map.
  const Error inner = error_of({{"mission", "{speed: -1e999}"}});
  EXPECT_EQ(inner.file(), "<override mission={speed: -1e999}>");
  EXPECT_EQ(inner.key(), "mission.speed");
}

TEST(Overrides, ErrorsElsewhereStayInTheFile) {
  // The start moved into the wall: the error is about the override's key.
  const Error inside = error_of({{"start.position", "[1.0, 0, -2]"}});
  EXPECT_EQ(inside.file(), "<override start.position=[1.0, 0, -2]>");
  EXPECT_NE(inside.message().find("inside or touching"), std::string::npos) << inside.what();
  // A mission override cannot excuse the file's other keys: give a schedule too.
  const Error both = error_of({{"schedule", "[{t: 0, thrusters: [0, 0, 0, 0, 0, 0]}]"}});
  EXPECT_EQ(both.file(), kWorld.string());
  EXPECT_EQ(both.key(), "mission");
}

TEST(Overrides, BadKeyPathsAreRejected) {
  for (const char* key : {"", ".speed", "mission.", "mission..speed", "[0]", "obstacles[x]",
                          "obstacles[]", "obstacles[0]x", "obstacles[99999999999]"}) {
    const Error e = error_of({{key, "1"}});
    EXPECT_EQ(e.file(), std::string("<override ") + key + "=1>");
    EXPECT_NE(e.message().find("key path"), std::string::npos) << key << ": " << e.what();
  }
  const Error range = error_of({{"obstacles[3].point", "[0, 0, 0]"}});
  EXPECT_NE(range.message().find("'obstacles' has 1 entries; no index 3"), std::string::npos)
      << range.what();
  const Error not_map = error_of({{"name.first", "x"}});
  EXPECT_NE(not_map.message().find("'name' is not a map"), std::string::npos) << not_map.what();
  const Error not_list = error_of({{"mission[0]", "x"}});
  EXPECT_NE(not_list.message().find("'mission' is not a list"), std::string::npos)
      << not_list.what();
  const Error empty = error_of({{"mission.speed", " "}});
  EXPECT_NE(empty.message().find("with a value"), std::string::npos) << empty.what();
  const Error syntax = error_of({{"mission.speed", "[1, 2"}});
  EXPECT_NE(syntax.message().find("not YAML"), std::string::npos) << syntax.what();
}

TEST(Overrides, PlusAppendsAListEntryAndItsErrorsNameTheOverride) {
  const model::Model m = load_world(
      kWorld, {{"obstacles[+]", "{name: s, type: sphere, center: [3, 0, -2], radius: 0.2}"},
               {"obstacles[+]", "{name: t, type: sphere, center: [5, 0, -2], radius: 0.1}"},
               {"obstacles[2].radius", "0.3"}});
  ASSERT_EQ(m.obstacles.size(), 3u);
  EXPECT_EQ(m.obstacles[1].name, "s");
  EXPECT_DOUBLE_EQ(std::get<Sphere>(m.obstacles[2].shape).radius, 0.3);
  // A world without obstacles gets its list.
  const model::Model open =
      load_world(fs::path(SNOOKIE_WORLDS_DIR) / "open_water.yaml",
                 {{"obstacles[+]", "{name: s, type: sphere, center: [3, 0, -2], radius: 0.2}"}});
  EXPECT_EQ(open.obstacles.size(), 1u);
  // A bad value in the appended entry is the override's, by the index it took.
  const Error bad =
      error_of({{"obstacles[+]", "{name: s, type: sphere, center: [3, 0, -2], radius: -1}"}});
  EXPECT_EQ(bad.file(),
            "<override obstacles[+]={name: s, type: sphere, center: [3, 0, -2], radius: -1}>");
  EXPECT_EQ(bad.key(), "obstacles[1].radius");
  const Error inside = error_of({{"obstacles[+].radius", "1"}});
  EXPECT_NE(inside.message().find("[+] (a new list entry) last"), std::string::npos)
      << inside.what();
  const Error not_list = error_of({{"mission[+]", "1"}});
  EXPECT_NE(not_list.message().find("'mission' is not a list"), std::string::npos)
      << not_list.what();
}

TEST(Overrides, TheResolvedWorldCarriesThem) {
  const model::Model m = load_world(kWorld, {{"mission.speed", "0.2"}});
  const model::Model again =
      load_world_string(resolved_world_yaml(m), "resolved.yaml", kWorld.parent_path());
  EXPECT_DOUBLE_EQ(again.mission.initial.speed, 0.2);
}

}  // namespace
}  // namespace snookie::world
