#include "design/stages.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "path/newton.h"

namespace oristudio {

const char* to_string(ScheduleLaw l) {
  switch (l) {
    case ScheduleLaw::Cubic:
      return "cubic";
    case ScheduleLaw::Linear:
      return "linear";
    case ScheduleLaw::Geometric:
      return "geometric";
  }
  return "?";
}

double StageSchedule::value(const ScheduleEntry& e, int k, int M) {
  if (M == 0) return e.final;
  const double t = static_cast<double>(k) / M;
  switch (e.law) {
    case ScheduleLaw::Cubic:
      return e.initial + (e.final - e.initial) * t * t * t;  // eq. (26)
    case ScheduleLaw::Linear:
      return e.initial + (e.final - e.initial) * t;
    case ScheduleLaw::Geometric:
      return e.initial * std::pow(e.final / e.initial, t);
  }
  return e.final;
}

const OptionSpecList<StageSchedule>& StageSchedule::Declared() {
  static const OptionSpecList<StageSchedule> d = [] {
    OptionSpecList<StageSchedule> o;
    o.integer("count", &StageSchedule::M, "M: stages k = 0 .. M, each an optimization warm-started from the last")
        .at_least(0)
        .at_most(1000)
        .required();
    o.choice("law", &StageSchedule::law,
             std::vector<std::pair<std::string, ScheduleLaw>>{
                 {"cubic", ScheduleLaw::Cubic}, {"linear", ScheduleLaw::Linear}, {"geometric", ScheduleLaw::Geometric}},
             "how scheduled values move from initial to final: cubic (eq. 26-27), linear, geometric; "
             "an entry may name its own")
        .noun("schedule law");
    return o;
  }();
  return d;
}

bool StageSchedule::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!Declared().check(*this, error)) return false;
  for (const auto& e : entries) {
    if (!std::isfinite(e.initial) || !std::isfinite(e.final))
      return fail(e.where + ": initial and final must be finite");
    if (e.law == ScheduleLaw::Geometric && !(e.initial * e.final > 0))
      return fail(e.where + ": a geometric schedule needs non-zero initial and final values of the same sign");
    const bool material = e.key.rfind("materials.", 0) == 0 && e.key.find('.', 10) != std::string::npos;
    const bool opt =
        e.key == "optimizer.xtol_rel" || e.key == "optimizer.ftol_rel" || e.key == "optimizer.optimality_tolerance";
    if (!material && !opt)
      return fail(e.where + ": cannot schedule '" + e.key +
                  "': use materials.<family>.<parameter> or optimizer.xtol_rel / ftol_rel / optimality_tolerance");
  }
  return true;
}

double energy_barrier(const PathResult& path, int* peak, int* valley) {
  std::vector<double> E, R;
  for (const auto& s : path.states) {
    E.push_back(s.energy.total());
    R.push_back(s.reaction);
  }
  const EnergyBarrier b = find_energy_barrier(E, R, 1);
  if (peak) *peak = b.peak;
  if (valley) *valley = b.valley;
  return b.value;
}

BistabilityVerdict assess_bistability(const SceneInstance& scene, const PathResult& path) {
  BistabilityVerdict v;
  const auto& st = path.states;
  const Model& m = scene.model;
  BoundaryConditions released = scene.bc;
  released.prescribed.clear();
  const auto free = released.free_dofs(m.num_dofs());
  const double nv = scene.bc.prescribed_norm();
  if (nv == 0) {
    v.decided = false;
    v.message = "undecided: no prescribed displacement path to examine";
    return v;
  }
  if (st.size() < 3) {
    v.decided = false;
    v.message = "undecided: the path has " + std::to_string(st.size()) +
                " states, too coarse to find a second well (an interior energy minimum needs a state on each side); "
                "use more increments (analysis.increments, 20 or more)";
    return v;
  }
  Eigen::VectorXd w = Eigen::VectorXd::Zero(m.num_dofs());
  for (const auto& p : scene.bc.prescribed) w[p.dof] = p.value / nv;
  double size = 0;
  for (int c = 0; c < m.dim; ++c) {
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < m.num_nodes(); ++i) {
      lo = std::min(lo, m.X0[i * m.dim + c]);
      hi = std::max(hi, m.X0[i * m.dim + c]);
    }
    size = std::max(size, hi - lo);
  }
  int candidates = 0;
  std::string why = "the energy profile has no interior local minimum (no zero-reaction state after the start)";
  for (size_t k = 1; k < st.size(); ++k) {
    const bool interior = k + 1 < st.size();
    const double e = st[k].energy.total();
    // The last state counts when the energy still falls into it: the second well may lie just
    // beyond the end of the path, and releasing the load finds it.
    const bool local_min =
        interior ? (e <= st[k - 1].energy.total() && e <= st[k + 1].energy.total()) : (e < st[k - 1].energy.total());
    if (!local_min || st[k].displacement < 1e-6 * nv) continue;
    ++candidates;
    Eigen::VectorXd u = st[k].u;
    NewtonOptions no;
    no.max_iterations = 200;
    no.residual_tolerance = 1e-10;
    const Summary s = detail::newton(m, free, u, no, true);
    if (!s.ok()) {
      why = "releasing the load at state " + std::to_string(k) + " did not converge: " + s.message;
      continue;
    }
    Eigen::VectorXd vals;
    lowest_eigenpairs(m, free, u, 1, &vals, nullptr);
    const double d = w.dot(u);
    // The released state must stay away from the undeformed one (which is always stable).
    if (std::abs(d) < 0.05 * nv || u.norm() < 1e-3 * size) {
      why = "releasing the load at state " + std::to_string(k) + " returns to the undeformed configuration";
      continue;
    }
    double kmax = 0;
    {
      Eigen::SparseMatrix<double> K;
      m.energy_gradient_hessian(u, nullptr, &K);
      const auto Kff = restrict_to(K, free);
      for (int c = 0; c < Kff.outerSize(); ++c)
        for (Eigen::SparseMatrix<double>::InnerIterator it(Kff, c); it; ++it)
          if (it.row() == it.col()) kmax = std::max(kmax, std::abs(it.value()));
    }
    if (!(vals.size() > 0 && vals[0] > 1e-10 * std::max(kmax, 1e-300))) {
      why = "the released state near increment " + std::to_string(k) + " is not a strict minimum (lowest eigenvalue " +
            (vals.size() ? std::to_string(vals[0]) : std::string("n/a")) + ")";
      continue;
    }
    v.bistable = true;
    v.state = static_cast<int>(k);
    v.displacement = d;
    v.energy = m.energy(u).total();
    v.min_eigenvalue = vals[0];
    std::ostringstream msg;
    msg << "bistable: a second stable state at displacement " << d << " (energy " << v.energy << ", lowest eigenvalue "
        << vals[0] << " after releasing the load)";
    v.message = msg.str();
    return v;
  }
  v.message = "not bistable: " + why;
  return v;
}

