// MPI sessions and the rank-0 scheduler (mpi_session.h).
//
// Every call is made through the profiling names (PMPI_*), which the MPI standard defines as the
// same functions: the sequential MUMPS that the core may link (libmumps_common_seq) defines
// MPI_Init, MPI_Comm_rank, MPI_Finalize and MPI_Wtime stubs of its own, and whichever library the
// dynamic linker meets first would answer an MPI_* call. OpenMPI defines PMPI_*, the stub does not.
#include "ensemble/mpi_session.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#if ORISTUDIO_HAVE_MPI
// The C API only (OpenMPI would pull in its deprecated C++ bindings, which MPI::MPI_C does not link).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <mutex>
#include <thread>
#endif

namespace oristudio::studio {

namespace {

// The number of processes an MPI launcher started (0: not started by one).
int launched_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"})
    if (const char* e = std::getenv(v)) return std::max(1, std::atoi(e));
  if (std::getenv("PMIX_RANK") || std::getenv("PMI_RANK")) return 1;
  return 0;
}

}  // namespace

#if ORISTUDIO_HAVE_MPI

namespace {
constexpr int kTagResult = 1;  // rank > 0 -> 0: the last result ("" for none), asking for a case
constexpr int kTagAssign = 2;  // 0 -> rank: the case id, -1 to stop
}  // namespace

MpiSession::MpiSession(int* argc, char*** argv) {
  const int expected = launched_size();
  if (expected == 0) return;
  int provided = 0;
  PMPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided);
  active_ = true;
  threads_ = provided >= MPI_THREAD_SERIALIZED;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  PMPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (size_ != expected)
    error_ = "the MPI launcher started " + std::to_string(expected) + " processes but MPI reports " +
             std::to_string(size_) + " (another MPI library than the launcher's?)";
}

MpiSession::~MpiSession() {
  if (active_) PMPI_Finalize();
}

int MpiSession::broadcast(int value) const {
  if (active_) PMPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

void mpi_run_cases(const MpiSession& mpi, const std::vector<int>& todo, const CaseRunner& run, const CaseDone& done) {
  std::mutex m;
  size_t next = 0;
  bool stop = false;
  auto take = [&]() {
    std::lock_guard<std::mutex> lock(m);
    return stop || next >= todo.size() ? -1 : todo[next++];
  };
  auto record = [&](const CaseResult& r) {
    std::lock_guard<std::mutex> lock(m);
    if (!done(r)) stop = true;
  };
  auto schedule = [&] {
    int active = mpi.size() - 1;
    while (active > 0) {
      int flag = 0;
      MPI_Status st;
      PMPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &st);
      if (!flag) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      int n = 0;
      PMPI_Get_count(&st, MPI_CHAR, &n);
      std::string buf(static_cast<size_t>(n), '\0');
      PMPI_Recv(buf.data(), n, MPI_CHAR, st.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (n > 0) record(CaseResult::from_json(nlohmann::json::parse(buf)));
      int id = take();
      PMPI_Send(&id, 1, MPI_INT, st.MPI_SOURCE, kTagAssign, MPI_COMM_WORLD);
      if (id < 0) --active;
    }
  };
  if (!mpi.threads()) {
    schedule();
    return;
  }
  std::thread scheduler(schedule);
  for (int id = take(); id >= 0; id = take()) record(run(id));
  scheduler.join();
}

void mpi_worker(const MpiSession&, const CaseRunner& run) {
  std::string payload;
  for (;;) {
    PMPI_Send(payload.data(), static_cast<int>(payload.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
    int id = -1;
    PMPI_Recv(&id, 1, MPI_INT, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (id < 0) return;
    payload = run(id).to_json().dump();
  }
}

#else  // built without MPI: serial only

MpiSession::MpiSession(int*, char***) {
  const int n = launched_size();
  if (n > 1)
    error_ = "this oristudio was built without MPI (ORISTUDIO_MPI=OFF or no MPI found), so each of the " +
             std::to_string(n) +
             " processes the launcher started would run the whole ensemble: run it without "
             "mpirun, or rebuild with MPI";
}
MpiSession::~MpiSession() = default;
int MpiSession::broadcast(int value) const { return value; }
void mpi_run_cases(const MpiSession&, const std::vector<int>& todo, const CaseRunner& run, const CaseDone& done) {
  for (int id : todo)
    if (!done(run(id))) return;
}
void mpi_worker(const MpiSession&, const CaseRunner&) {}

#endif

}  // namespace oristudio::studio
