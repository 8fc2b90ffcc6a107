#include "io/output_dir.h"

#include <unistd.h>

#include <stdexcept>
#include <string>

namespace snookie::io {
namespace fs = std::filesystem;

namespace {
// Appended piecewise: gcc 12 at -O3 warns falsely on "literal" + std::string (GCC PR 105329).
std::string staging_prefix(const fs::path& target) {
  std::string s = ".";
  s += target.filename().string();
  s += ".staging-";
  return s;
}
}  // namespace

OutputDir::OutputDir(fs::path target) : target_(std::move(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  if (fs::exists(target_) && (!fs::is_directory(target_) ||
                              (!fs::is_empty(target_) && !fs::exists(target_ / "summary.json")))) {
    throw std::runtime_error("output folder '" + target_.string() +
                             "' exists and is not a snookie run folder; choose another -o");
  }
  fs::path parent = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  fs::create_directories(parent);
  remove_stale_staging(target_);
  staging_ = parent / (staging_prefix(target_) + std::to_string(::getpid()));
  fs::remove_all(staging_);
  fs::create_directory(staging_);
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void OutputDir::commit() {
  fs::remove_all(target_);
  fs::rename(staging_, target_);
  committed_ = true;
}

void remove_stale_staging(const fs::path& target) {
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(parent)) return;
  const std::string prefix = staging_prefix(target);
  for (const auto& entry : fs::directory_iterator(parent)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    // Only folders whose process is gone.
    const std::string pid = name.substr(prefix.size());
    if (!pid.empty() && pid.find_first_not_of("0123456789") == std::string::npos &&
        !fs::exists("/proc/" + pid)) {
      std::error_code ec;
      fs::remove_all(entry.path(), ec);
    }
  }
}

}  // namespace snookie::io
