// What the path solves share (solve_context.h).
#include "path/solve_context.h"

#include <limits>
#include <memory>

#include "path/solver.h"

namespace oristudio {
namespace detail {

void SolveContext::report(PathTimings& t) const {
  const LinearSolverStats& st = S.stats();
  t.total_seconds = seconds_since(start);
  t.assembly_seconds = A.seconds();
  t.analysis_seconds = st.analysis_seconds;
  t.factorization_seconds = st.factorization_seconds;
  t.solve_seconds = st.solve_seconds;
  t.eigen_seconds = eigen_seconds;
  t.assemblies = A.evaluations();
  t.tangent_assemblies = A.hessian_evaluations();
  t.factorizations = st.factorizations;
  t.fallbacks = st.fallbacks;
  t.indefinite_factorizations = st.indefinite_factorizations;
  t.indefinite_seconds = st.indefinite_seconds;
  t.factorization_flops = st.factorization_flops;
  t.indefinite_flops = st.indefinite_flops;
  t.reused_factorizations = reused_;
  t.label_factorizations = S_shift.stats().factorizations;
  t.threads = A.threads();
  t.free_dofs = static_cast<int>(A.free_dofs().size());
  t.tangent_nonzeros = A.Kff().nonZeros();
  t.linear_solver = S.backend();
}

void SolveContext::finish(PathResult& res, Termination termination, const std::string& message, int iterations,
                          bool keep) {
  res.summary.termination = termination;
  res.summary.message = message;
  res.summary.iterations = iterations;
  report(res.timings);
  res.timings.newton_iterations = iterations;
  if (keep && termination == Termination::Converged) {
    auto f = std::make_shared<PathFactorization>();
    f->assembler = std::make_unique<Assembler>(std::move(A));
    f->solver = std::move(S);
    f->holds_factorization = holds_tangent();
    res.factorization = std::move(f);
  }
}

Eval evaluate(SolveContext& c, const Eigen::VectorXd& u, bool hessian) {
  Eval e;
  e.E = c.A.evaluate(u, &e.g, hessian);
  e.r = gather(e.g, c.free());
  e.finite = std::isfinite(e.E) && e.g.allFinite();
  return e;
}

bool SolveContext::factorize_tangent(bool definite_only) {
  const long serial = A.hessian_evaluations();
  if (serial == factorized_ && (factorized_ok_ || factorized_definite_only_ == definite_only)) {
    ++reused_;
    // An LDL' of an indefinite tangent answers a definite-only request as a failed LLT would.
    return factorized_ok_ && !(definite_only && S.indefinite());
  }
  factorized_ok_ = S.factorize(A.Kff(), definite_only);
  factorized_ = serial;
  factorized_definite_only_ = definite_only;
  return factorized_ok_;
}

bool factor_solve(SolveContext& c, const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  bool* indefinite, bool definite_only) {
  c.tangent_factorization_lost();
  const bool ok = c.S.factorize(K, definite_only);
  if (indefinite) *indefinite = c.S.indefinite();
  if (!ok) return false;
  return c.S.solve(b, x);
}

bool tangent_solve(SolveContext& c, const Eigen::VectorXd& b, Eigen::VectorXd& x, bool* indefinite,
                   bool definite_only) {
  const bool ok = c.factorize_tangent(definite_only);
  if (indefinite) *indefinite = c.S.indefinite();
  if (!ok) return false;
  return c.S.solve(b, x);
}

void prescribe(const BoundaryConditions& bc, double t, Eigen::VectorXd& u) {
  for (const auto& p : bc.prescribed) u[p.dof] = p.value * t;
}

Eigen::VectorXd predictor_rhs(SolveContext& c, const BoundaryConditions& bc, const Eigen::VectorXd& from, double t0,
                              double t1) {
  Eigen::VectorXd dup = Eigen::VectorXd::Zero(from.size());
  for (const auto& p : bc.prescribed) dup[p.dof] = p.value * (t1 - t0);
  c.A.evaluate(from, nullptr, true);
  return gather(-(c.A.K() * dup), c.free());
}

double prescribed_reaction(const BoundaryConditions& bc, const Eigen::VectorXd& g) {
  const double nv = bc.prescribed_norm();
  double r = 0;
  for (const auto& p : bc.prescribed) r += g[p.dof] * p.value;
  return nv > 0 ? r / nv : 0;
}

void fill_displacement_state(SolveContext& c, const BoundaryConditions& bc, PathState& st) {
  Eigen::VectorXd g;
  c.A.evaluate(st.u, &g, false, &st.energy);
  st.reaction = prescribed_reaction(bc, g);
  st.displacement = st.load_factor * bc.prescribed_norm();
}

double residual_floor(const SolveContext& c, const Eigen::VectorXd& u, double kmax) {
  const Eigen::VectorXd& X0 = c.A.model().X0;
  const double x = X0.size() == u.size() ? (X0 + u).lpNorm<Eigen::Infinity>() : u.lpNorm<Eigen::Infinity>();
  return kRoundoffFloor * std::numeric_limits<double>::epsilon() * kmax * std::max(x, c.size) *
         std::sqrt(static_cast<double>(c.free().size()));
}

void add_free(const std::vector<int>& free, const Eigen::VectorXd& x, double scale, Eigen::VectorXd& u) {
  for (size_t k = 0; k < free.size(); ++k) u[free[k]] += scale * x[k];
}

}  // namespace detail
}  // namespace oristudio
