// A batch's results in one SQLite file: a `batch` table (the spec, its SHA-256, which snookie
// ran it, when it started) and a `runs` table with a row per finished run, its drawn values
// also in a column per varied key (named by the key path, a number as REAL). One writer, WAL
// journal, every run committed on its own: a batch killed at any moment leaves every finished
// run and nothing half-written, and resuming runs exactly what is missing. The only file that
// includes sqlite3.h.
#pragma once

#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "batch/run_row.h"

namespace snookie::batch {

struct BatchInfo {
  std::string spec, spec_sha256, version, revision, started;
  long grid_points = 0, runs_per_point = 0;
  // The base world as the batch read it, its name and the folder its paths start from: with a
  // row's drawn values, all a replay needs.
  std::string base_world, base_name, base_dir;
  std::string spec_dir;                 // the spec's folder, where its own paths start
  std::vector<std::string> drawn_keys;  // the varied keys: a column of `runs` each
  long shard = 0, shards = 1;           // which shard of the batch the file holds (0 of 1: all)
};

class ResultsStore {
 public:
  // Creates `file` for a new batch; throws snookie::Error (key "-o") if it exists.
  static ResultsStore create(const std::string& file, const BatchInfo& info);
  // Opens an existing batch to go on with it; throws unless it holds a batch of the spec whose
  // SHA-256 is `spec_sha256`.
  static ResultsStore resume(const std::string& file, const std::string& spec_sha256);
  // Opens a finished or running batch for reading.
  static ResultsStore open(const std::string& file);

  ResultsStore(ResultsStore&&) noexcept;
  ResultsStore& operator=(ResultsStore&&) noexcept;
  ~ResultsStore();

  BatchInfo info() const;
  std::set<std::pair<long, long>> finished() const;  // (point, run) of every row
  void write(const RunRow& row);                     // one transaction
  std::vector<RunRow> rows() const;                  // ordered by point, then run

 private:
  struct Impl;
  explicit ResultsStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace snookie::batch
