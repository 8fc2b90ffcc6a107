// Loading world and vehicle files (YAML) into a Model; writing the resolved world back.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "model/model.h"
#include "snookie/error.h"
#include "world/overrides.h"

namespace snookie::world {

// Loads a world file and the vehicle file it names (relative paths are relative to the world
// file's folder), with `overrides` set over the file's values first. Throws Error naming
// file, line, column and key for any bad input (an overridden value's error names the override).
model::Model load_world(const std::filesystem::path& world_file,
                        const std::vector<Override>& overrides = {});

// The same from YAML text; `name` stands for the file in messages, `base_dir` resolves paths.
model::Model load_world_string(const std::string& yaml, const std::string& name,
                               const std::filesystem::path& base_dir,
                               const std::vector<Override>& overrides = {});

// Loads a vehicle file on its own.
model::VehicleParams load_vehicle(const std::filesystem::path& vehicle_file);

// The world with every value resolved and the vehicle inline: loading it gives the same Model.
std::string resolved_world_yaml(const model::Model& model);

}  // namespace snookie::world
