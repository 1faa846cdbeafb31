// Symmetric factorization backends behind one interface (linear_solver.h).
#include "linalg/linear_solver.h"

#include <Eigen/SparseCholesky>
#include <chrono>
#include <cmath>
#include <cstring>
#include <vector>

#ifdef ORISTUDIO_HAVE_CHOLMOD
#include <cholmod.h>
#endif
#include "linalg/mumps_ldlt.h"

namespace oristudio {

const char* to_string(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::Auto:
      return "auto";
    case LinearSolverKind::DenseLDLT:
      return "dense";
    case LinearSolverKind::SimplicialLDLT:
      return "simplicial";
    case LinearSolverKind::Cholmod:
      return "cholmod";
    case LinearSolverKind::Mumps:
      return "mumps";
  }
  return "auto";
}

bool parse_linear_solver(const std::string& name, LinearSolverKind* kind) {
  LinearSolverKind k;
  if (name == "auto")
    k = LinearSolverKind::Auto;
  else if (name == "dense" || name == "dense-ldlt")
    k = LinearSolverKind::DenseLDLT;
  else if (name == "simplicial" || name == "simplicial-ldlt" || name == "eigen")
    k = LinearSolverKind::SimplicialLDLT;
  else if (name == "cholmod")
    k = LinearSolverKind::Cholmod;
  else if (name == "mumps")
    k = LinearSolverKind::Mumps;
  else
    return false;
  if (kind) *kind = k;
  return true;
}