StagedSummary run_stages(SceneBuilder& scene, const DesignProblem& problem, const StageSchedule& schedule,
                         StageCallback on_stage, StageIterationCallback on_iteration,
                         const std::vector<OptimizationSummary>& finished) {
  StagedSummary out;
  const auto t0 = std::chrono::steady_clock::now();
  std::string err;
  if (!schedule.IsValid(&err)) {
    out.termination = Termination::Failed;
    out.message = err;
    return out;
  }
  DesignProblem P = problem;
  for (int k = 0; k <= schedule.M; ++k) {
    StageResult r;
    r.stage = k;
    for (const auto& e : schedule.entries) {
      const double v = StageSchedule::value(e, k, schedule.M);
      r.parameters[e.key] = v;
      if (e.key == "optimizer.xtol_rel")
        P.optimizer.xtol_rel = v;
      else if (e.key == "optimizer.ftol_rel")
        P.optimizer.ftol_rel = v;
      else if (e.key == "optimizer.optimality_tolerance")
        P.optimizer.optimality_tolerance = v;
      else {
        const std::string rest = e.key.substr(10);
        const auto dot = rest.find('.');
        try {
          scene.set_material_param(rest.substr(0, dot), rest.substr(dot + 1), v);
        } catch (const std::exception& ex) {
          out.termination = Termination::Failed;
          out.failed_stage = k;
          out.message = "stage " + std::to_string(k) + ": " + ex.what();
          out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          return out;
        }
      }
    }
    if (static_cast<size_t>(k) < finished.size())
      r.optimization = finished[k];  // resumed: optimized by an earlier run
    else
      r.optimization = optimize_design(scene, P, [&](const IterationRecord& it) {
        if (on_iteration) on_iteration(k, it);
      });
    const Termination t = r.optimization.termination;
    if (t != Termination::Converged && t != Termination::StepLimit) {
      out.termination = t;
      out.failed_stage = k;
      out.message = "stage " + std::to_string(k) + " of " + std::to_string(schedule.M) + " failed (" + to_string(t) +
                    "): " + r.optimization.message +
                    (k == 0 ? std::string("; no stage finished")
                            : "; the outputs of stages 0.." + std::to_string(k - 1) + " are kept");
      out.stages.push_back(r);
      out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return out;
    }
    r.evaluation = evaluate_design(scene, P.variables, P.objectives, P.path, r.optimization.design, false);
    if (r.evaluation.ok) {
      r.bistability = assess_bistability(r.evaluation.scene, r.evaluation.path);
      r.energy_barrier = energy_barrier(r.evaluation.path);
    }
    out.stages.push_back(r);
    if (on_stage) on_stage(out.stages.back());
    // Warm start: the next stage begins at this optimum.
    for (size_t i = 0; i < P.variables.size(); ++i) P.variables[i].initial = r.optimization.design[i];
  }
  // Stages that stopped on a budget (step_limit) were usable warm starts, so the run went on;
  // but the run did not converge, and says which stages to give more evaluations.
  std::string limited;
  for (const auto& st : out.stages)
    if (st.optimization.termination == Termination::StepLimit)
      limited += (limited.empty() ? "" : ", ") + std::to_string(st.stage);
  out.termination = limited.empty() ? Termination::Converged : Termination::StepLimit;
  std::ostringstream m;
  m << schedule.M + 1 << " stages completed";
  if (!limited.empty())
    m << ", but stage(s) " << limited << " stopped on the optimizer's budget before converging "
      << "(raise optimizer.max_evaluations or loosen the tolerances)";
  const auto& last = out.stages.back();
  m << "; final objective " << last.optimization.objective
    << (last.bistability.bistable ? ", bistable" : ", not bistable");
  out.message = m.str();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace oristudio
