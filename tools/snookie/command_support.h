// What several subcommands do alike: load a world and stage an output folder, reporting
// failures the same way (a located message on stderr; the caller exits with kUsageError).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "io/output_dir.h"
#include "model/model.h"

namespace snookie::cli {

// The model of a world file, or nullopt after logging its InputError.
std::optional<model::Model> load_world_or_report(const std::string& world_file);

// A staged output folder, or nullptr after logging why `out` may not be replaced.
std::unique_ptr<io::OutputDir> stage_output_or_report(const std::filesystem::path& out);

}  // namespace snookie::cli
