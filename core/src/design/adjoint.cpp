#include "design/adjoint.h"

#include <Eigen/SparseLU>
#include <map>
#include <vector>

#include "path/solver.h"

namespace oristudio {

AdjointSolver::AdjointSolver(const Model& model, const PathResult& path) : model_(model), path_(path) {
  const auto& f = path.factorization;
  // The path's pattern serves only its own model and free dofs; a tangent shift (which steers
  // Newton) is in its factorization and in its Assembler's memo: then start afresh.
  if (f && f->assembler && &f->assembler->model() == &model && f->assembler->free_dofs() == path.free_dofs &&
      model.tangent_shift == 0) {
    kept_ = f;
    A_ = f->assembler.get();
    S_ = &f->solver;
    path_factorization_ = f->holds_factorization;
  }
}

// lambda holds S_^-1 b for a factorization S_ of a nearby matrix; refines it against the exact
// tangent A_->Kff(): lambda += S_^-1 (b - K lambda) until the correction is below the tolerance.
// False when the corrections do not contract (S_ is not near K).
bool AdjointSolver::refine(const Eigen::VectorXd& b, Eigen::VectorXd* lambda) {
  const Eigen::SparseMatrix<double>& K = A_->Kff();
  double last = std::numeric_limits<double>::infinity();
  for (int step = 0; step < kMaxRefinementSteps; ++step) {
    const Eigen::VectorXd r = b - K * *lambda;  // K_ff stores both triangles
    Eigen::VectorXd d;
    if (!S_->solve(r, d)) return false;
    ++stats_.refinement_steps;
    *lambda += d;
    const double size = d.lpNorm<Eigen::Infinity>();
    if (size <= kRefinementTolerance * lambda->lpNorm<Eigen::Infinity>()) return true;
    if (!(size < 0.5 * last)) return false;
    last = size;
  }
  return false;
}

// K_ff(u_state) lambda = b, K_ff assembled at the state's u (eq. 23-25 in general form).
bool AdjointSolver::solve(int state, const Eigen::VectorXd& b, Eigen::VectorXd* lambda) {
  if (!A_) {
    own_.reset(new Assembler(model_, path_.free_dofs));
    A_ = own_.get();
    S_ = &own_solver_;
  }
  A_->set_tangent_shift(0);  // the exact tangent: Model::tangent_shift only steers Newton
  A_->evaluate(path_.states[state].u, nullptr, true);
  ++stats_.solves;
  const int last = static_cast<int>(path_.states.size()) - 1;
  if (path_factorization_ && state == last && S_->solve(b, *lambda)) {
    if (refine(b, lambda)) {
      ++stats_.reused;
      return true;
    }
  }
  if (factored_state_ != state) {
    path_factorization_ = false;
    if (kept_) kept_->holds_factorization = false;
    ++stats_.factorizations;
    factored_state_ = S_->factorize(A_->Kff()) ? state : -1;
  }
  if (factored_state_ == state && S_->solve(b, *lambda)) return true;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A_->Kff());
  if (lu.info() == Eigen::Success) *lambda = lu.solve(b);
  return lu.info() == Eigen::Success && lambda->allFinite();
}

AdjointResult AdjointSolver::gradient(const ObjectiveValue& value) {
  AdjointResult res;
  const Model& m = model_;
  const int n = m.num_dofs();
  const auto& free = path_.free_dofs;
  const int states = static_cast<int>(path_.states.size());
  res.dJ_dX0 = Eigen::VectorXd::Zero(n);
  // The terms at one state share one adjoint system (it is linear in dJ/du): their right-hand
  // sides are summed and the state's lambda^T dR/dX0 goes with its first term. The final state
  // is solved first (the path's own factorization is of a tangent near there).
  std::map<int, size_t> first;  // state -> its first term
  std::map<int, Eigen::VectorXd> rhs;
  for (size_t k = 0; k < value.terms.size(); ++k) {
    const StateSensitivity& term = value.terms[k];
    if (term.state < 0 || term.state >= states) {
      res.ok = false;
      res.message = "objective term refers to path state " + std::to_string(term.state) + " that does not exist";
      return res;
    }
    if (term.dJ_du.size() != n || free.empty()) continue;
    if (first.insert({term.state, k}).second)
      rhs[term.state] = term.dJ_du;
    else
      rhs[term.state] += term.dJ_du;
  }
  std::vector<int> order;
  if (rhs.count(states - 1)) order.push_back(states - 1);
  for (const auto& [state, b] : rhs)
    if (state != states - 1) order.push_back(state);
  std::vector<Eigen::VectorXd> adjoint_part(value.terms.size());
  for (int state : order) {
    Eigen::VectorXd b(free.size());
    for (size_t j = 0; j < free.size(); ++j) b[j] = rhs[state][free[j]];
    if (b.lpNorm<Eigen::Infinity>() == 0) continue;  // stored energy at equilibrium: lambda = 0
    Eigen::VectorXd lambda;
    if (!solve(state, b, &lambda)) {
      res.ok = false;
      res.message = "adjoint system is singular at path state " + std::to_string(state) +
                    " (tangent stiffness not invertible: a bifurcation or a mechanism)";
      return res;
    }
    // dJ/dX0 -= lambda^T dR_f/dX0: the element loop of dR/dX0 weighted by lambda (no matrix).
    Eigen::VectorXd lam_full = Eigen::VectorXd::Zero(n);
    for (size_t j = 0; j < free.size(); ++j) lam_full[free[j]] = lambda[j];
    adjoint_part[first[state]] = m.mixed_sensitivity_product(path_.states[state].u, lam_full);
  }
  for (size_t k = 0; k < value.terms.size(); ++k) {
    if (value.terms[k].dJ_dX0.size() == n) res.dJ_dX0 += value.terms[k].dJ_dX0;
    if (adjoint_part[k].size() == n) res.dJ_dX0 -= adjoint_part[k];
  }
  return res;
}

void add_weighted_terms(ObjectiveValue v, double weight, ObjectiveValue* sum) {
  for (auto& t : v.terms) {
    if (weight != 1) {
      t.dJ_du *= weight;
      t.dJ_dX0 *= weight;
    }
    sum->terms.push_back(std::move(t));
  }
}

AdjointResult adjoint_gradient(const Model& model, const PathResult& path, const ObjectiveValue& value) {
  AdjointSolver s(model, path);
  return s.gradient(value);
}

}  // namespace oristudio
