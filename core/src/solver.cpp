// Newton equilibrium, displacement-controlled path following, stability labels and stable
// tracking (branch switching to the nearby stable equilibrium).
#include "oristudio/solver.h"

#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymShiftSolve.h>
#include <Spectra/SymEigsShiftSolver.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace oristudio {

Eigen::SparseMatrix<double> restrict_to(const Eigen::SparseMatrix<double>& K,
                                        const std::vector<int>& free_dofs) {
  std::vector<int> map(K.rows(), -1);
  for (size_t k = 0; k < free_dofs.size(); ++k) map[free_dofs[k]] = static_cast<int>(k);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(K.nonZeros());
  for (int c = 0; c < K.outerSize(); ++c) {
    if (map[c] < 0) continue;
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      if (map[it.row()] >= 0) t.emplace_back(map[it.row()], map[c], it.value());
  }
  const int n = static_cast<int>(free_dofs.size());
  Eigen::SparseMatrix<double> R(n, n);
  R.setFromTriplets(t.begin(), t.end());
  return R;
}

Eigen::VectorXd gather(const Eigen::VectorXd& v, const std::vector<int>& idx) {
  Eigen::VectorXd r(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) r[k] = v[idx[k]];
  return r;
}

double structure_size(const Model& m) {
  const int nn = m.num_nodes();
  double s = 0;
  for (int c = 0; c < m.dim && nn > 0; ++c) {
    double lo = m.X0[c], hi = m.X0[c];
    for (int k = 0; k < nn; ++k) { lo = std::min(lo, m.X0[k * m.dim + c]); hi = std::max(hi, m.X0[k * m.dim + c]); }
    s = std::max(s, hi - lo);
  }
  return s > 0 ? s : 1.0;
}

