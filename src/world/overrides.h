// Values set over a world file's from outside it (`snookie run --set KEY=VALUE`, the API's
// World::load overrides): applied to the parsed YAML before the loader checks it, so an
// overridden value goes through exactly the checks a value in the file does.
#pragma once

#include <string>
#include <vector>

#include "snookie/error.h"

namespace YAML {
class Node;
}  // namespace YAML

namespace snookie::world {

// `key` is a key path as the loader's messages print it: map keys joined by dots, list entries
// by [index] ("mission.speed", "obstacles[1].radius", "vehicle.overrides.mass_kg"); `value` is
// YAML ("0.2", "[1, 0, 0]", "{bias: 0.01}"). Missing maps on the way are created; list entries
// must exist, but a last step "[+]" appends a new entry ("obstacles[+]"), creating the list.
struct Override {
  std::string key;
  std::string value;
};

// A number as YAML text that reads back to the same double ("%.17g").
std::string yaml_number(double x);

// The name messages give an override in place of a file: "<override mission.speed=0.2>".
std::string override_source(const Override& o);

// Sets every override in `root`, in order; throws Error (file override_source) for a bad
// key path or value. Returns each override's key path as applied (an appended entry's "[+]"
// replaced by its index), for relocate.
std::vector<std::string> apply_overrides(YAML::Node& root, const std::vector<Override>& overrides);

// An error the loader raised about a value an override set (by `applied`, apply_overrides'
// answer), located at that override instead of the file; other errors unchanged.
Error relocate(const Error& e, const std::vector<Override>& overrides,
               const std::vector<std::string>& applied);

}  // namespace snookie::world
