// Deflated continuation for bifurcation diagrams (see bifurcation.h). The Newton iteration is
// the core's shared one (newton.h) with a deflated step, and the stability labels follow the
// core's one rule (stability.h).
#include "path/bifurcation.h"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <sstream>

#include "path/newton.h"
#include "path/solver.h"
#include "path/solve_context.h"
#include "path/stability.h"

namespace oristudio {

int Branch::num_stable() const {
  int n = 0;
  for (const auto& p : points) n += p.stable ? 1 : 0;
  return n;
}

int Branch::num_unstable() const { return static_cast<int>(points.size()) - num_stable(); }

namespace {

// Solves K x = b for the (possibly indefinite, possibly nearly singular) free-dof tangent with
// max |K_ii| = kdiag: pivoted LU, regularised at a singular point (a bifurcation point).
bool solve_tangent(const Eigen::SparseMatrix<double>& K, double kdiag, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  const int n = static_cast<int>(K.rows());
  const double kmax = std::max(kdiag, 1e-300);
  if (n <= 400) {
    const Eigen::MatrixXd D(K);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(D);
    lu.setThreshold(1e-13);
    if (lu.isInvertible()) {
      x = lu.solve(b);
      if (x.allFinite()) return true;
    }
    // Singular (at a bifurcation point): a slightly regularised step.
    Eigen::FullPivLU<Eigen::MatrixXd> lr(D + 1e-10 * kmax * Eigen::MatrixXd::Identity(n, n));
    x = lr.solve(b);
    return x.allFinite();
  }
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(K);
  if (lu.info() == Eigen::Success) {
    x = lu.solve(b);
    if (lu.info() == Eigen::Success && x.allFinite()) return true;
  }
  Eigen::SparseMatrix<double> I(n, n);
  I.setIdentity();
  lu.compute(K + (1e-10 * kmax) * I);
  if (lu.info() != Eigen::Success) return false;
  x = lu.solve(b);
  return x.allFinite();
}

struct Solution {
  int branch = -1;
  Eigen::VectorXd xf;  // free dofs
};

// The tracer's Newton step: K_ff du = -R by pivoted LU, deflated against known solutions
// (Farrell et al. 2015, eq. 3.3), with the line search on the deflated residual |M(u) R(u)|.
class DeflatedStep : public detail::NewtonStep {
 public:
  DeflatedStep(const BifurcationOptions& opt, const std::vector<const Eigen::VectorXd*>& deflate,
               const std::vector<int>& free, double size)
      : p_(opt.deflation_power), sigma_(opt.deflation_shift), deflate_(deflate), free_(free), size_(size) {}

  bool solve(detail::SolveContext& c, const Eigen::VectorXd& u, const detail::NewtonIterate& at, Eigen::VectorXd& du,
             std::string* why) override {
    *why = "no Newton step";
    if (!solve_tangent(c.A.Kff(), at.kdiag, -at.r, du)) return false;
    const Eigen::VectorXd xf = gather(u, c.free());
    if (!deflate_.empty()) {
      // The deflated step is tau times the Newton step, tau = 1 / (1 - grad(log M) . du).
      Eigen::VectorXd w = Eigen::VectorXd::Zero(xf.size());
      for (const auto* s : deflate_) {
        const Eigen::VectorXd e = xf - *s;
        const double dist2 = e.squaredNorm();
        if (!(dist2 > 0)) return false;
        const double dn = std::pow(std::sqrt(dist2) / size_, -p_);
        w += (-p_ * dn / dist2 / (dn + sigma_)) * e;
      }
      const double denom = 1 - w.dot(du);
      if (!(std::abs(denom) > 1e-14)) return false;
      du /= denom;
    }
    m0_ = deflated_norm(xf, at.rn);
    return true;
  }

  double merit(const detail::Eval& trial, const Eigen::VectorXd& x) override {
    return deflated_norm(gather(x, free_), trial.r.norm());
  }
  bool accept(const detail::NewtonIterate&, double merit, double alpha, const Eigen::VectorXd&) override {
    return merit <= (1 - 1e-4 * alpha) * m0_;
  }

 private:
  // |M(u) R(u)| from the free dofs xf and |R(u)| (|R(u)| without deflation).
  double deflated_norm(const Eigen::VectorXd& xf, double rn) const {
    double m = 1;
    for (const auto* s : deflate_) m *= std::pow((xf - *s).norm() / size_, -p_) + sigma_;
    return m * rn;
  }

