// Running a batch: every (grid point, run) of a field spec, on a pool of threads, each run a
// world of its own drawn from the spec; finished runs go to one writer as they come.
#pragma once

#include <functional>
#include <set>
#include <utility>

#include "batch/run_row.h"
#include "snookie/outcome.h"
#include "world/field_spec.h"

namespace snookie::batch {

// The outcome's columns of a row (outcome to simulated_s) from a finished run's outcome and its
// simulated time [s].
void fill_outcome(RunRow& row, const Outcome& outcome, double simulated_s);

// Runs one run of the spec: its world (the base world with its drawn values), simulated to
// its end. A run whose world cannot be built, or that throws, is a row with outcome `error`.
RunRow run_one(const world::FieldSpec& spec, long point, long run);

// Hands runs to other processes and brings their rows back (MPI: tools/snookie/mpi_batch.cc):
// called on the writing thread about every millisecond while a batch runs. `take` gives the next
// run not yet started (false when none is left); `deliver` passes a finished row on to be written.
// Returns whether any of theirs is still out.
using TakeRun = std::function<bool(long& point, long& run)>;
using DeliverRow = std::function<void(RunRow row)>;
using RemoteRuns = std::function<bool(const TakeRun& take, const DeliverRow& deliver)>;

struct BatchOptions {
  long runs_per_point = 0;  // 0: the spec's
  int jobs = 1;             // threads
  // A shard of the batch (scheduler job arrays): the runs whose index point·R + run (R runs
  // per point) is `shard` modulo `shards`.
  long shard = 0, shards = 1;
  RemoteRuns remote;  // when set, other processes take runs too
};

// Whether run `run` at grid point `point` belongs to the options' shard.
bool in_shard(const BatchOptions& options, long runs_per_point, long point, long run);

// Runs every run of the shard not in `done` ((point, run) pairs) on `jobs` threads (and through
// `remote`), handing each finished row to `write` on the calling thread (so that one thread
// writes), in the order they finish.
// `progress` (when set) is called on the calling thread about once a second and at the end
// with the rows written and the total.
void run_batch(const world::FieldSpec& spec, const BatchOptions& options,
               const std::set<std::pair<long, long>>& done,
               const std::function<void(const RunRow&)>& write,
               const std::function<void(long written, long total)>& progress = {});

}  // namespace snookie::batch