bool cholmod_available() {
#ifdef ORISTUDIO_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

bool mumps_available() {
#ifdef ORISTUDIO_HAVE_MUMPS
  return true;
#else
  return false;
#endif
}

LinearSolverKind resolve_linear_solver(LinearSolverKind kind, int n, const LinearSolverPolicy& policy) {
  if (kind == LinearSolverKind::Auto) {
    if (n <= policy.dense_max_dofs) return LinearSolverKind::DenseLDLT;
    if (n >= policy.cholmod_min_dofs && cholmod_available()) return LinearSolverKind::Cholmod;
    return LinearSolverKind::SimplicialLDLT;
  }
  if (kind == LinearSolverKind::Cholmod && !cholmod_available()) return LinearSolverKind::SimplicialLDLT;
  if (kind == LinearSolverKind::Mumps && !mumps_available()) return LinearSolverKind::SimplicialLDLT;
  return kind;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

#ifdef ORISTUDIO_HAVE_CHOLMOD
namespace {

// CHOLMOD state: one common block, a supernodal LLT factor and (lazily) a simplicial LDL'
// factor analysed on the LLT's ordering, for indefinite matrices.
struct Cholmod {
  cholmod_common c;
  cholmod_factor* llt = nullptr;
  cholmod_factor* ldl = nullptr;
  cholmod_factor* last = nullptr;       // the factor of the last successful factorization
  double llt_flops = 0, ldl_flops = 0;  // Common::fl of each factor's analysis
  Cholmod() {
    cholmod_start(&c);
    c.print = 0;
    c.error_handler = nullptr;  // failures are reported through the return values
    c.supernodal = CHOLMOD_SUPERNODAL;
    c.final_asis = 1;
    // Orderings: AMD and METIS nested dissection, the one with the least fill wins. METIS
    // halves the flops of the sheets' tangents from about 20 000 dofs on (docs/performance.md).
    c.nmethods = 2;
    c.method[0].ordering = CHOLMOD_AMD;
    c.method[1].ordering = CHOLMOD_METIS;
  }
  ~Cholmod() {
    reset();
    cholmod_finish(&c);
  }
  void reset() {
    if (llt) cholmod_free_factor(&llt, &c);
    if (ldl) cholmod_free_factor(&ldl, &c);
    llt = ldl = last = nullptr;
  }
  Cholmod(const Cholmod&) = delete;
  Cholmod& operator=(const Cholmod&) = delete;
};

// A view of a compressed Eigen matrix as a symmetric (lower) CHOLMOD matrix: no copy.
cholmod_sparse view(const Eigen::SparseMatrix<double>& A) {
  cholmod_sparse s;
  std::memset(&s, 0, sizeof(s));
  s.nrow = A.rows();
  s.ncol = A.cols();
  s.nzmax = A.nonZeros();
  s.p = const_cast<int*>(A.outerIndexPtr());
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.x = const_cast<double*>(A.valuePtr());
  s.stype = -1;  // symmetric, lower triangle stored (the upper one is ignored)
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

}  // namespace
#endif

struct SymmetricSolver::Impl {
  LinearSolverKind requested = LinearSolverKind::Auto;
  LinearSolverPolicy policy;
  LinearSolverKind kind = LinearSolverKind::Auto;  // resolved backend for the current pattern
  std::string backend;
  LinearSolverStats stats;
  bool have_pattern = false, ok = false, indefinite = false;
  int negative = -1;  // negative pivots of the last factorization (-1: unknown)
  // The last LLT attempt failed (K_ff indefinite): go straight to LDL' while that lasts, so
  // unstable stretches of a path do not pay for a failed LLT every iteration.
  bool prefer_ldl = false;
  // The analysed pattern.
  int n = -1;
  std::vector<int> outer, inner;

  // Dense.
  Eigen::LLT<Eigen::MatrixXd> dllt;
  Eigen::LDLT<Eigen::MatrixXd> dldlt;
  bool dense_ldlt = false;
  // Eigen simplicial.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> sldlt;
#ifdef ORISTUDIO_HAVE_CHOLMOD
  std::unique_ptr<Cholmod> cm;
#endif
#ifdef ORISTUDIO_HAVE_MUMPS
  // MUMPS: the backend of kind Mumps, or CHOLMOD's LDL' from policy.mumps_min_dofs (analysed
  // at the first indefinite matrix).
  std::unique_ptr<detail::MumpsLdlt> mumps;
  bool mumps_analysed = false;
#endif
  bool last_mumps = false;  // the last successful factorization is MUMPS'
  double flops = 0;         // floating-point operations of the last factorization (stats)

  bool same_pattern(const Eigen::SparseMatrix<double>& A) const {
    if (!have_pattern || A.rows() != n || A.cols() != n) return false;
    if (static_cast<size_t>(A.nonZeros()) != inner.size()) return false;
    return std::memcmp(outer.data(), A.outerIndexPtr(), sizeof(int) * (n + 1)) == 0 &&
           std::memcmp(inner.data(), A.innerIndexPtr(), sizeof(int) * inner.size()) == 0;
  }

  void analyze(const Eigen::SparseMatrix<double>& A) {
    const auto t0 = Clock::now();
    n = static_cast<int>(A.rows());
    outer.assign(A.outerIndexPtr(), A.outerIndexPtr() + n + 1);
    inner.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
    have_pattern = true;
    kind = resolve_linear_solver(requested, n, policy);
#ifdef ORISTUDIO_HAVE_MUMPS
    mumps_analysed = false;
    if (kind == LinearSolverKind::Mumps && !analyze_mumps(A)) kind = LinearSolverKind::SimplicialLDLT;
#endif
    if (kind == LinearSolverKind::SimplicialLDLT) sldlt.analyzePattern(A);
#ifdef ORISTUDIO_HAVE_CHOLMOD
    if (kind == LinearSolverKind::Cholmod) {
      if (!cm) cm.reset(new Cholmod);
      cm->reset();
      cholmod_sparse s = view(A);
      cm->c.supernodal = CHOLMOD_SUPERNODAL;
      cm->llt = cholmod_analyze(&s, &cm->c);
      cm->llt_flops = cm->c.fl;
      if (!cm->llt) kind = LinearSolverKind::SimplicialLDLT, sldlt.analyzePattern(A);
    }
#endif
    ++stats.analyses;
    stats.analysis_seconds += since(t0);
  }

#ifdef ORISTUDIO_HAVE_MUMPS
  bool analyze_mumps(const Eigen::SparseMatrix<double>& A) {
    if (!mumps) mumps.reset(new detail::MumpsLdlt);
    mumps_analysed = mumps->analyze(A);
    return mumps_analysed;
  }
  // MUMPS' LDL' of A, analysed on first use (timed as an analysis). Sets the inertia.
  bool mumps_ldlt(const Eigen::SparseMatrix<double>& A) {
    if (!mumps_analysed) {
      const auto t0 = Clock::now();
      const bool good = analyze_mumps(A);
      ++stats.analyses;
      stats.analysis_seconds += since(t0);
      if (!good) return false;
    }
    ++stats.factorizations;
    backend = "mumps-ldlt";
    if (!mumps->factorize(A)) return false;
    negative = mumps->negative_pivots();
    flops = mumps->flops();
    indefinite = negative > 0;
    last_mumps = true;
    return true;
  }
#endif
  // Auto's CHOLMOD falls back to MUMPS for an indefinite matrix from policy.mumps_min_dofs; an
  // explicit Cholmod stays CHOLMOD's throughout (the comparison of docs/performance.md).
  bool use_mumps_ldlt() const {
    return mumps_available() && requested == LinearSolverKind::Auto && n >= policy.mumps_min_dofs;
  }

#ifdef ORISTUDIO_HAVE_CHOLMOD
  // LDL' on the supernodal factor's ordering (no second ordering run).
  bool cholmod_ldl(const Eigen::SparseMatrix<double>& A) {
    cholmod_sparse s = view(A);
    Cholmod& C = *cm;
    if (!C.ldl) {
      const auto t0 = Clock::now();
      const int nmethods = C.c.nmethods, ordering = C.c.method[0].ordering, postorder = C.c.postorder;
      C.c.nmethods = 1;
      C.c.method[0].ordering = CHOLMOD_GIVEN;
      C.c.postorder = 0;
      C.c.supernodal = CHOLMOD_SIMPLICIAL;
      C.ldl = cholmod_analyze_p(&s, static_cast<int*>(C.llt->Perm), nullptr, 0, &C.c);
      C.ldl_flops = C.c.fl;
      C.c.nmethods = nmethods;
      C.c.method[0].ordering = ordering;
      C.c.postorder = postorder;
      ++stats.analyses;
      stats.analysis_seconds += since(t0);
      if (!C.ldl) return false;
    }
    // Simplicial LDL' (not LL'): final_ll = 0 keeps D, whose signs give the inertia.
    C.c.final_ll = 0;
    const int good = ::cholmod_factorize(&s, C.ldl, &C.c);
    C.c.supernodal = CHOLMOD_SUPERNODAL;
    ++stats.factorizations;
    if (!good || C.ldl->minor < C.ldl->n || C.ldl->is_ll) return false;
    const int* Lp = static_cast<const int*>(C.ldl->p);
    const double* Lx = static_cast<const double*>(C.ldl->x);
    indefinite = false;
    int neg = 0;
    for (size_t j = 0; j < C.ldl->n; ++j) {
      const double d = Lx[Lp[j]];
      if (!(d > 0)) indefinite = true;
      if (d < 0) ++neg;
      if (!std::isfinite(d)) return false;
    }
    negative = neg;
    C.last = C.ldl;
    flops = C.ldl_flops;
    backend = "cholmod-simplicial-ldl";
    return true;
  }

  // The LDL' of an indefinite matrix: MUMPS from policy.mumps_min_dofs, else CHOLMOD's.
  bool indefinite_ldl(const Eigen::SparseMatrix<double>& A) {
#ifdef ORISTUDIO_HAVE_MUMPS
    if (use_mumps_ldlt()) return mumps_ldlt(A);
#endif
    return cholmod_ldl(A);
  }

  bool factorize_cholmod(const Eigen::SparseMatrix<double>& A, bool definite_only) {
    cholmod_sparse s = view(A);
    Cholmod& C = *cm;
    C.last = nullptr;
    if (prefer_ldl && !definite_only) {
      if (indefinite_ldl(A)) {
        prefer_ldl = indefinite;
        return true;
      }
      prefer_ldl = false;
    }
    C.c.supernodal = CHOLMOD_SUPERNODAL;
    const int good = ::cholmod_factorize(&s, C.llt, &C.c);
    ++stats.factorizations;
    if (good && C.llt->minor == C.llt->n) {
      indefinite = false;
      negative = 0;
      C.last = C.llt;
      flops = C.llt_flops;
      backend = "cholmod-supernodal-llt";
      return true;
    }
    // Not positive definite (or singular).
    indefinite = true;
    backend = "cholmod-supernodal-llt";
    if (definite_only) return false;
    ++stats.fallbacks;
    prefer_ldl = true;
    return indefinite_ldl(A);
  }
#endif

  bool factorize(const Eigen::SparseMatrix<double>& A, bool definite_only) {
    ok = false;
    indefinite = false;
    negative = -1;
    last_mumps = false;
    flops = 0;
    if (!same_pattern(A)) analyze(A);
    const auto t0 = Clock::now();
    switch (kind) {
      case LinearSolverKind::DenseLDLT: {
        const Eigen::MatrixXd M(A);
        flops = static_cast<double>(n) * n * n / 3;
        dense_ldlt = false;
        if (!(prefer_ldl && !definite_only)) {
          dllt.compute(M);
          ++stats.factorizations;
          if (dllt.info() == Eigen::Success) {
            ok = true;
            negative = 0;
            prefer_ldl = false;
            backend = "dense-llt";
            break;
          }
          indefinite = true;
          backend = "dense-llt";
          if (definite_only) break;
          ++stats.fallbacks;
        }
        dldlt.compute(M);
        ++stats.factorizations;
        dense_ldlt = true;
        backend = "dense-ldlt";
        if (dldlt.info() != Eigen::Success) break;
        indefinite = (dldlt.vectorD().array() <= 0).any();
        negative = static_cast<int>((dldlt.vectorD().array() < 0).count());
        prefer_ldl = indefinite;
        ok = dldlt.vectorD().allFinite() && (dldlt.vectorD().array() != 0).all();
        break;
      }
      case LinearSolverKind::Mumps:
#ifdef ORISTUDIO_HAVE_MUMPS
        ok = mumps_ldlt(A) && !(definite_only && indefinite);
        break;
#endif
      case LinearSolverKind::Cholmod:
#ifdef ORISTUDIO_HAVE_CHOLMOD
        if (kind == LinearSolverKind::Cholmod) {
          ok = factorize_cholmod(A, definite_only);
          break;
        }
#endif
      case LinearSolverKind::SimplicialLDLT:
      case LinearSolverKind::Auto:
        sldlt.factorize(A);
        ++stats.factorizations;
        backend = "simplicial-ldlt";
        if (sldlt.info() != Eigen::Success) break;
        indefinite = (sldlt.vectorD().array() <= 0).any();
        negative = static_cast<int>((sldlt.vectorD().array() < 0).count());
        ok = !(definite_only && indefinite);
        break;
    }
    const double seconds = since(t0);
    stats.factorization_seconds += seconds;
    if (indefinite) {
      ++stats.indefinite_factorizations;
      stats.indefinite_seconds += seconds;
    }
    if (ok) {
      stats.factorization_flops += flops;
      if (indefinite) stats.indefinite_flops += flops;
    }
    return ok;
  }

  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    if (!ok) return false;
    const auto t0 = Clock::now();
    bool good = true;
#ifdef ORISTUDIO_HAVE_MUMPS
    if (last_mumps) {
      good = mumps->solve(b, x);
      ++stats.solves;
      stats.solve_seconds += since(t0);
      return good && x.allFinite();
    }
#endif
    switch (kind) {
      case LinearSolverKind::Mumps:
      case LinearSolverKind::DenseLDLT:
        if (dense_ldlt)
          x = dldlt.solve(b);
        else
          x = dllt.solve(b);
        break;
      case LinearSolverKind::Cholmod:
#ifdef ORISTUDIO_HAVE_CHOLMOD
      {
        cholmod_dense bd;
        std::memset(&bd, 0, sizeof(bd));
        bd.nrow = b.size();
        bd.ncol = 1;
        bd.nzmax = b.size();
        bd.d = b.size();
        bd.x = const_cast<double*>(b.data());
        bd.xtype = CHOLMOD_REAL;
        bd.dtype = CHOLMOD_DOUBLE;
        cholmod_dense* xd = cholmod_solve(CHOLMOD_A, cm->last, &bd, &cm->c);
        if (!xd) {
          good = false;
          break;
        }
        x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(xd->x), b.size());
        cholmod_free_dense(&xd, &cm->c);
        break;
      }
#endif
      case LinearSolverKind::SimplicialLDLT:
      case LinearSolverKind::Auto:
        x = sldlt.solve(b);
        good = sldlt.info() == Eigen::Success;
        break;
    }
    ++stats.solves;
    stats.solve_seconds += since(t0);
    return good && x.allFinite();
  }
};

SymmetricSolver::SymmetricSolver(LinearSolverKind kind, LinearSolverPolicy policy) : impl_(new Impl) {
  impl_->requested = kind;
  impl_->policy = policy;
}
SymmetricSolver::~SymmetricSolver() = default;
SymmetricSolver::SymmetricSolver(SymmetricSolver&&) noexcept = default;
SymmetricSolver& SymmetricSolver::operator=(SymmetricSolver&&) noexcept = default;

bool SymmetricSolver::factorize(const Eigen::SparseMatrix<double>& A, bool definite_only) {
  if (!A.isCompressed()) {
    Eigen::SparseMatrix<double> C = A;
    C.makeCompressed();
    return impl_->factorize(C, definite_only);
  }
  return impl_->factorize(A, definite_only);
}
bool SymmetricSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const { return impl_->solve(b, x); }
bool SymmetricSolver::indefinite() const { return impl_->indefinite; }
int SymmetricSolver::negative_pivots() const { return impl_->ok ? impl_->negative : -1; }
LinearSolverKind SymmetricSolver::requested() const { return impl_->requested; }
LinearSolverKind SymmetricSolver::kind() const { return impl_->kind; }
const std::string& SymmetricSolver::backend() const { return impl_->backend; }
const LinearSolverStats& SymmetricSolver::stats() const { return impl_->stats; }

}  // namespace oristudio