  double p_, sigma_;
  const std::vector<const Eigen::VectorXd*>& deflate_;
  const std::vector<int>& free_;
  double size_;
  double m0_ = 0;
};

class Tracer {
 public:
  Tracer(const Model& m, const BoundaryConditions& bc, const BifurcationOptions& o)
      : model_(m),
        bc_(bc),
        opt_(o),
        free_(bc.free_dofs(m.num_dofs())),
        size_(structure_size(m)),
        pnorm_(bc.prescribed_norm()) {}

  BifurcationDiagram run();

 private:
  const Model& model_;
  const BoundaryConditions& bc_;
  const BifurcationOptions& opt_;
  std::vector<int> free_;
  double size_, pnorm_;
  // Assembly and labels; serial, so that sums run in element order. Made once the inputs are
  // checked.
  std::optional<detail::SolveContext> c_;
  BifurcationDiagram d_;
  std::vector<std::vector<Solution>> at_step_;           // claimed solutions per step
  std::vector<std::vector<Eigen::MatrixXd>> vecs_step_;  // lowest eigenvectors, same order

  double t_of(int k) const { return static_cast<double>(k) / opt_.steps; }

  // u with the prescribed dofs at t and the fixed dofs at zero (free dofs kept).
  Eigen::VectorXd with_t(Eigen::VectorXd u, double t) const {
    detail::prescribe(bc_, t, u);
    for (int f : bc_.fixed) u[f] = 0;
    return u;
  }
  void set_free(Eigen::VectorXd& u, const Eigen::VectorXd& xf) const {
    for (size_t k = 0; k < free_.size(); ++k) u[free_[k]] = xf[k];
  }

  // Newton on the free dofs, deflated against `deflate` (free-dof vectors). Returns true when
  // the true residual converged at a point distinct from every deflated solution.
  bool newton(Eigen::VectorXd& u, const std::vector<const Eigen::VectorXd*>& deflate, int* iterations);

  // Tangent predictor from u (converged at t0) to t1: K_ff du_f = -K_fp du_p.
  Eigen::VectorXd predict(const Eigen::VectorXd& u, double t0, double t1);

  BifurcationPoint make_point(int step, const Eigen::VectorXd& u, int iters, Eigen::MatrixXd* vecs);

