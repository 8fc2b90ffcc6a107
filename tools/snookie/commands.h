// Subcommands of the `snookie` tool.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace snookie::cli {

// Exit status for bad input: a malformed world or vehicle file, bad options.
inline constexpr int kUsageError = 2;
// Exit status for a run whose simulation diverged.
inline constexpr int kDiverged = 3;

struct RunOptions {
  std::string world;
  std::string out_dir;  // default: out/<world stem>
};
void add_run_options(CLI::App& app, RunOptions& o);
int run_command(const RunOptions& o);

struct InfoOptions {
  std::string world;
  bool json = false;
};
void add_info_options(CLI::App& app, InfoOptions& o);
int info_command(const InfoOptions& o);

}  // namespace snookie::cli
