// `snookie batch run` over the processes mpirun starts (OpenMPI, docs/batch.md): rank 0 writes
// the one results file and hands runs out one at a time as the other ranks ask for them
// (dynamic distribution: a slow rank takes fewer); each other rank runs what it is given and
// sends the row back. Only mpi_batch.cc includes mpi.h.
#pragma once

#include <string>

#include "batch/batch_run.h"
#include "world/field_spec.h"

namespace snookie::cli::mpi {

// Whether mpirun (or another MPI launcher) started this process: its environment says so.
bool launched();

#ifdef SNOOKIE_HAVE_MPI
// MPI_Init_thread (funneled: only the thread that made it calls MPI) and MPI_Finalize.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank with `code` (a rank that fails alone would leave the others waiting).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
};

// Rank 0's side: hands runs to the other ranks as they ask, with the runs per point in force
// (they stratify the latin hypercube's draws), and brings their rows back; a rank whose spec is
// not `spec_sha256` is an error.
batch::RemoteRuns coordinator(const Session& session, const std::string& spec_sha256,
                              long runs_per_point);

// Another rank's side: asks rank 0 for runs until told to stop, and runs each.
void serve_runs(world::FieldSpec spec, const std::string& spec_sha256);
#endif

}  // namespace snookie::cli::mpi