  // Claimed solution at `step` within tolerance of xf, or -1.
  int find_same(int step, const Eigen::VectorXd& xf) const {
    for (size_t k = 0; k < at_step_[step].size(); ++k)
      if ((at_step_[step][k].xf - xf).norm() <= opt_.same_solution_tolerance * size_) return static_cast<int>(k);
    return -1;
  }
  void claim(int step, int branch, const Eigen::VectorXd& u, Eigen::MatrixXd vecs) {
    at_step_[step].push_back({branch, gather(u, free_)});
    vecs_step_[step].push_back(std::move(vecs));
  }
  const BifurcationPoint& point_of(int branch, int step) const {
    const Branch& b = d_.branches[branch];
    return b.points[step - b.points.front().step];
  }
  bool is_jump(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double dt, double prev_step) const {
    const double moved = (gather(to, free_) - gather(from, free_)).norm();
    // Branches leaving a pitchfork grow like sqrt(t - t_c): allow sqrt(|dp| size) on top.
    const double dp = std::abs(dt) * pnorm_;
    return moved > opt_.max_jump * (dp + prev_step) + std::sqrt(dp * size_) + opt_.same_solution_tolerance * size_;
  }
  // Continues every live branch from step k-1 to k; sets `end` of those that cannot.
  void continue_step(int k);
  void search(int k);
  void continue_backwards(int b);
};

bool Tracer::newton(Eigen::VectorXd& u, const std::vector<const Eigen::VectorXd*>& deflate, int* iterations) {
  ++d_.newton_solves;
  if (free_.empty()) return true;
  detail::NewtonSettings set;
  set.max_iterations = opt_.max_iterations;
  set.residual_tolerance = opt_.residual_tolerance;
  set.correction_tolerance = opt_.correction_tolerance;
  set.line_search_trials = 12;
  set.correction_relative_to_state = false;
  // The deflated residual has its own scale: no round-off floor on |r|.
  set.roundoff_floor = false;
  // An iterate that wandered farther than twice the structure's size has lost its way.
  set.max_distance = 2 * size_;
  DeflatedStep step(opt_, deflate, free_, size_);
  const Summary s = detail::newton_iterate(*c_, u, set, step);
  if (iterations) *iterations = s.iterations;
  if (!s.ok()) return false;
  const Eigen::VectorXd xf = gather(u, free_);
  for (const auto* x : deflate)
    if ((xf - *x).norm() <= opt_.same_solution_tolerance * size_) return false;
  return true;
}

Eigen::VectorXd Tracer::predict(const Eigen::VectorXd& u, double t0, double t1) {
  Eigen::VectorXd trial = with_t(u, t1);
  if (free_.empty()) return trial;
  const Eigen::VectorXd rhs = detail::predictor_rhs(*c_, bc_, u, t0, t1);
  Eigen::VectorXd duf;
  if (solve_tangent(c_->A.Kff(), c_->A.max_abs_diagonal(), rhs, duf) &&
      duf.norm() <= opt_.max_jump * std::abs(t1 - t0) * pnorm_)
    detail::add_free(free_, duf, 1.0, trial);
  return trial;
}

BifurcationPoint Tracer::make_point(int step, const Eigen::VectorXd& u, int iters, Eigen::MatrixXd* vecs) {
  BifurcationPoint pt;
  pt.step = step;
  pt.load_factor = t_of(step);
  pt.displacement = pt.load_factor * pnorm_;
  pt.u = u;
  pt.newton_iterations = iters;
  Eigen::VectorXd g;
  c_->A.evaluate(u, &g, true, &pt.energy);
  pt.reaction = detail::prescribed_reaction(bc_, g);
  Eigen::VectorXd vals;
  const int count = std::max(opt_.num_eigenvalues, opt_.eigenvectors);
  pt.stable = detail::label_state(*c_, u, count, opt_.stability_tolerance, detail::Modes::Always, &vals, vecs);
  if (vecs && vecs->cols() > opt_.eigenvectors) *vecs = vecs->leftCols(opt_.eigenvectors).eval();
  const int keep = std::min<int>(opt_.num_eigenvalues, static_cast<int>(vals.size()));
  pt.lowest_eigenvalues.assign(vals.data(), vals.data() + keep);
  pt.min_eigenvalue = vals.size() > 0 ? vals[0] : 0;
  return pt;
}

void Tracer::continue_step(int k) {
  const double t0 = t_of(k - 1), t1 = t_of(k);
  struct Candidate {
    int b = 0;
    bool ok = false;
    Eigen::VectorXd u;
    int its = 0;
    double move = 0;
  };
  auto last_of = [&](int b) -> const BifurcationPoint& { return d_.branches[b].points.back(); };
  auto prev_step_of = [&](int b) {
    const auto& pts = d_.branches[b].points;
    return pts.size() >= 2 ? (gather(pts.back().u, free_) - gather(pts[pts.size() - 2].u, free_)).norm() : 0.0;
  };
  auto attempt = [&](int b, Eigen::VectorXd guess, const std::vector<const Eigen::VectorXd*>& defl, Candidate* c) {
    if (!newton(guess, defl, &c->its)) return false;
    if (is_jump(last_of(b).u, guess, t1 - t0, prev_step_of(b))) return false;
    c->u = guess;
    c->ok = true;
    c->move = (gather(guess, free_) - gather(last_of(b).u, free_)).norm();
    return true;
  };
  auto accept = [&](int b, const Candidate& c) {
    Eigen::MatrixXd vecs;
    d_.branches[b].points.push_back(make_point(k, c.u, c.its, &vecs));
    claim(k, b, c.u, std::move(vecs));
  };

  // Phase 1: plain Newton from the tangent predictor (or the previous point) for every live branch.
  std::vector<Candidate> cands;
  for (size_t b = 0; b < d_.branches.size(); ++b) {
    const Branch& br = d_.branches[b];
    if (br.end != "end" || br.points.back().step != k - 1) continue;
    Candidate c;
    c.b = static_cast<int>(b);
    const std::vector<const Eigen::VectorXd*> none;
    if (!attempt(c.b, predict(br.points.back().u, t0, t1), none, &c))
      attempt(c.b, with_t(br.points.back().u, t1), none, &c);
    cands.push_back(c);
  }
  // Phase 2: a solution reached by several branches goes to the one that moved least (the
  // others jumped to it); unique solutions are accepted.
  std::vector<int> order;
  for (size_t i = 0; i < cands.size(); ++i)
    if (cands[i].ok) order.push_back(static_cast<int>(i));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cands[a].move < cands[b].move; });
  std::vector<int> losers;
  for (int i : order) {
    if (find_same(k, gather(cands[i].u, free_)) < 0)
      accept(cands[i].b, cands[i]);
    else
      losers.push_back(i);
  }
  for (const auto& c : cands)
    if (!c.ok) d_.branches[c.b].end = "lost";  // Newton failed or jumped: a fold, or the branch ends
  // Phase 3: a branch that reached a solution another branch holds looks for a distinct one
  // nearby (deflated against every solution of the step); failing that, it merges into the
  // nearest solution of the step.
  for (int i : losers) {
    const int b = cands[i].b;
    const Branch& br = d_.branches[b];
    const BifurcationPoint last = br.points.back();
    std::vector<const Eigen::VectorXd*> claimed;
    for (const auto& s : at_step_[k]) claimed.push_back(&s.xf);
    std::vector<Eigen::VectorXd> guesses = {with_t(last.u, t1)};
    if (br.points.size() >= 2) guesses.push_back(with_t(2 * last.u - br.points[br.points.size() - 2].u, t1));
    guesses.push_back(predict(last.u, t0, t1));
    bool done = false;
    for (const auto& guess : guesses) {
      Candidate c;
      if (attempt(b, guess, claimed, &c)) {
        accept(b, c);
        done = true;
        break;
      }
    }
    if (done) continue;
    int nearest = -1;
    double best = std::numeric_limits<double>::infinity();
    const Eigen::VectorXd xl = gather(last.u, free_);
    for (size_t q = 0; q < at_step_[k].size(); ++q) {
      const double dist = (at_step_[k][q].xf - xl).norm();
      if (dist < best) {
        best = dist;
        nearest = static_cast<int>(q);
      }
    }
    Branch& bm = d_.branches[b];
    if (nearest >= 0) {
      Eigen::VectorXd un = with_t(last.u, t1);
      set_free(un, at_step_[k][nearest].xf);
      if (!is_jump(last.u, un, t1 - t0, prev_step_of(b))) {
        const int other = at_step_[k][nearest].branch;
        bm.points.push_back(point_of(other, k));
        bm.end = "merged";
        bm.merged_into = other;
        continue;
      }
    }
    bm.end = "lost";
  }
}