namespace {


// Force scale for relative residuals: the reactions at constrained dofs, or, when those vanish
// (an energy-free state), the force that moves a dof by the tolerance-free length scale.
// kmax: max |K_ff(i,i)|.
double force_scale(const Eigen::VectorXd& g, const std::vector<int>& free, double kmax, double size) {
  std::vector<char> isfree(g.size(), 0);
  for (int d : free) isfree[d] = 1;
  double react = 0;
  for (int d = 0; d < g.size(); ++d) if (!isfree[d]) react += g[d] * g[d];
  react = std::sqrt(react);
  return std::max({react, kmax * size, 1e-300});
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// What one solve shares across its Newton iterations, increments and labels: the assembly
// pattern (Assembler) and the symbolic analysis of K_ff (SymmetricSolver).
struct Context {
  Assembler A;
  SymmetricSolver S;
  double size;
  int dense_eigen_max;
  LinearSolverKind kind;
  double eigen_seconds = 0;
  Clock::time_point start = Clock::now();
  Context(const Model& m, const std::vector<int>& free, LinearSolverKind k, int threads, int dense_eigen)
      : A(m, free, threads), S(k), size(structure_size(m)), dense_eigen_max(dense_eigen), kind(k) {}
  const std::vector<int>& free() const { return A.free_dofs(); }

  void report(PathTimings& t) const {
    const LinearSolverStats& st = S.stats();
    t.total_seconds = since(start);
    t.assembly_seconds = A.seconds();
    t.analysis_seconds = st.analysis_seconds;
    t.factorization_seconds = st.factorization_seconds;
    t.solve_seconds = st.solve_seconds;
    t.eigen_seconds = eigen_seconds;
    t.assemblies = A.evaluations();
    t.tangent_assemblies = A.hessian_evaluations();
    t.factorizations = st.factorizations;
    t.fallbacks = st.fallbacks;
    t.threads = A.threads();
    t.free_dofs = static_cast<int>(A.free_dofs().size());
    t.tangent_nonzeros = A.Kff().nonZeros();
    t.linear_solver = S.backend();
  }
};

struct Eval {
  double E = 0;
  Eigen::VectorXd g;
  Eigen::VectorXd r;
  bool finite = true;
};

// `hessian`: also assemble the tangent (speculatively: a full Newton step is usually accepted
// and the next iteration then finds it ready).
Eval evaluate(Context& c, const Eigen::VectorXd& u, bool hessian) {
  Eval e;
  e.E = c.A.evaluate(u, &e.g, hessian);
  e.r = gather(e.g, c.free());
  e.finite = std::isfinite(e.E) && e.g.allFinite();
  return e;
}

// Solves K x = b with the context's factorization; returns false if the factorization fails.
// definite_only: a factorization is only wanted when K is positive definite.
bool factor_solve(SymmetricSolver& S, const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  bool* indefinite = nullptr, bool definite_only = false) {
  const bool ok = S.factorize(K, definite_only);
  if (indefinite) *indefinite = S.indefinite();
  if (!ok) return false;
  return S.solve(b, x);
}

}  // namespace

namespace {

// Newton (or, with `descent`, a shifted Newton with an energy line search that only goes
// downhill, used to leave an unstable equilibrium for a stable one).
Summary newton_solve(Context& c, Eigen::VectorXd& u, const NewtonOptions& opt, bool descent) {
  Summary s;
  const std::vector<int>& free = c.free();
  const double size = c.size;
  if (free.empty()) {
    s.termination = Termination::Converged;
    s.message = "no free degrees of freedom";
    return s;
  }
  double last_step = std::numeric_limits<double>::infinity();
  for (int it = 0; it <= opt.max_iterations; ++it) {
    Eigen::VectorXd g;
    const double E = c.A.evaluate(u, &g, true);
    if (!std::isfinite(E) || !g.allFinite()) {
      s.termination = Termination::Diverged;
      s.iterations = it;
      s.message = "energy or force became non-finite (element inverted or law out of range)";
      const std::string where = c.A.model().first_nonfinite_element(u);
      if (!where.empty()) s.message += " at " + where;
      return s;
    }
    const Eigen::SparseMatrix<double>& Kff = c.A.Kff();
    const Eigen::VectorXd r = gather(g, free);
    const double kdiag = c.A.max_abs_diagonal();
    const double scale = force_scale(g, free, kdiag, size);
    const double rn = r.norm();
    s.residual = rn / scale;
    s.iterations = it;
    const bool small_res = rn <= opt.residual_tolerance * scale;
    const bool small_step = it == 0 || last_step <= opt.correction_tolerance * std::max(size, u.norm());
    if (small_res && small_step) {
      s.termination = Termination::Converged;
      s.message = "converged";
      return s;
    }
    if (it == opt.max_iterations) break;
    Eigen::VectorXd du;
    bool indefinite = false;
    bool ok = factor_solve(c.S, Kff, -r, du, &indefinite, descent);
    if (descent && (indefinite || !ok || du.dot(r) >= 0)) {
      // Shift until the system is positive definite: a step that lowers the energy.
      double mu = std::max(kdiag, 1e-300) * 1e-6;
      for (int tries = 0; tries < 60; ++tries, mu *= 4) {
        ok = factor_solve(c.S, c.A.shifted_Kff(mu), -r, du, &indefinite, true);
        if (ok && !indefinite) break;
      }
    }
    if (!ok) {
      // Singular tangent: fall back to a regularized step rather than stop.
      const double kmax = std::max(kdiag, 1e-300);
      ok = factor_solve(c.S, c.A.shifted_Kff(1e-10 * kmax), -r, du);
      if (!ok) {
        s.termination = Termination::Diverged;
        s.message = "tangent stiffness could not be factorized (singular at a bifurcation or mechanism)";
        return s;
      }
    }
    // Line search: on the residual norm (Newton may converge to any equilibrium) or, in
    // descent mode, on the energy (only stable equilibria attract).
    double alpha = 1.0;
    Eigen::VectorXd trial = u;
    bool accepted = false;
    for (int ls = 0; ls <= (opt.line_search ? opt.max_line_search : 0); ++ls) {
      trial = u;
      for (size_t k = 0; k < free.size(); ++k) trial[free[k]] += alpha * du[k];
      Eval e = evaluate(c, trial, ls == 0);
      if (e.finite) {
        if (descent) {
          if (e.E <= E + 1e-4 * alpha * r.dot(du) + 1e-14 * std::abs(E)) { accepted = true; break; }
        } else if (e.r.norm() <= (1 - 1e-4 * alpha) * rn || rn <= opt.residual_tolerance * scale) {
          accepted = true;
          break;
        }
      }
      if (!opt.line_search) break;
      alpha *= 0.5;
    }
    if (!accepted) {
      // No decrease: take the full (finite) step anyway if it is finite; Newton's basin is
      // not always monotone. Detect non-finite states.
      trial = u;
      alpha = 1.0;
      for (size_t k = 0; k < free.size(); ++k) trial[free[k]] += du[k];
      if (!evaluate(c, trial, true).finite) {
        s.termination = Termination::Diverged;
        s.message = "Newton step leads to a non-finite state and the line search found no decrease";
        return s;
      }
    }
    last_step = alpha * du.norm();
    u = trial;
  }
  s.termination = Termination::StepLimit;
  std::ostringstream m;
  m << "Newton did not converge in " << opt.max_iterations << " iterations (relative residual " << s.residual
    << "); use more increments or raise newton.max_iterations";
  s.message = m.str();
  return s;
}

}  // namespace

namespace detail {

Summary newton(const Model& model, const std::vector<int>& free, Eigen::VectorXd& u,
               const NewtonOptions& opt, bool descent) {
  Context c(model, free, LinearSolverKind::Auto, 0, kDenseEigenMaxDofs);
  return newton_solve(c, u, opt, descent);
}

}  // namespace detail

Summary solve_equilibrium(const Model& model, const BoundaryConditions& bc, const std::vector<int>& free_dofs,
                          Eigen::VectorXd& u, const NewtonOptions& options) {
  return solve_equilibrium(model, bc, free_dofs, u, options, nullptr);
}

Summary solve_equilibrium(const Model& model, const BoundaryConditions& bc, const std::vector<int>& free_dofs,
                          Eigen::VectorXd& u, const NewtonOptions& options, PathTimings* timings) {
  (void)bc;
  Context c(model, free_dofs, LinearSolverKind::Auto, 0, kDenseEigenMaxDofs);
  const Summary s = newton_solve(c, u, options, false);
  if (timings) {
    c.report(*timings);
    timings->newton_iterations = s.iterations;
  }
  return s;
}

namespace {

// (K - sigma I)^-1 for Spectra's shift-invert mode, on the sparse symmetric factorization
// (SymmetricSolver: LDL' where K - sigma I is indefinite).
class ShiftSolve {
 public:
  using Scalar = double;
  ShiftSolve(const Eigen::SparseMatrix<double>& K, LinearSolverKind kind) : K_(K), S_(kind) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    Eigen::SparseMatrix<double> I(K_.rows(), K_.cols());
    I.setIdentity();
    const Eigen::SparseMatrix<double> M = K_ - sigma * I;
    if (!S_.factorize(M)) throw std::invalid_argument("shift-invert: factorization failed");
  }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(x_in, K_.rows());
    Eigen::VectorXd y;
    if (!S_.solve(b, y)) throw std::invalid_argument("shift-invert: solve failed");
    Eigen::Map<Eigen::VectorXd>(y_out, K_.rows()) = y;
  }

