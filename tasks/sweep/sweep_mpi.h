// The sweep's MPI transport: under mpirun or srun, rank 0 runs the sweep engine of sweep.h and
// hands its trials to its own worker threads and, in batches, to those of the other ranks;
// only rank 0 touches DIR. Built only with CAC_WITH_MPI; the MPI calls themselves are in the
// plugin libcac_mpi.so, loaded only here (docs/sweep.md, "Clusters").
#pragma once

#include <string>

#include "cac/tasks/sweep/mpi_transport.h"
#include "cac/tasks/sweep/sweep.h"

namespace cac::tasks::mpi {

// Whether an MPI launcher (mpirun, srun --mpi=pmix) started this process, read from the
// environment: a plain `cac sweep` never initialises MPI and behaves as a threaded build.
bool launched_by_mpi();

// MPI initialised with MPI_THREAD_MULTIPLE (every worker thread talks to rank 0), finalised
// on destruction. One per process. Loads the plugin libcac_mpi.so (mpi_load.h); throws
// RuntimeFailure if it cannot or the library lacks thread support.
class Job {
 public:
  Job();
  ~Job();
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // The plugin's MPI calls.
  const CacMpiTransport& transport() const { return mpi_; }
  // Rank 0's `text` on every rank (the sweep plan, so that no other rank reads DIR).
  std::string broadcast(const std::string& text) const;
  // MPI_Finalize, once (the destructor calls it if this did not): no MPI call may follow.
  void finalize();

 private:
  const CacMpiTransport& mpi_;
  bool finalized_ = false;
  int rank_ = 0;
  int size_ = 1;
};

// Rank 0: runs the plan as run_sweep does, on threads_per_rank worker threads here and as many
// on every other rank (which must be in serve_trials), those fed by one dispatcher thread here:
// each remote thread is kept about 50 ms of trial time ahead (a window of trials sized from its
// mean trial time), so long and short trials balance and no thread waits for rank 0. Every
// record that reaches rank 0 is in the journal at once: if another rank dies, mpirun kills this
// one too, and --resume then loses no such trial. A signal stops every rank; rank 0 waits at
// most half a second for the others' last records, then writes DIR. Tells the other ranks to
// stop, also when it throws.
SweepRun coordinate(const Job& job, const SweepPlan& plan, SweepOptions options,
                    int threads_per_rank, const TrialFn& trial);

// Ranks > 0: run the trials rank 0 sends on `threads` threads, send back their records in
// batches (and the error a trial threw, or the signal that stopped them), until rank 0 says
// stop, a signal arrives or a trial fails.
void serve_trials(const Job& job, const SweepPlan& plan, int threads, const TrialFn& trial);

}  // namespace cac::tasks::mpi