void Tracer::continue_backwards(int b) {
  while (true) {
    Branch& br = d_.branches[b];
    const BifurcationPoint first = br.points.front();
    if (first.step == 0) return;
    const int j = first.step - 1;
    const double t0 = t_of(first.step), t1 = t_of(j);
    double prev_step = 0;
    if (br.points.size() >= 2) prev_step = (gather(br.points[1].u, free_) - gather(first.u, free_)).norm();
    Eigen::VectorXd sol;
    int its = 0;
    bool ok = false;
    for (const Eigen::VectorXd& guess : {predict(first.u, t0, t1), with_t(first.u, t1)}) {
      Eigen::VectorXd g = guess;
      if (newton(g, {}, &its) && !is_jump(first.u, g, t0 - t1, prev_step)) {
        sol = g;
        ok = true;
        break;
      }
    }
    if (!ok) return;
    const int same = find_same(j, gather(sol, free_));
    if (same >= 0) {
      const int other = at_step_[j][same].branch;
      br.points.insert(br.points.begin(), point_of(other, j));
      br.parent = other;
      br.joined = true;
      return;
    }
    Eigen::MatrixXd vecs;
    BifurcationPoint pt = make_point(j, sol, its, &vecs);
    br.points.insert(br.points.begin(), pt);
    claim(j, b, sol, std::move(vecs));
  }
}

void Tracer::search(int k) {
  const double t = t_of(k);
  // Guesses: the previous step's solutions (moved to t), then this step's solutions perturbed
  // along their lowest modes; new solutions are perturbed in turn.
  std::vector<std::pair<int, Eigen::VectorXd>> seeds;  // (seed branch, guess)
  if (k > 0)
    for (const auto& s : at_step_[k - 1]) {
      Eigen::VectorXd u = with_t(Eigen::VectorXd::Zero(model_.num_dofs()), t);
      set_free(u, s.xf);
      seeds.emplace_back(s.branch, u);
    }
  size_t next_perturbed = 0;
  size_t next_seed = 0;
  std::deque<Eigen::VectorXd> rejected;  // stable addresses for the deflation pointers
  while (static_cast<int>(d_.branches.size()) < opt_.max_branches) {
    if (next_seed == seeds.size()) {
      if (next_perturbed == at_step_[k].size()) break;
      // Perturbations of one more solution of this step.
      const Solution& s = at_step_[k][next_perturbed];
      const Eigen::MatrixXd& V = vecs_step_[k][next_perturbed];
      ++next_perturbed;
      for (int e = 0; e < V.cols(); ++e)
        for (double a : opt_.perturbations)
          for (double sign : {1.0, -1.0}) {
            Eigen::VectorXd u = with_t(Eigen::VectorXd::Zero(model_.num_dofs()), t);
            set_free(u, s.xf + sign * a * size_ * V.col(e).normalized());
            seeds.emplace_back(s.branch, u);
          }
      continue;
    }
    auto [from, guess] = seeds[next_seed++];
    std::vector<const Eigen::VectorXd*> defl;
    for (const auto& s : at_step_[k]) defl.push_back(&s.xf);
    for (const auto& x : rejected) defl.push_back(&x);
    int its = 0;
    if (!newton(guess, defl, &its)) continue;
    if (find_same(k, gather(guess, free_)) >= 0) continue;
    if (!(model_.energy(guess).total() <= opt_.max_energy)) {
      // Too energetic to record; deflate it too so the next guesses look elsewhere.
      rejected.push_back(gather(guess, free_));
      continue;
    }
    Branch nb;
    nb.id = static_cast<int>(d_.branches.size());
    nb.parent = from;
    nb.found_at_step = k;
    Eigen::MatrixXd vecs;
    nb.points.push_back(make_point(k, guess, its, &vecs));
    d_.branches.push_back(nb);
    claim(k, nb.id, guess, std::move(vecs));
    if (k == opt_.steps) d_.branches.back().end = "end";
    if (opt_.continue_backwards) continue_backwards(nb.id);
  }
}

