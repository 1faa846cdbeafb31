#include "oristudio/adjoint.h"

#include <Eigen/SparseLU>
#include <memory>

#include "oristudio/linear_solver.h"
#include "oristudio/model.h"
#include "oristudio/solver.h"

namespace oristudio {

AdjointResult adjoint_gradient(const Model& m, const PathResult& path, const ObjectiveValue& value) {
  AdjointResult res;
  const int n = m.num_dofs();
  const auto& free = path.free_dofs;
  res.dJ_dX0 = Eigen::VectorXd::Zero(n);
  // One assembly pattern and one symbolic analysis for all terms; the factorization of a
  // state is re-used by the terms that refer to the same state in a row.
  std::unique_ptr<Assembler> A;
  SymmetricSolver ldlt;
  int factored_state = -1;
  for (const auto& term : value.terms) {
    if (term.state < 0 || term.state >= static_cast<int>(path.states.size())) {
      res.ok = false;
      res.message = "objective term refers to path state " + std::to_string(term.state) + " that does not exist";
      return res;
    }
    const Eigen::VectorXd& u = path.states[term.state].u;
    if (term.dJ_dX0.size() == n) res.dJ_dX0 += term.dJ_dX0;
    if (term.dJ_du.size() != n || free.empty()) continue;
    Eigen::VectorXd b(free.size());
    for (size_t k = 0; k < free.size(); ++k) b[k] = term.dJ_du[free[k]];
    if (b.lpNorm<Eigen::Infinity>() == 0) continue;  // stored energy at equilibrium: lambda = 0
    Eigen::SparseMatrix<double> KuX;
    if (!A) {
      A.reset(new Assembler(m, free));
      A->set_tangent_shift(0);  // the exact tangent: Model::tangent_shift only steers Newton
    }
    A->evaluate(u, nullptr, true);
    const Eigen::SparseMatrix<double>& Kff = A->Kff();
    // K_ff lambda = dJ/du_f (eq. 23-25 in general form).
    bool factored = factored_state == term.state;
    if (!factored) {
      factored = ldlt.factorize(Kff);
      factored_state = factored ? term.state : -1;
    }
    Eigen::VectorXd lambda;
    bool solved = factored && ldlt.solve(b, lambda);
    if (!solved) {
      Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(Kff);
      if (lu.info() == Eigen::Success) lambda = lu.solve(b);
      if (lu.info() != Eigen::Success || !lambda.allFinite()) {
        res.ok = false;
        res.message = "adjoint system is singular at path state " + std::to_string(term.state) +
                      " (tangent stiffness not invertible: a bifurcation or a mechanism)";
        return res;
      }
    }
    m.reference_sensitivities(u, nullptr, &KuX);
    // dJ/dX0 -= lambda^T dR_f/dX0, with dR_f/dX0 = rows `free` of KuX.
    Eigen::VectorXd lam_full = Eigen::VectorXd::Zero(n);
    for (size_t k = 0; k < free.size(); ++k) lam_full[free[k]] = lambda[k];
    res.dJ_dX0 -= KuX.transpose() * lam_full;
  }
  return res;
}

}  // namespace oristudio
