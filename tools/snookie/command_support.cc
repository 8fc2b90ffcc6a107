#include "command_support.h"

#include <spdlog/spdlog.h>

#include "world/world_file.h"

namespace snookie::cli {

std::optional<model::Model> load_world_or_report(const std::string& world_file) {
  try {
    return world::load_world(world_file);
  } catch (const world::InputError& e) {
    spdlog::error("{}", e.what());
    return std::nullopt;
  }
}

std::unique_ptr<io::OutputDir> stage_output_or_report(const std::filesystem::path& out) {
  try {
    return std::make_unique<io::OutputDir>(out);
  } catch (const std::exception& e) {  // an -o that would replace a folder that is no run
    spdlog::error("{}", e.what());
    return nullptr;
  }
}

}  // namespace snookie::cli