BifurcationDiagram Tracer::run() {
  d_.steps = opt_.steps;
  d_.size = size_;
  d_.free_dofs = free_;
  std::string err;
  if (!opt_.IsValid(&err) || !bc_.check(model_.num_dofs(), &err)) {
    d_.summary.termination = Termination::Failed;
    d_.summary.message = err;
    return d_;
  }
  if (bc_.prescribed.empty() || !(pnorm_ > 0)) {
    d_.summary.termination = Termination::Failed;
    d_.summary.message = "no displacement is prescribed: a bifurcation diagram needs displacement control";
    return d_;
  }
  if (!model_.check(&err)) {
    d_.summary.termination = Termination::Infeasible;
    d_.summary.message = err;
    return d_;
  }
  c_.emplace(model_, free_, LinearSolverKind::Auto, 1, kDenseEigenMaxDofs);
  at_step_.assign(opt_.steps + 1, {});
  vecs_step_.assign(opt_.steps + 1, {});
  // The undeformed state: Newton from zero (it is an equilibrium of a stress-free pattern).
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(model_.num_dofs());
  int its = 0;
  if (!newton(u0, {}, &its)) {
    d_.summary.termination = Termination::Failed;
    d_.summary.message = "no equilibrium at zero imposed displacement (the undeformed state is not stress-free?)";
    return d_;
  }
  {
    Branch b0;
    b0.id = 0;
    Eigen::MatrixXd vecs;
    b0.points.push_back(make_point(0, u0, its, &vecs));
    d_.branches.push_back(b0);
    claim(0, 0, u0, std::move(vecs));
  }
  if (opt_.search_initial) search(0);
  int capped_at = -1;
  for (int k = 1; k <= opt_.steps; ++k) {
    continue_step(k);
    if (k % opt_.search_every == 0 || k == opt_.steps) {
      if (static_cast<int>(d_.branches.size()) >= opt_.max_branches) {
        if (capped_at < 0) capped_at = k;
      } else {
        search(k);
      }
    }
  }
  // Branches still live at the last step reached the end.
  for (auto& b : d_.branches)
    if (b.end == "end" && b.points.back().step != opt_.steps) b.end = "lost";
  int ns = 0, nu = 0;
  for (const auto& b : d_.branches) {
    ns += b.num_stable();
    nu += b.num_unstable();
  }
  std::ostringstream m;
  m << "traced " << d_.branches.size() << " branch" << (d_.branches.size() == 1 ? "" : "es") << " over " << opt_.steps
    << " steps (" << ns << " stable and " << nu << " unstable points)";
  if (capped_at >= 0 || static_cast<int>(d_.branches.size()) >= opt_.max_branches)
    m << "; max_branches = " << opt_.max_branches << " reached"
      << (capped_at >= 0 ? " (no search from step " + std::to_string(capped_at) + " on)" : std::string())
      << ": raise it to look for more";
  d_.summary.termination = Termination::Converged;
  d_.summary.message = m.str();
  d_.summary.iterations = d_.newton_solves;
  return d_;
}

}  // namespace

BifurcationDiagram trace_bifurcation(const Model& model, const BoundaryConditions& bc,
                                     const BifurcationOptions& options) {
  Tracer t(model, bc, options);
  return t.run();
}

}  // namespace oristudio