 private:
  const Eigen::SparseMatrix<double>& K_;
  mutable SymmetricSolver S_;
};

void dense_eigenpairs(const Eigen::SparseMatrix<double>& Kff, int count, Eigen::VectorXd* values, Eigen::MatrixXd* vectors) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(Kff), vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
  if (values) *values = es.eigenvalues().head(count);
  if (vectors) *vectors = es.eigenvectors().leftCols(count);
}

template <class Op>
bool lanczos(Op& op, int n, int count, double sigma, Eigen::VectorXd* values, Eigen::MatrixXd* vectors) {
  Spectra::SymEigsShiftSolver<Op> eigs(op, count, std::min(n, std::max(2 * count + 1, 20)), sigma);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful) return false;
  if (values) *values = eigs.eigenvalues();
  if (vectors) *vectors = eigs.eigenvectors();
  return true;
}

}  // namespace

void lowest_eigenpairs(const Eigen::SparseMatrix<double>& Kff, int count, Eigen::VectorXd* values, Eigen::MatrixXd* vectors,
                       int dense_max_dofs, LinearSolverKind solver) {
  const int n = static_cast<int>(Kff.rows());
  count = std::min(count, n);
  if (n == 0) {
    if (values) values->resize(0);
    if (vectors) vectors->resize(0, 0);
    return;
  }
  if (n <= dense_max_dofs || count >= n - 1) {
    dense_eigenpairs(Kff, count, values, vectors);
    return;
  }
  // Large systems: shift-invert Lanczos around a shift just below zero finds the eigenvalues
  // nearest zero, which decide stability.
  double kmax = 0;
  for (int k = 0; k < Kff.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Kff, k); it; ++it)
      if (it.row() == it.col()) kmax = std::max(kmax, std::abs(it.value()));
  const double sigma = -1e-6 * std::max(kmax, 1e-300);
  try {
    ShiftSolve op(Kff, solver);
    if (lanczos(op, n, count, sigma, values, vectors)) return;
  } catch (const std::invalid_argument&) {
  }
  // The sparse symmetric factorization failed (a zero pivot without pivoting): pivoted LU.
  try {
    Spectra::SparseSymShiftSolve<double> op(Kff);
    if (lanczos(op, n, count, sigma, values, vectors)) return;
  } catch (const std::invalid_argument&) {
  }
  dense_eigenpairs(Kff, count, values, vectors);
}

void lowest_eigenpairs(const Model& model, const std::vector<int>& free, const Eigen::VectorXd& u, int count,
                       Eigen::VectorXd* values, Eigen::MatrixXd* vectors) {
  Assembler A(model, free, 0);
  A.evaluate(u, nullptr, true);
  lowest_eigenpairs(A.Kff(), count, values, vectors, 400, LinearSolverKind::Auto);
}

namespace {

// Stability label of a state from the tangent at st.u (re-used when it is the last one assembled).
void label(Context& c, int num_eigenvalues, double stability_tolerance, PathState& st, Eigen::MatrixXd* vecs) {
  const auto t0 = Clock::now();
  const double a0 = c.A.seconds();
  c.A.evaluate(st.u, nullptr, true);
  const double assembly = c.A.seconds() - a0;
  Eigen::VectorXd vals;
  const Eigen::SparseMatrix<double>& Kff = c.A.Kff();
  const int n = static_cast<int>(Kff.rows());
  // The dense eigenvectors cost five times the eigenvalues and are only used to leave an
  // unstable state: compute them when the state turns out unstable (the eigenvalues of the
  // two modes are bitwise the same).
  const bool dense = n <= c.dense_eigen_max || std::min(num_eigenvalues, n) >= n - 1;
  lowest_eigenpairs(Kff, num_eigenvalues, &vals, dense ? nullptr : vecs, c.dense_eigen_max, c.kind);
  st.lowest_eigenvalues.assign(vals.data(), vals.data() + vals.size());
  const double kmax = c.A.max_abs_diagonal();
  st.stable = vals.size() == 0 || vals[0] >= -stability_tolerance * std::max(kmax, 1e-300);
  if (dense && vecs) {
    if (st.stable) vecs->resize(n, 0);
    else lowest_eigenpairs(Kff, num_eigenvalues, nullptr, vecs, c.dense_eigen_max, c.kind);
  }
  c.eigen_seconds += since(t0) - assembly;
}

void label(Context& c, const PathOptions& opt, PathState& st, Eigen::MatrixXd* vecs) {
  label(c, opt.num_eigenvalues, opt.stability_tolerance, st, vecs);
}

// Puts the located critical point `at` (refined: the re-solves reached the zero of the lowest
// eigenvalue) into `ev`; `parameter` names the path parameter in the message.
void record_location(PathEvent& ev, const PathState& at, bool refined, int solves, const std::string& note,
                     const char* parameter) {
  ev.refined = refined;
  if (refined) {
    ev.load_factor = at.load_factor;
    ev.displacement = at.displacement;
  }
  ev.energy_at = at.energy.total();
  ev.eigenvalue_at = at.lowest_eigenvalues.empty() ? 0.0 : at.lowest_eigenvalues[0];
  std::ostringstream m;
  m << "; located at " << parameter << " = " << at.load_factor << " by " << solves
    << " re-solves (lowest eigenvalue there " << ev.eigenvalue_at << ")" << note;
  ev.message += m.str();
}

void fill_state(Context& c, const BoundaryConditions& bc, PathState& st) {
  Eigen::VectorXd g;
  c.A.evaluate(st.u, &g, false, &st.energy);
  const double nv = bc.prescribed_norm();
  double r = 0;
  for (const auto& p : bc.prescribed) r += g[p.dof] * p.value;
  st.reaction = nv > 0 ? r / nv : 0;
  st.displacement = st.load_factor * nv;
}

}  // namespace

