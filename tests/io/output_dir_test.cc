#include "io/output_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

namespace snookie::io {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the system temp folder, removed with everything in it at the end.
class OutputDirTest : public testing::Test {
 protected:
  test::TempDir tmp_{"snookie-output-dir-test"};

  static void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }
  static std::string read(const fs::path& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  // Names of everything in root_.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(root_))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  const fs::path root_ = tmp_.path();
};

TEST_F(OutputDirTest, StagesInASiblingAndCommitRenamesIntoPlace) {
  const fs::path target = root_ / "run";
  fs::path staging;
  {
    OutputDir dir(target);
    staging = dir.staging();
    EXPECT_EQ(dir.target(), target);
    EXPECT_EQ(staging.parent_path(), root_);  // a sibling: the rename stays on one file system
    EXPECT_NE(staging, target);
    EXPECT_TRUE(fs::is_directory(staging));
    EXPECT_FALSE(fs::exists(target));  // nothing at the target until commit
    write(staging / "summary.json", "{}\n");
    write(staging / "trajectory.csv", "t_s\n0\n");
    dir.commit();
    EXPECT_FALSE(fs::exists(staging));
    EXPECT_EQ(read(target / "summary.json"), "{}\n");
  }
  // The destructor of a committed folder leaves it alone.
  EXPECT_EQ(read(target / "trajectory.csv"), "t_s\n0\n");
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(entries(), std::vector<std::string>{"run"});
}

TEST_F(OutputDirTest, WithoutCommitLeavesNothingBehind) {
  const fs::path target = root_ / "run";
  {
    OutputDir dir(target);
    write(dir.staging() / "trajectory.csv", "half a file");
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(entries().empty());
}

TEST_F(OutputDirTest, FailureWithoutCommitKeepsThePreviousRun) {
  const fs::path target = root_ / "run";
  fs::create_directory(target);
  write(target / "summary.json", "previous");
  try {
    OutputDir dir(target);
    write(dir.staging() / "summary.json", "new");
    throw std::runtime_error("the run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read(target / "summary.json"), "previous");
  EXPECT_EQ(entries(), std::vector<std::string>{"run"});
}

TEST_F(OutputDirTest, RefusesToReplaceAFolderThatIsNotARun) {
  const fs::path target = root_ / "thesis";
  fs::create_directory(target);
  write(target / "chapter1.tex", "precious");
  EXPECT_THROW(OutputDir{target}, std::runtime_error);
  EXPECT_EQ(read(target / "chapter1.tex"), "precious");
  EXPECT_EQ(entries(), std::vector<std::string>{"thesis"});  // and no staging folder

  // Nor a plain file of that name.
  write(root_ / "notes", "text");
  EXPECT_THROW(OutputDir{root_ / "notes"}, std::runtime_error);
  EXPECT_EQ(read(root_ / "notes"), "text");
}

TEST_F(OutputDirTest, ReplacesAPreviousRunFolder) {
  const fs::path target = root_ / "run";
  fs::create_directory(target);
  write(target / "summary.json", "old");
  write(target / "old_only.png", "old image");
  OutputDir dir(target);
  EXPECT_EQ(read(target / "summary.json"), "old");  // untouched until commit
  write(dir.staging() / "summary.json", "new");
  dir.commit();
  EXPECT_EQ(read(target / "summary.json"), "new");
  EXPECT_FALSE(fs::exists(target / "old_only.png"));  // replaced, not merged
  EXPECT_EQ(entries(), std::vector<std::string>{"run"});
}

TEST_F(OutputDirTest, AcceptsAnEmptyFolderAndATrailingSlash) {
  fs::create_directory(root_ / "empty");
  {
    OutputDir dir(root_ / "empty");
    dir.commit();
  }
  EXPECT_TRUE(fs::is_directory(root_ / "empty"));
  {
    OutputDir dir(root_ / "slash" / "");
    EXPECT_EQ(dir.target(), root_ / "slash");
    dir.commit();
  }
  EXPECT_TRUE(fs::is_directory(root_ / "slash"));
  EXPECT_EQ(entries(), (std::vector<std::string>{"empty", "slash"}));
}

TEST_F(OutputDirTest, CreatesMissingParentFolders) {
  const fs::path target = root_ / "a" / "b" / "run";
  OutputDir dir(target);
  dir.commit();
  EXPECT_TRUE(fs::is_directory(target));
}

TEST_F(OutputDirTest, RemovesStaleStagingFoldersOfDeadProcesses) {
  // PIDs never exceed pid_max (at most 2^22 on Linux), so this one belongs to no process.
  const fs::path dead = root_ / ".run.staging-999999999";
  const fs::path alive = root_ / (".run.staging-" + std::to_string(::getppid()));
  const fs::path not_a_pid = root_ / ".run.staging-abc";
  const fs::path other_target = root_ / ".other.staging-999999999";
  for (const fs::path& p : {dead, alive, not_a_pid, other_target}) {
    fs::create_directory(p);
    write(p / "trajectory.csv", "half");
  }
  remove_stale_staging(root_ / "run");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));         // its process may still be writing
  EXPECT_TRUE(fs::exists(not_a_pid));     // not ours
  EXPECT_TRUE(fs::exists(other_target));  // another target's

  // Opening an OutputDir does the same clean-up.
  fs::create_directory(dead);
  {
    OutputDir dir(root_ / "run");
    EXPECT_FALSE(fs::exists(dead));
  }
  EXPECT_TRUE(fs::exists(alive));
}

}  // namespace
}  // namespace snookie::io
