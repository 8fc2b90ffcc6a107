// Field specs are read and checked as world files are: each malformed spec fails with its
// file, line, key and a message that says what was expected.
#include "world/field_spec.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "snookie/error.h"

namespace snookie::world {
namespace {

TEST(FieldSpec, ReadsTheBaseWorldTheDistributionsAndTheCounts) {
  const FieldSpec s = parse_field_spec(
      "base: fig9_wall45.yaml\nseed: 12\nruns_per_point: 5\nvary:\n"
      "  mission.speed: {uniform: [0.05, 0.15]}\n"
      "  mission.avoidance.criterion: {grid: [both, norm]}\n"
      "  obstacles[0].normal: {choice: [[-1, 0, 0], [-0.6, 0.8, 0]]}\n"
      "  mission.avoidance.filter_tau: {normal: {mean: 1, stddev: 0.5, min: 0.5, max: 3}}\n",
      "spec.yaml", SNOOKIE_WORLDS_DIR);
  EXPECT_EQ(s.seed, 12u);
  EXPECT_EQ(s.runs_per_point, 5);
  ASSERT_EQ(s.vary.size(), 4u);
  EXPECT_EQ(s.vary[0].key, "mission.speed");
  EXPECT_EQ(s.vary[0].distribution.kind, Distribution::Kind::kUniform);
  EXPECT_EQ(s.vary[0].distribution.high, 0.15);
  EXPECT_EQ(s.vary[1].distribution.values, (std::vector<std::string>{"both", "norm"}));
  EXPECT_EQ(s.vary[2].distribution.values[1], "[-0.6, 0.8, 0]");
  EXPECT_EQ(s.vary[3].distribution.stddev, 0.5);
  EXPECT_NE(s.base_world.find("fig9_wall45"), std::string::npos);
  // An inline world instead of a file.
  const FieldSpec inline_world = parse_field_spec(
      "world:\n  vehicle: {file: vehicles/snookie.yaml}\n  simulation: {duration: 1}\n",
      "inline.yaml", SNOOKIE_WORLDS_DIR);
  EXPECT_NE(inline_world.base_world.find("duration"), std::string::npos);
  EXPECT_EQ(inline_world.runs_per_point, 1);
}

TEST(FieldSpec, MalformedSpecsNameTheirKeyAndWhatWasExpected) {
  struct Case {
    std::string text, key, message;
    int line;
  };
  const std::string base = "base: fig9_wall45.yaml\n";
  const std::vector<Case> cases = {
      {"seed: 1\n", "base", "missing; expected `base` (a world file) or `world`", 1},
      {base + "world: {}\n", "world", "give either `base`", 2},
      {"base: no_such.yaml\n", "base", "cannot read the world file", 1},
      {base + "runs_per_point: 0\n", "runs_per_point", "expected a whole number >= 1", 2},
      {base + "seed: 1.5\n", "seed", "expected a whole number >= 0", 2},
      {base + "colour: red\n", "colour", "unknown key", 2},
      {base + "vary:\n  mission.speed: 0.1\n", "vary.mission.speed", "expected a map of keys", 3},
      {base + "vary:\n  mission.speed: {uniform: [0.2, 0.1]}\n", "vary.mission.speed.uniform",
       "expected [low, high] with low < high", 3},
      {base + "vary:\n  mission.speed: {uniform: [0, 1], grid: [1]}\n", "vary.mission.speed",
       "expected exactly one of uniform, latin_hypercube, normal, choice, grid", 3},
      {base + "vary:\n  mission.speed: {grid: []}\n", "vary.mission.speed.grid",
       "expected a list of at least one value", 3},
      {base + "vary:\n  mission.speed: {normal: {mean: 0.1, stddev: 0.01, min: 1, max: 2}}\n",
       "vary.mission.speed.normal.mean", "at least 1% of the normal's probability", 3},
      {base + "vary:\n  mission.speed: {normal: {mean: 0.1, stddev: -1, min: 0, max: 1}}\n",
       "vary.mission.speed.normal.stddev", "expected a positive number", 3},
      // A key or value the world cannot take is refused at its vary entry.
      {base + "vary:\n  mission.sped: {uniform: [0, 1]}\n", "vary.mission.sped", "unknown key", 3},
      {base + "vary:\n  obstacles[3].radius: {uniform: [0.1, 0.2]}\n", "vary.obstacles[3].radius",
       "", 3},
      {base + "vary:\n  mission.avoidance.criterion: {choice: [both, sometimes]}\n",
       "vary.mission.avoidance.criterion", "expected both", 3},
      // Generators.
      {base + "generate: {type: cylinders}\n", "generate", "expected a list", 2},
      {base + "generate:\n  - {count: 3}\n", "generate[0].type", "missing; expected one of", 3},
      {base + "generate:\n  - {type: pyramids}\n", "generate[0].type",
       "expected one of cylinders, spheres, boxes, meshes, walls; got 'pyramids'", 3},
      {base + "generate:\n  - {type: spheres, radius: 0.1, region: {min: [0, 0, 0], max: [1, 1, "
              "1]}}\n",
       "generate[0].count", "missing; expected `count` (or `density`", 3},
      {base + "generate:\n  - {type: spheres, count: 2, density: 1, radius: 0.1, region: {min: "
              "[0, 0, 0], max: [1, 1, 1]}}\n",
       "generate[0].density", "either `count` or `density`", 3},
      {base + "generate:\n  - {type: spheres, count: 2, radius: 0.1, region: {min: [0, 0, 0], "
              "max: [1, 0, 1]}}\n",
       "generate[0].region.max", "expected max > min", 3},
      {base + "generate:\n  - {type: spheres, count: 2, region: {min: [0, 0, 0], max: [1, 1, "
              "1]}}\n",
       "generate[0].radius", "missing; expected a number or", 3},
      {base + "generate:\n  - {type: spheres, count: 2, radius: {uniform: [-0.1, 0.2]}, region: "
              "{min: [0, 0, 0], max: [1, 1, 1]}}\n",
       "generate[0].radius", "expected every value it can take > 0", 3},
      {base + "generate:\n  - {type: spheres, count: 2, radius: {grid: [0.1, 0.2]}, region: "
              "{min: [0, 0, 0], max: [1, 1, 1]}}\n",
       "generate[0].radius", "expected uniform, normal or choice", 3},
      {base + "generate:\n  - {type: spheres, count: 2, radius: {choice: [0.1, big]}, region: "
              "{min: [0, 0, 0], max: [1, 1, 1]}}\n",
       "generate[0].radius", "expected a choice of numbers; got 'big'", 3},
      {base + "generate:\n  - {type: cylinders, count: 2, radius: 0.1, length: 3, region: {min: "
              "[0, 0, 0], max: [1, 1, 1]}}\n",
       "generate[0].length", "expected at most the region's height", 3},
      {base + "generate:\n  - {type: boxes, count: 2, size: [0.1, 0.2], region: {min: [0, 0, "
              "0], max: [1, 1, 1]}}\n",
       "generate[0].size", "expected [x, y, z] edges", 3},
      {base + "generate:\n  - {type: boxes, count: 2, size: 0.1, rotation: sideways, region: "
              "{min: [0, 0, 0], max: [1, 1, 1]}}\n",
       "generate[0].rotation", "expected none, yaw", 3},
      {base + "generate:\n  - {type: meshes, count: 2, file: no_such.obj, region: {min: [0, 0, "
              "0], max: [1, 1, 1]}}\n",
       "generate[0].file", "no_such.obj", 3},
      {base + "generate:\n  - {type: walls, incidence_deg: 90, distance: 1}\n",
       "generate[0].incidence_deg", "within (-90, 90)", 3},
      {base + "generate:\n  - {type: walls, density: 1, incidence_deg: 0, distance: 1}\n",
       "generate[0].density", "walls take a `count`", 3},
      {base + "start_zone: -1\n", "start_zone", "expected a number >= 0", 2},
      {base + "generate:\n  - {type: walls, incidence_deg: 0, distance: 1}\nvary:\n  "
              "start.heading_deg: {uniform: [0, 10]}\n",
       "vary.start.heading_deg", "placed around the base world's start", 5},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      (void)parse_field_spec(c.text, "spec.yaml", SNOOKIE_WORLDS_DIR);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), "spec.yaml") << e.what();
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace snookie::world