PathResult solve_displacement_path(const Model& model, const BoundaryConditions& bc, const PathOptions& opt) {
  PathResult res;
  std::string err;
  if (!opt.IsValid(&err) || !bc.check(model.num_dofs(), &err)) {
    res.summary.termination = Termination::Failed;
    res.summary.message = err;
    return res;
  }
  if (!model.check(&err)) {
    res.summary.termination = Termination::Infeasible;
    res.summary.message = err;
    return res;
  }
  const auto free = bc.free_dofs(model.num_dofs());
  res.free_dofs = free;
  Context c(model, free, opt.linear_solver, opt.threads, opt.dense_eigen_max_dofs);
  auto finish = [&]() {
    c.report(res.timings);
    res.timings.newton_iterations = res.summary.iterations;
  };

  PathState s0;
  s0.u = Eigen::VectorXd::Zero(model.num_dofs());
  fill_state(c, bc, s0);
  if (opt.stability) label(c, opt, s0, nullptr);
  res.states.push_back(s0);

  const double nominal = 1.0 / opt.increments;
  // Step cutting halves the step down to this and no further (a converged small step must not
  // let the next failures halve it again: the path would creep towards a fold for ever), and a
  // path gets at most max_substeps tries.
  const double min_dt = std::ldexp(nominal, -opt.max_cuts);
  const long max_substeps = 50L * opt.increments + 100;
  long substeps = 0;
  double t = 0, dt = nominal;
  int cuts = 0, total_newton = 0, step = 0;
  Eigen::VectorXd u = s0.u;
  auto switch_event = [&](int at_step, double displacement, double before, double after, const std::string& message) {
    PathEvent ev;
    ev.step = at_step;
    ev.kind = "branch-switch";
    ev.displacement = displacement;
    ev.energy_before = before;
    ev.energy_after = after;
    ev.message = message;
    res.events.push_back(ev);
  };
  // A converged state the path cannot have reached continuously from `prev`: the energy rose by
  // more than the work of the reaction over the step (Newton escaped to a distant, higher
  // equilibrium). Drops are legitimate snaps and are reported as branch switches instead.
  auto jumped_up = [&](const PathState& prev, double t1, const Eigen::VectorXd& x, std::string* why) {
    PathState probe;
    probe.load_factor = t1;
    probe.u = x;
    fill_state(c, bc, probe);
    const double dE = probe.energy.total() - prev.energy.total();
    const double work = 0.5 * (probe.reaction + prev.reaction) * (probe.displacement - prev.displacement);
    const double scale = std::max({std::abs(probe.energy.total()), std::abs(prev.energy.total()), 1e-300});
    // Only a gross excess counts: a quarter of the energy appearing from nowhere. A kink of the
    // energy (the reaction jumping, e.g. a hinge passing through flat) makes the trapezoidal
    // work miss by a few per cent, and the reaction of a nearly unloaded path is round-off.
    const double noise = 1e-10 * c.A.max_abs_diagonal() * c.size * c.size;
    const double excess = std::max(0.25 * scale, noise);
    if (!(dE > excess && dE - work > excess)) return false;
    // ... and the state must have moved far for the step: a continuous path whose energy only
    // starts to grow (a zero-energy mechanism meeting its end) moves as little as the step.
    const double moved = (x - prev.u).norm();
    const double expected = std::abs(t1 - prev.load_factor) * bc.prescribed_norm();
    if (!(moved > std::max(10 * expected, 1e-3 * c.size))) return false;
    std::ostringstream m;
    m << "the energy rose " << prev.energy.total() << " -> " << probe.energy.total()
      << " while the reaction's work over the step is " << work;
    *why = m.str();
    return true;
  };
  // Equilibrium at load factor t1 from the converged state `from` at t0: tangent predictor
  // (K_ff du_f = -K_fp du_p), Newton, and Newton again from `from` without the predictor.
  auto equilibrate = [&](const Eigen::VectorXd& from, double t0, double t1, Eigen::VectorXd& trial) {
    trial = from;
    {
      Eigen::VectorXd dup = Eigen::VectorXd::Zero(model.num_dofs());
      for (const auto& p : bc.prescribed) dup[p.dof] = p.value * (t1 - t0);
      c.A.evaluate(from, nullptr, true);
      const Eigen::VectorXd rhs = gather(-(c.A.K() * dup), free);
      Eigen::VectorXd duf;
      for (const auto& p : bc.prescribed) trial[p.dof] = p.value * t1;
      if (!free.empty() && factor_solve(c.S, c.A.Kff(), rhs, duf))
        for (size_t k = 0; k < free.size(); ++k) trial[free[k]] += duf[k];
    }
    Summary ns = newton_solve(c, trial, opt.newton, false);
    if (!ns.ok()) {
      trial = from;
      for (const auto& p : bc.prescribed) trial[p.dof] = p.value * t1;
      ns = newton_solve(c, trial, opt.newton, false);
    }
    return ns;
  };
  // Locates the zero of the lowest eigenvalue between two converged states on one branch
  // (Illinois false position on t, each trial state re-converged from the nearer end of the
  // bracket). Returns the number of trial solves; `at` receives the located state.
  auto refine_critical = [&](const PathState& lo_state, const PathState& hi_state, PathState& at, std::string* note) {
    PathState lo = lo_state, hi = hi_state;
    double flo = lo.lowest_eigenvalues[0], fhi = hi.lowest_eigenvalues[0];
    const double tol = opt.critical_point_tolerance * nominal;
    int side = 0, solves = 0;
    bool bisect = false;
    at = std::abs(flo) < std::abs(fhi) ? lo : hi;
    while (hi.load_factor - lo.load_factor > tol && solves < 60) {
      const double w = hi.load_factor - lo.load_factor;
      // False position, or bisection after a step that did not halve the bracket (a jump of the
      // eigenvalue, not a smooth crossing, makes false position crawl).
      double tm = bisect ? 0.5 * (lo.load_factor + hi.load_factor)
                         : (lo.load_factor * fhi - hi.load_factor * flo) / (fhi - flo);
      // Keep the trial inside the bracket, away from its ends (false position can stall there).
      tm = std::min(std::max(tm, lo.load_factor + 1e-3 * w), hi.load_factor - 1e-3 * w);
      const PathState& near = tm - lo.load_factor < hi.load_factor - tm ? lo : hi;
      PathState m;
      m.step = hi.step;
      m.load_factor = tm;
      const Summary ms = equilibrate(near.u, near.load_factor, tm, m.u);
      ++solves;
      total_newton += ms.iterations;
      if (!ms.ok()) {
        if (note) *note = "; refinement stopped: no equilibrium at t = " + std::to_string(tm) + " (" + ms.message + ")";
        break;
      }
      fill_state(c, bc, m);
      label(c, opt, m, nullptr);
      const double fm = m.lowest_eigenvalues.empty() ? 0.0 : m.lowest_eigenvalues[0];
      at = m;
      // Converged on the eigenvalue itself (round-off level of the ends' eigenvalues).
      const double round_off = std::max(1e-10 * std::max(std::abs(lo_state.lowest_eigenvalues[0]), std::abs(hi_state.lowest_eigenvalues[0])),
                                        1e-13 * c.A.max_abs_diagonal());
      if (std::abs(fm) <= round_off) return solves;
      if ((fm > 0) == (flo > 0)) {
        lo = m;
        flo = fm;
        if (side == -1) fhi *= 0.5;
        side = -1;
      } else {
        hi = m;
        fhi = fm;
        if (side == 1) flo *= 0.5;
        side = 1;
      }
      at = std::abs(flo) < std::abs(fhi) ? lo : hi;
      bisect = hi.load_factor - lo.load_factor > 0.5 * w;
    }
    if (hi.load_factor - lo.load_factor <= tol) {
      // The located point: interpolated in the final (tiny) bracket.
      const double x = flo / (flo - fhi);
      at.load_factor = lo.load_factor + x * (hi.load_factor - lo.load_factor);
      at.displacement = lo.displacement + x * (hi.displacement - lo.displacement);
      const double ends = std::max(std::abs(lo_state.lowest_eigenvalues[0]), std::abs(hi_state.lowest_eigenvalues[0]));
      if (note && note->empty() && std::min(std::abs(flo), std::abs(fhi)) > 1e-3 * ends)
        *note = "; the lowest eigenvalue jumps there instead of passing through zero: the path changes branch "
                "inside this increment";
    } else if (note && note->empty()) {
      *note = "; refinement stopped after " + std::to_string(solves) + " re-solves";
    }
    return solves;
  };
  while (t < 1.0 - 1e-12) {
    // Never step past the next grid point so states land on t = k/N.
    const double next_grid = std::min(1.0, (std::floor(t / nominal + 1e-9) + 1) * nominal);
    dt = std::min(dt, next_grid - t);
    const double t1 = t + dt;
    Eigen::VectorXd trial;
    if (++substeps > max_substeps) {
      res.summary.termination = Termination::StepLimit;
      std::ostringstream m;
      m << "the path needed more than " << max_substeps << " sub-steps (steps down to " << dt
        << " of the load factor near t = " << t << "); it stops at t = " << t
        << ": the path creeps towards a fold; try more increments or a looser newton tolerance";
      res.summary.message = m.str();
      res.summary.iterations = total_newton;
      finish();
      return res;
    }
    Summary ns = equilibrate(u, t, t1, trial);
    total_newton += ns.iterations;
    // An energy-descent solve from the last state with the new prescribed values: the lowest
    // equilibrium reachable downhill from where the path was.
    auto descend = [&](Eigen::VectorXd& down) {
      down = u;
      for (const auto& p : bc.prescribed) down[p.dof] = p.value * t1;
      NewtonOptions dn = opt.newton;
      dn.max_iterations = std::max(dn.max_iterations, 200);
      const Summary ds = newton_solve(c, down, dn, true);
      total_newton += ds.iterations;
      return ds;
    };
    std::string jump_up;
    if (ns.ok() && jumped_up(res.states.back(), t1, trial, &jump_up)) {
      // Newton escaped to a distant, higher state. Prefer what lies downhill from the last state;
      // if that is no lower (the branch really ends and every state nearby is higher), the jump
      // stands and is reported.
      Eigen::VectorXd down;
      const Summary ds = descend(down);
      if (ds.ok() && c.A.evaluate(down, nullptr, false) < c.A.evaluate(trial, nullptr, false)) {
        trial = down;
        ns = ds;
        jump_up.clear();
      }
    }
    if (!ns.ok() && dt <= min_dt * (1 + 1e-9)) {
      // At the smallest step the branch has ended (a fold of the displacement-controlled path):
      // leave it downhill. The path records the snap as a branch switch below.
      Eigen::VectorXd down;
      const Summary ds = descend(down);
      if (ds.ok()) {
        trial = down;
        ns = ds;
        jumped_up(res.states.back(), t1, trial, &jump_up);
      } else {
        res.summary.termination = ns.termination == Termination::StepLimit ? Termination::Diverged : ns.termination;
        std::ostringstream m;
        m << "increment " << step + 1 << " (t = " << t1 << ") failed at the smallest step (" << cuts
          << " step cuts): " << ns.message << "; an energy-descent solve did not converge either (" << ds.message
          << "); the path stops at t = " << t;
        res.summary.message = m.str();
        res.summary.iterations = total_newton;
        finish();
        return res;
      }
    } else if (!ns.ok()) {
      ++cuts;
      dt = std::max(0.5 * dt, min_dt);
      continue;
    }
    ++step;
    t = t1;
    PathState st;
    st.step = step;
    st.load_factor = t;
    st.u = trial;
    st.newton_iterations = ns.iterations;
    fill_state(c, bc, st);
    Eigen::MatrixXd vecs;
    if (opt.stability) label(c, opt, st, opt.stable_tracking ? &vecs : nullptr);
    if (opt.stability && opt.stable_tracking && !st.stable && vecs.cols() > 0) {
      // Leave the unstable equilibrium along its unstable mode, to the lower stable state.
      const double size = c.size;
      const Eigen::VectorXd v = vecs.col(0).normalized();
      PathState best;
      bool found = false;
      for (double sign : {1.0, -1.0}) {
        Eigen::VectorXd up = st.u;
        for (size_t k = 0; k < free.size(); ++k) up[free[k]] += sign * opt.perturbation * size * v[k];
        NewtonOptions dn = opt.newton;
        dn.max_iterations = std::max(dn.max_iterations, 200);
        Summary ds = newton_solve(c, up, dn, true);
        if (!ds.ok()) continue;
        PathState cand = st;
        cand.u = up;
        fill_state(c, bc, cand);
        label(c, opt, cand, nullptr);
        if (!cand.stable) continue;
        if (!found || cand.energy.total() < best.energy.total()) { best = cand; found = true; }
      }
      // A "switch" that lowers no energy (a free rigid-body motion or mechanism of the supports)
      // is no branch switch: keep the state, labelled unstable.
      const double drop_noise = 1e-12 * std::abs(st.energy.total()) + 1e-14 * c.A.max_abs_diagonal() * c.size * c.size;
      if (found && !(best.energy.total() < st.energy.total() - drop_noise)) found = false;
      if (found) {
        std::ostringstream m;
        m << "unstable equilibrium at t = " << t << " (lowest eigenvalue " << st.lowest_eigenvalues[0]
          << "); switched to the stable branch, energy " << st.energy.total() << " -> " << best.energy.total();
        switch_event(step, st.displacement, st.energy.total(), best.energy.total(), m.str());
        st = best;
      }
    }
    const PathState& prev = res.states.back();
    // A jump to another branch without an unstable state in between (Newton converged beyond
    // a fold of the displacement-controlled path): the energy change disagrees with the work
    // of the reaction over the step.
    {
      const double dE = st.energy.total() - prev.energy.total();
      const double work = 0.5 * (st.reaction + prev.reaction) * (st.displacement - prev.displacement);
      const double scale = std::max({std::abs(st.energy.total()), std::abs(prev.energy.total()), 1e-300});
      const bool switched = !res.events.empty() && res.events.back().step == step && res.events.back().kind == "branch-switch";
      if (!switched && !jump_up.empty()) {
        switch_event(step, st.displacement, prev.energy.total(), st.energy.total(),
                     "the path jumped up to another branch between t = " + std::to_string(prev.load_factor) +
                         " and t = " + std::to_string(t) + ": " + jump_up +
                         "; no lower equilibrium lies downhill of the previous state");
      } else if (!switched && std::abs(dE - work) > 0.02 * scale && dE < 0) {
        std::ostringstream m;
        m << "the path jumped to another branch between t = " << prev.load_factor << " and t = " << t
          << " (the previous branch ends in a fold): energy " << prev.energy.total() << " -> " << st.energy.total();
        switch_event(step, st.displacement, prev.energy.total(), st.energy.total(), m.str());
      }
    }
    // Critical point between the previous and this state: the lowest eigenvalue changed sign.
    if (opt.stability && !prev.lowest_eigenvalues.empty() && !st.lowest_eigenvalues.empty() &&
        (prev.lowest_eigenvalues[0] > 0) != (st.lowest_eigenvalues[0] > 0)) {
      PathEvent ev;
      ev.step = step;
      ev.kind = "critical-point";
      const double a = prev.lowest_eigenvalues[0], b = st.lowest_eigenvalues[0];
      ev.load_factor = prev.load_factor + (st.load_factor - prev.load_factor) * (a / (a - b));
      ev.displacement = prev.displacement + (st.displacement - prev.displacement) * (a / (a - b));
      ev.energy_before = prev.energy.total();
      ev.energy_after = st.energy.total();
      ev.message = "lowest eigenvalue of the tangent crosses zero between increments " + std::to_string(step - 1) +
                   " and " + std::to_string(step);
      if (opt.refine_critical_points) {
        PathState at;
        std::string note;
        const int solves = refine_critical(prev, st, at, &note);
        record_location(ev, at, note.empty(), solves, note, "t");
      }
      res.events.push_back(ev);
    }
    u = st.u;
    res.states.push_back(std::move(st));
    cuts = 0;
    if (opt.progress) {
      PathProgress pr;
      pr.step = step;
      pr.load_factor = t;
      pr.fraction = std::min(1.0, t);
      pr.seconds = since(c.start);
      opt.progress(pr);
    }
    // Grow the step back after easy increments.
    if (ns.iterations <= 4) dt = std::min(nominal, dt * 2);
  }
  res.summary.termination = Termination::Converged;
  res.summary.iterations = total_newton;
  std::ostringstream m;
  m << "path completed: " << res.states.size() - 1 << " increments, " << total_newton << " Newton iterations";
  res.summary.message = m.str();
  finish();
  return res;
}

}  // namespace oristudio

