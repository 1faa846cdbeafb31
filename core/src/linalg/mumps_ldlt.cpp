// MUMPS LDL' with inertia (mumps_ldlt.h). Compiled only when the core is built with MUMPS.
#ifdef ORISTUDIO_HAVE_MUMPS
#include "linalg/mumps_ldlt.h"

#include <dmumps_c.h>

#include <cstring>
#include <vector>

namespace oristudio {
namespace detail {

namespace {
constexpr int kUseCommWorld = -987654;  // MUMPS' Fortran MPI_COMM_WORLD (the sequential stub's)
// ICNTL(i) / INFOG(i) / CNTL(i) in MUMPS' 1-based numbering.
MUMPS_INT& icntl(DMUMPS_STRUC_C& id, int i) { return id.icntl[i - 1]; }
MUMPS_INT infog(const DMUMPS_STRUC_C& id, int i) { return id.infog[i - 1]; }
}  // namespace

struct MumpsLdlt::Impl {
  DMUMPS_STRUC_C id;
  bool started = false, analysed = false, factorized = false;
  std::vector<MUMPS_INT> irn, jcn;  // 1-based coordinates of the lower triangle
  std::vector<int> from;            // value k of MUMPS' array = A.valuePtr()[from[k]]
  std::vector<double> a, rhs;

  Impl() {
    std::memset(&id, 0, sizeof(id));
    id.comm_fortran = kUseCommWorld;
    id.par = 1;  // the host works (sequential)
    id.sym = 2;  // general symmetric: LDL' with 1x1 and 2x2 pivots
    id.job = -1;
    dmumps_c(&id);
    started = id.infog[0] >= 0;
    if (!started) return;
    icntl(id, 1) = -1;  // no error, diagnostic or global output
    icntl(id, 2) = -1;
    icntl(id, 3) = -1;
    icntl(id, 4) = 0;
    icntl(id, 7) = 5;    // ordering: METIS, as CHOLMOD's (MUMPS' automatic choice: docs/performance.md)
    icntl(id, 14) = 40;  // 40 % extra working space: delayed pivots of indefinite tangents
  }
  ~Impl() {
    if (!started) return;
    id.job = -2;
    dmumps_c(&id);
  }
  void run(int job) {
    id.job = job;
    dmumps_c(&id);
  }
};

MumpsLdlt::MumpsLdlt() : impl_(new Impl) {}
MumpsLdlt::~MumpsLdlt() = default;

bool MumpsLdlt::analyze(const Eigen::SparseMatrix<double>& A) {
  Impl& m = *impl_;
  m.analysed = m.factorized = false;
  if (!m.started) {
    error_ = "MUMPS could not be initialized";
    return false;
  }
  m.irn.clear();
  m.jcn.clear();
  m.from.clear();
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  for (int j = 0; j < A.cols(); ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k)
      if (inner[k] >= j) {
        m.irn.push_back(inner[k] + 1);
        m.jcn.push_back(j + 1);
        m.from.push_back(k);
      }
  m.a.assign(m.from.size(), 0.0);
  m.id.n = static_cast<MUMPS_INT>(A.rows());
  m.id.nnz = static_cast<MUMPS_INT8>(m.from.size());
  m.id.irn = m.irn.data();
  m.id.jcn = m.jcn.data();
  m.id.a = m.a.data();
  m.run(1);
  if (infog(m.id, 1) < 0) {
    error_ = "MUMPS analysis failed (INFOG(1) = " + std::to_string(infog(m.id, 1)) + ")";
    return false;
  }
  m.analysed = true;
  return true;
}

bool MumpsLdlt::factorize(const Eigen::SparseMatrix<double>& A) {
  Impl& m = *impl_;
  m.factorized = false;
  negative_ = -1;
  if (!m.analysed) return false;
  const double* v = A.valuePtr();
  for (size_t k = 0; k < m.from.size(); ++k) m.a[k] = v[m.from[k]];
  m.id.a = m.a.data();
  for (int attempt = 0; attempt < 3; ++attempt) {
    m.run(2);
    const int e = infog(m.id, 1);
    // -8, -9, -11, -14, -17...: workspace too small for the delayed pivots: enlarge, retry.
    if (e == -8 || e == -9 || e == -11 || e == -14) {
      icntl(m.id, 14) *= 2;
      continue;
    }
    if (e < 0) {
      error_ = "MUMPS factorization failed (INFOG(1) = " + std::to_string(e) + ")";
      return false;
    }
    m.factorized = true;
    negative_ = infog(m.id, 12);
    flops_ = m.id.rinfog[2];  // RINFOG(3)
    return true;
  }
  error_ = "MUMPS factorization ran out of working space";
  return false;
}

bool MumpsLdlt::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  Impl& m = *impl_;
  if (!m.factorized || b.size() != m.id.n) return false;
  m.rhs.assign(b.data(), b.data() + b.size());
  m.id.rhs = m.rhs.data();
  m.id.nrhs = 1;
  m.id.lrhs = m.id.n;
  m.run(3);
  if (infog(m.id, 1) < 0) return false;
  x = Eigen::Map<const Eigen::VectorXd>(m.rhs.data(), b.size());
  return true;
}

}  // namespace detail
}  // namespace oristudio
#endif
