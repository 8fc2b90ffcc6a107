// The corpus of malformed world files in tests/data/malformed: every one must fail to load
// with an Error that names the file, the line and the key, and says what was expected.
//
// Each corpus file starts with comment lines that state what the error must say:
//   # expect: <fragment>   (one or more) the message contains each fragment
//   # key: <key path>      the error's key, e.g. obstacles[1].radius
//   # line: <N>            the error's 1-based line (0: the error has no position, e.g. an
//                          empty file); without it the error must still have a line and column
//   # column: <N>          the error's 1-based column
//   # file: <fragment>     the error names this file (a vehicle file the world refers to)
//                          instead of the corpus file itself
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "snookie/error.h"
#include "world/world_file.h"

namespace snookie::world {
using namespace geometry;  // the obstacle shapes
namespace {

namespace fs = std::filesystem;

const fs::path kCorpusDir = fs::path(SNOOKIE_TEST_DATA_DIR) / "malformed";

std::vector<fs::path> corpus_files() {
  std::vector<fs::path> files;
  if (!fs::is_directory(kCorpusDir)) return files;
  for (const fs::directory_entry& e : fs::directory_iterator(kCorpusDir)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

struct Expectation {
  std::vector<std::string> fragments;
  std::optional<std::string> key;
  std::optional<int> line, column;
  std::optional<std::string> file;
};

// Reads the directives from the leading comment lines.
Expectation read_expectation(const fs::path& file) {
  Expectation x;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
    auto value = [&](const std::string& name) -> std::optional<std::string> {
      const std::string prefix = "# " + name + ": ";
      if (line.rfind(prefix, 0) != 0) return std::nullopt;
      return line.substr(prefix.size());
    };
    if (auto v = value("expect")) x.fragments.push_back(*v);
    if (auto v = value("key")) x.key = *v;
    if (auto v = value("line")) x.line = std::stoi(*v);
    if (auto v = value("column")) x.column = std::stoi(*v);
    if (auto v = value("file")) x.file = *v;
  }
  return x;
}

class MalformedWorld : public testing::TestWithParam<fs::path> {};

TEST_P(MalformedWorld, FailsWithALocatedMessage) {
  const fs::path& file = GetParam();
  const Expectation x = read_expectation(file);
  ASSERT_FALSE(x.fragments.empty()) << file << " has no `# expect:` line";
  try {
    (void)load_world(file);
    FAIL() << file << " loaded without an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    SCOPED_TRACE(what);
    for (const std::string& f : x.fragments) EXPECT_NE(what.find(f), std::string::npos) << f;
    // The message starts with the file it is about, followed by the position.
    if (x.file) {
      EXPECT_NE(e.file().find(*x.file), std::string::npos);
      EXPECT_NE(e.file(), file.string());
    } else {
      EXPECT_EQ(e.file(), file.string());
    }
    EXPECT_EQ(what.rfind(e.file(), 0), 0U);
    if (x.line && *x.line == 0) {
      EXPECT_EQ(e.line(), 0);
    } else {
      EXPECT_GT(e.line(), 0);
      EXPECT_GT(e.column(), 0);
      EXPECT_NE(what.find(e.file() + ":" + std::to_string(e.line()) + ":" +
                          std::to_string(e.column()) + ": "),
                std::string::npos);
      if (x.line) {
        EXPECT_EQ(e.line(), *x.line);
      }
      if (x.column) {
        EXPECT_EQ(e.column(), *x.column);
      }
    }
    if (x.key) {
      EXPECT_EQ(e.key(), *x.key);
      EXPECT_NE(what.find("key '" + *x.key + "': "), std::string::npos);
    }
  } catch (const std::exception& e) {
    FAIL() << file << " threw something other than Error: " << e.what();
  }
}

std::string test_name(const testing::TestParamInfo<fs::path>& info) {
  std::string name = info.param.stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Malformed, MalformedWorld, testing::ValuesIn(corpus_files()), test_name);

TEST(MalformedCorpus, HasAtLeastThirtyFiles) { EXPECT_GE(corpus_files().size(), 30U); }

TEST(MalformedCorpus, MissingWorldFileIsAnInputError) {
  const fs::path file = kCorpusDir / "no_such_world.yaml";
  try {
    (void)load_world(file);
    FAIL() << "loaded a file that does not exist";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace snookie::world
