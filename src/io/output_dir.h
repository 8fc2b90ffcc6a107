// A run directory that appears whole or not at all: files go to a temporary sibling folder that
// is renamed into place on commit() and removed if the run fails or is interrupted.
#pragma once

#include <filesystem>

namespace snookie::io {

class OutputDir {
 public:
  // Throws std::runtime_error when `target` exists and is not a previous run directory (holds
  // no summary.json), so that a typo cannot replace an unrelated folder.
  explicit OutputDir(std::filesystem::path target);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  // Replaces a previous run at `target` with the staged folder.
  void commit();

 private:
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

// Removes staging folders left by runs that were killed (called on start-up with the target).
void remove_stale_staging(const std::filesystem::path& target);

}  // namespace snookie::io