namespace oristudio {

PathResult solve_load_path(const Model& model, const BoundaryConditions& bc, const LoadPathOptions& opt) {
  PathResult res;
  std::string err;
  if (!opt.IsValid(&err) || !bc.check(model.num_dofs(), &err)) {
    res.summary.termination = Termination::Failed;
    res.summary.message = err;
    return res;
  }
  if (!model.check(&err)) {
    res.summary.termination = Termination::Infeasible;
    res.summary.message = err;
    return res;
  }
  if (bc.loads.empty()) {
    res.summary.termination = Termination::Failed;
    res.summary.message = "load control needs at least one nodal load (loads:)";
    return res;
  }
  const int n = model.num_dofs();
  const auto free = bc.free_dofs(n);
  res.free_dofs = free;
  Eigen::VectorXd F = Eigen::VectorXd::Zero(n);
  for (const auto& l : bc.loads) F[l.dof] += l.value;
  int monitored = opt.monitored_dof;
  if (monitored < 0) F.cwiseAbs().maxCoeff(&monitored);
  const Eigen::VectorXd Ff = gather(F, free);
  const double Fnorm = F.norm();
  Context c(model, free, opt.linear_solver, opt.threads, opt.dense_eigen_max_dofs);
  const double size = c.size;
  auto finish = [&]() {
    c.report(res.timings);
    res.timings.newton_iterations = res.summary.iterations;
  };

  auto record = [&](const Eigen::VectorXd& u, double lambda, int step, int iters) {
    PathState st;
    st.step = step;
    st.load_factor = lambda;
    st.u = u;
    c.A.evaluate(u, nullptr, false, &st.energy);
    st.displacement = u[monitored];
    st.reaction = lambda * Fnorm;
    st.newton_iterations = iters;
    if (opt.stability) label(c, opt.num_eigenvalues, opt.stability_tolerance, st, nullptr);
    return st;
  };
  Eigen::VectorXd U = Eigen::VectorXd::Zero(n);
  double lambda = 0;
  res.states.push_back(record(U, 0, 0, 0));

  double b = opt.initial_load_factor;
  double gsp0 = 0;
  double sign = 1;
  Eigen::VectorXd prev_first;  // previous increment's first load-response vector
  int cuts = 0, total = 0;
  // One MGDCM increment from (U0, lam0) with load step b_: the first iteration's load-response
  // vector fixes the constraint of the later ones (MERLIN's generalized displacement control).
  // `sign_io` is the generalized stiffness sign before the increment, updated past a limit
  // point; `prev` the previous increment's first vector (empty for the first increment).
  auto increment = [&](const Eigen::VectorXd& U0, double lam0, double b_, const Eigen::VectorXd& prev, double& sign_io,
                       Eigen::VectorXd& u, double& lam, Eigen::VectorXd& first, int& it) {
    u = U0;
    lam = lam0;
    bool converged = false;
    for (it = 1; it <= opt.max_iterations; ++it) {
      Eigen::VectorXd g;
      c.A.evaluate(u, &g, true);
      if (!g.allFinite()) return false;
      const Eigen::VectorXd R = lam * Ff - gather(g, free);
      if (!c.S.factorize(c.A.Kff())) return false;
      Eigen::VectorXd dp, dr;
      if (!c.S.solve(Ff, dp) || !c.S.solve(R, dr)) return false;
      double dl;
      if (it == 1) {
        if (gsp0 == 0) {
          gsp0 = dp.dot(dp);
          dl = b_;
        } else {
          // Generalized stiffness parameter: the sign flips past a limit point.
          if (prev.size() && prev.dot(dp) < 0) sign_io = -sign_io;
          dl = sign_io * b_ * std::sqrt(gsp0 / dp.dot(dp));
        }
        first = dp;
      } else {
        dl = -first.dot(dr) / first.dot(dp);
      }
      const Eigen::VectorXd du = dl * dp + dr;
      for (size_t k = 0; k < free.size(); ++k) u[free[k]] += du[k];
      lam += dl;
      if (it >= 2 && du.norm() <= opt.correction_tolerance * size) {
        // With the tangent: the next iteration or increment starts from this state.
        Eigen::VectorXd g2;
        c.A.evaluate(u, &g2, true);
        const double rn = (lam * Ff - gather(g2, free)).norm();
        if (rn <= opt.residual_tolerance * std::max(std::abs(lam) * Ff.norm(), 1e-300) || rn <= 1e-12 * Ff.norm()) {
          converged = true;
          break;
        }
      }
    }
    return converged;
  };
  // Locates the zero of the lowest eigenvalue inside the increment from state a (taken with
  // load step b_a, first vector prev_a and sign sign_a) to state c: the same increment redone
  // with the step scaled by s in (0, 1) reaches the path between them; false position /
  // bisection on s.
  auto refine_critical = [&](const PathState& a, const PathState& cst, double b_a, const Eigen::VectorXd& prev_a,
                             double sign_a, PathState& at, int* solves, std::string* note) {
    double slo = 0, shi = 1, flo = a.lowest_eigenvalues[0], fhi = cst.lowest_eigenvalues[0];
    const double ends = std::max(std::abs(flo), std::abs(fhi));
    at = std::abs(flo) < std::abs(fhi) ? a : cst;
    int side = 0;
    bool bisect = false;
    *solves = 0;
    while (shi - slo > 1e-6 && *solves < 60) {
      const double w = shi - slo;
      double sm = bisect ? 0.5 * (slo + shi) : (slo * fhi - shi * flo) / (fhi - flo);
      sm = std::min(std::max(sm, slo + 1e-3 * w), shi - 1e-3 * w);
      Eigen::VectorXd u, first;
      double lam, sg = sign_a;
      int iters = 0;
      ++*solves;
      if (!increment(a.u, a.load_factor, b_a * sm, prev_a, sg, u, lam, first, iters)) {
        *note = "; refinement stopped: the shortened increment (step x " + std::to_string(sm) + ") did not converge";
        return false;
      }
      total += iters;
      PathState m = record(u, lam, cst.step, iters);
      const double fm = m.lowest_eigenvalues.empty() ? 0.0 : m.lowest_eigenvalues[0];
      at = m;
      if (std::abs(fm) <= std::max(1e-10 * ends, 1e-13 * c.A.max_abs_diagonal())) return true;
      if ((fm > 0) == (flo > 0)) {
        slo = sm, flo = fm;
        if (side == -1) fhi *= 0.5;
        side = -1;
      } else {
        shi = sm, fhi = fm;
        if (side == 1) flo *= 0.5;
        side = 1;
      }
      bisect = shi - slo > 0.5 * w;
    }
    if (std::abs(at.lowest_eigenvalues.empty() ? 0.0 : at.lowest_eigenvalues[0]) > 1e-3 * ends) {
      *note = "; the lowest eigenvalue jumps there instead of passing through zero";
      return false;
    }
    return true;
  };

  for (int inc = 1; inc <= opt.max_increments;) {
    Eigen::VectorXd u, first;
    double lam;
    int it = 0;
    const double sign_before = sign;
    const bool converged = increment(U, lambda, b, prev_first, sign, u, lam, first, it);
    total += it;
    if (!converged || it > opt.slow_iterations) {
      if (++cuts > opt.max_cuts) {
        res.summary.termination = Termination::Diverged;
        res.summary.message = "MGDCM increment " + std::to_string(inc) + " failed to converge after " +
                              std::to_string(opt.max_cuts) + " reductions of the load step (lambda = " +
                              std::to_string(lambda) + "); the path stops there";
        res.summary.iterations = total;
        finish();
        return res;
      }
      b *= 0.5;  // MERLIN: halve b_lambda and redo the increment
      continue;
    }
    cuts = 0;
    const Eigen::VectorXd prev_before = prev_first;
    U = u;
    lambda = lam;
    prev_first = first;
    res.states.push_back(record(U, lambda, inc, it));
    if (opt.progress) {
      PathProgress pr;
      pr.step = inc;
      pr.load_factor = lambda;
      pr.fraction = static_cast<double>(inc) / opt.max_increments;
      if (opt.max_load_factor > 0) pr.fraction = std::max(pr.fraction, std::abs(lambda) / opt.max_load_factor);
      if (opt.max_displacement > 0) pr.fraction = std::max(pr.fraction, std::abs(U[monitored]) / opt.max_displacement);
      pr.fraction = std::min(1.0, pr.fraction);
      pr.seconds = since(c.start);
      opt.progress(pr);
    }
    if (opt.stability && res.states.size() >= 2) {
      const auto& a = res.states[res.states.size() - 2];
      const auto& c = res.states.back();
      if (!a.lowest_eigenvalues.empty() && !c.lowest_eigenvalues.empty() &&
          (a.lowest_eigenvalues[0] > 0) != (c.lowest_eigenvalues[0] > 0)) {
        PathEvent ev;
        ev.step = inc;
        ev.kind = "critical-point";
        const double x = a.lowest_eigenvalues[0] / (a.lowest_eigenvalues[0] - c.lowest_eigenvalues[0]);
        ev.displacement = a.displacement + x * (c.displacement - a.displacement);
        ev.load_factor = a.load_factor + x * (c.load_factor - a.load_factor);
        ev.energy_before = a.energy.total();
        ev.energy_after = c.energy.total();
        ev.message = "lowest eigenvalue crosses zero between increments " + std::to_string(inc - 1) + " and " +
                     std::to_string(inc) + " (load factor " + std::to_string(a.load_factor) + " -> " +
                     std::to_string(c.load_factor) + ")";
        if (opt.refine_critical_points) {
          PathState at;
          int solves = 0;
          std::string note;
          const bool refined = refine_critical(a, c, b, prev_before, sign_before, at, &solves, &note);
          record_location(ev, at, refined, solves, note, "load factor");
        }
        res.events.push_back(ev);
      }
    }
    if (it < opt.fast_iterations) b *= opt.growth;
    ++inc;
    if (opt.max_load_factor > 0 && std::abs(lambda) >= opt.max_load_factor) break;
    if (opt.max_displacement > 0 && std::abs(U[monitored]) >= opt.max_displacement) break;
  }
  res.summary.termination = Termination::Converged;
  res.summary.iterations = total;
  res.summary.message = "load path completed: " + std::to_string(res.states.size() - 1) + " increments";
  finish();
  return res;
}

}  // namespace oristudio

namespace oristudio {

PathResult solve_path(const Model& model, const BoundaryConditions& bc, const PathOptions& options) {
  if (options.control == PathControl::Displacement) return solve_displacement_path(model, bc, options);
  LoadPathOptions lo;
  static_cast<PathCommonOptions&>(lo) = options;
  static_cast<LoadControlOptions&>(lo) = options.load;
  return solve_load_path(model, bc, lo);
}

}  // namespace oristudio
