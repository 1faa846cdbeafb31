#pragma once
// MPI for ensembles (docs/ensembles.md), optional at build time (ORISTUDIO_MPI). MPI is
// initialized only when the process was started by an MPI launcher (mpirun, mpiexec, srun): the
// same binary run alone is serial and never touches MPI.
//
// The scheduler: rank 0 hands out cases one at a time, on request (dynamic load balancing: the
// cases of an ensemble differ in cost by orders of magnitude); a rank asks for the next case
// with the result of its last one, which rank 0 records (it writes every table). Rank 0 runs
// cases too, in its main thread, while a second thread of rank 0 answers the other ranks (the
// only thread that calls MPI: MPI_THREAD_SERIALIZED); it polls (MPI_Iprobe, then a 2 ms sleep)
// so that it takes no core from the cases.
#include <string>
#include <vector>

#include "ensemble/ensemble.h"

namespace oristudio::studio {

class MpiSession {
 public:
  /// Initializes MPI if launched by an MPI launcher and built with MPI. A launch of N > 1
  /// processes that this build cannot join (no MPI) is an error(), on every process.
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Why this process cannot take part ("" if it can).
  const std::string& error() const { return error_; }
  /// Rank 0 may run cases in its main thread while a second thread answers the others
  /// (MPI_THREAD_SERIALIZED provided); else rank 0 only schedules.
  bool threads() const { return threads_; }
  /// Rank 0's `value` on every rank (a collective; `value` itself when not active).
  int broadcast(int value) const;

 private:
  bool active_ = false;
  bool threads_ = false;
  int rank_ = 0, size_ = 1;
  std::string error_;
};

/// Rank 0: runs the cases `todo` on every rank (itself included), calling `done` for each result
/// as it arrives (on one thread at a time); when `done` returns false no further case is handed
/// out. Returns when every rank has stopped.
void mpi_run_cases(const MpiSession& mpi, const std::vector<int>& todo, const CaseRunner& run, const CaseDone& done);
/// Ranks > 0: ask rank 0 for cases and run them until it says stop.
void mpi_worker(const MpiSession& mpi, const CaseRunner& run);

}  // namespace oristudio::studio
