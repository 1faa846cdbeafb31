// Declarations of the path solvers' options (path_options.h): the one place their keys, ranges
// and doc lines are stated.
#include "path/path_options.h"

namespace oristudio {

namespace {

bool displacement_control(const PathOptions& o) { return o.control == PathControl::Displacement; }
bool load_control(const PathOptions& o) { return o.control == PathControl::Load; }

}  // namespace

const char* to_string(StabilityLabels labels) {
  switch (labels) {
    case StabilityLabels::Auto:
      return "auto";
    case StabilityLabels::Eigenvalues:
      return "eigenvalues";
    case StabilityLabels::Inertia:
      return "inertia";
  }
  return "auto";
}

bool parse_stability_labels(const std::string& name, StabilityLabels* labels) {
  for (StabilityLabels l : {StabilityLabels::Auto, StabilityLabels::Eigenvalues, StabilityLabels::Inertia})
    if (name == to_string(l)) {
      if (labels) *labels = l;
      return true;
    }
  return false;
}

const OptionSpecList<NewtonAcceleration>& NewtonAcceleration::Declared() {
  static const OptionSpecList<NewtonAcceleration> d = [] {
    OptionSpecList<NewtonAcceleration> o;
    o.boolean("predicted_stop", &NewtonAcceleration::predicted_stop,
              "stop an increment once the residual has converged and the predicted next correction "
              "|du_k|^2 / |du_k-1| is below the correction tolerance (one factorization fewer per increment)");
    o.real("reuse_below", &NewtonAcceleration::reuse_below,
           "re-use the last factorization (chord steps) while |du| < this * size and each step contracts the "
           "correction by half; 0: off")
        .at_least(0)
        .less_than(1);
    o.boolean("secant_predictor", &NewtonAcceleration::secant_predictor,
              "start an increment from the secant through the last two converged states (falls back to the "
              "tangent predictor)");
    return o;
  }();
  return d;
}

bool NewtonAcceleration::IsValid(std::string* error) const {
  if (Declared().check(*this, error)) return true;
  if (error) *error = "acceleration." + *error;
  return false;
}

const OptionSpecList<NewtonOptions>& NewtonOptions::Declared() {
  static const OptionSpecList<NewtonOptions> d = [] {
    OptionSpecList<NewtonOptions> o;
    o.integer("max_iterations", &NewtonOptions::max_iterations, "Newton iterations per increment before it is cut")
        .at_least(1)
        .at_most(100000);
    o.real("residual_tolerance", &NewtonOptions::residual_tolerance,
           "converged when |R_free| <= this * force scale (the reactions, or max |K_ii| * size)")
        .relative_tolerance();
    o.real("correction_tolerance", &NewtonOptions::correction_tolerance,
           "... and the last correction |du| <= this * max(size, |u|)")
        .relative_tolerance();
    o.boolean("line_search", &NewtonOptions::line_search, "backtracking (Armijo) line search on the energy");
    o.integer("max_line_search", &NewtonOptions::max_line_search, "halvings of a step by the line search")
        .at_least(0)
        .at_most(1000);
    o.include("acceleration.", &NewtonOptions::acceleration, NewtonAcceleration::Declared());
    return o;
  }();
  return d;
}

bool NewtonOptions::IsValid(std::string* error) const {
  return Declared().check(*this, error) && acceleration.IsValid(error);
}

const OptionSpecList<PathCommonOptions>& PathCommonOptions::Declared() {
  static const OptionSpecList<PathCommonOptions> d = [] {
    OptionSpecList<PathCommonOptions> o;
    o.boolean("stability", &PathCommonOptions::stability,
              "lowest eigenvalues of the free-dof tangent at every state (stable / unstable labels)");
    const auto labels = [](const PathCommonOptions& p) { return p.stability; };
    o.integer("eigenvalues", &PathCommonOptions::num_eigenvalues, "number of lowest eigenvalues computed per state")
        .at_least(1)
        .at_most(100)
        .when(labels, "stability: true");
    o.real("stability_tolerance", &PathCommonOptions::stability_tolerance,
           "the stability rule (docs/solver.md): stable when lambda_min >= -this * max |K_ii|")
        .at_least(0)
        .less_than(1)
        .when(labels, "stability: true");
    o.boolean("refine_critical_points", &PathCommonOptions::refine_critical_points,
              "locate each zero crossing of the lowest eigenvalue by re-solving inside its increment "
              "(false: linear interpolation)")
        .when(labels, "stability: true");
    o.integer("dense_eigen_max_dofs", &PathCommonOptions::dense_eigen_max_dofs,
              "dense eigen-decomposition up to this many free dofs, shift-invert Lanczos above")
        .at_least(0)
        .at_most(100000)
        .when(labels, "stability: true");
    std::vector<std::pair<std::string, StabilityLabels>> label_kinds;
    for (auto l : {StabilityLabels::Auto, StabilityLabels::Eigenvalues, StabilityLabels::Inertia})
      label_kinds.push_back({to_string(l), l});
    o.choice("labels", &PathCommonOptions::labels, label_kinds,
             "stability labels from eigenvalues or from the inertia of the factorization (Sylvester's law); "
             "auto: eigenvalues up to dense_eigen_max_dofs free dofs, inertia above (docs/solver.md)")
        .noun("stability label method")
        .when(labels, "stability: true");
    std::vector<std::pair<std::string, LinearSolverKind>> solvers;
    for (auto k : {LinearSolverKind::Auto, LinearSolverKind::DenseLDLT, LinearSolverKind::SimplicialLDLT,
                   LinearSolverKind::Cholmod, LinearSolverKind::Mumps})
      solvers.push_back({to_string(k), k});
    o.choice("linear_solver", &PathCommonOptions::linear_solver, solvers,
             "factorization of K_ff; auto chooses by size (docs/performance.md)")
        .noun("linear solver");
    o.integer("threads", &PathCommonOptions::threads, "element-loop threads; 0 = automatic by size, 1 = serial")
        .at_least(0)
        .at_most(64);
    return o;
  }();
  return d;
}

const OptionSpecList<LoadControlOptions>& LoadControlOptions::Declared() {
  static const OptionSpecList<LoadControlOptions> d = [] {
    OptionSpecList<LoadControlOptions> o;
    o.integer("increments", &LoadControlOptions::max_increments, "MGDCM increments at most")
        .at_least(1)
        .at_most(10000000);
    o.real("initial_load_factor", &LoadControlOptions::initial_load_factor,
           "load factor of the first increment (b_lambda); the loads give the direction")
        .greater_than(0);
    o.real("correction_tolerance", &LoadControlOptions::correction_tolerance,
           "converged when the correction |du| <= this * size ...")
        .relative_tolerance();
    o.real("residual_tolerance", &LoadControlOptions::residual_tolerance, "... and |R| <= this * lambda |F|")
        .relative_tolerance();
    o.integer("max_iterations", &LoadControlOptions::max_iterations, "MGDCM iterations per increment")
        .at_least(2)
        .at_most(100000);
    o.integer("slow_iterations", &LoadControlOptions::slow_iterations,
              "more iterations than this halve the load step and redo the increment")
        .at_least(1)
        .at_most(100000);
    o.integer("fast_iterations", &LoadControlOptions::fast_iterations,
              "fewer iterations than this grow the next load step by `growth`")
        .at_least(0)
        .at_most(100000);
    o.real("growth", &LoadControlOptions::growth, "factor of the load step after a fast increment")
        .at_least(1)
        .at_most(10);
    o.integer("max_cuts", &LoadControlOptions::max_cuts, "halvings of the load step before the path stops")
        .at_least(0)
        .at_most(60);
    o.real("max_load_factor", &LoadControlOptions::max_load_factor, "stop once |lambda| reaches this (0: no limit)")
        .at_least(0);
    o.real("max_displacement", &LoadControlOptions::max_displacement,
           "stop once |monitored displacement| reaches this (0: no limit)")
        .at_least(0);
    o.include("acceleration.", &LoadControlOptions::acceleration, NewtonAcceleration::Declared());
    return o;
  }();
  return d;
}

const OptionSpecList<LoadPathOptions>& LoadPathOptions::Declared() {
  static const OptionSpecList<LoadPathOptions> d = [] {
    OptionSpecList<LoadPathOptions> o;
    o.include(
        "", [](LoadPathOptions& s) -> PathCommonOptions& { return s; }, PathCommonOptions::Declared());
    o.include(
        "", [](LoadPathOptions& s) -> LoadControlOptions& { return s; }, LoadControlOptions::Declared());
    return o;
  }();
  return d;
}

bool LoadPathOptions::IsValid(std::string* error) const {
  return Declared().check(*this, error) && acceleration.IsValid(error);
}

const OptionSpecList<PathOptions>& PathOptions::Declared() {
  static const OptionSpecList<PathOptions> d = [] {
    OptionSpecList<PathOptions> o;
    o.string(
         "control", [](PathOptions& s) -> std::string& { return s.control.name; },
         "the path method (path_method.h); displacement: the prescribed displacements stepped from 0; "
         "load: MGDCM on the nodal loads")
        .choices_from(path_method_names)
        .noun("path method");
    o.include(
        "", [](PathOptions& s) -> PathCommonOptions& { return s; }, PathCommonOptions::Declared());
    const char* disp = "control: displacement";
    o.integer("increments", &PathOptions::increments, "equal steps of the prescribed path (cut and regrown adaptively)")
        .at_least(1)
        .at_most(1000000)
        .when(displacement_control, disp);
    o.integer("max_cuts", &PathOptions::max_cuts, "halvings of a failed step, down to 1 / (increments 2^max_cuts)")
        .at_least(0)
        .at_most(60)
        .when(displacement_control, disp);
    o.boolean("stable_tracking", &PathOptions::stable_tracking,
              "leave an unstable equilibrium for the nearby stable branch (a branch switch)")
        .when(displacement_control, disp);
    o.real("perturbation", &PathOptions::perturbation,
           "stable tracking: perturbation along the unstable eigenvector, relative to the structure size")
        .greater_than(0)
        .less_than(1)
        .when([](const PathOptions& p) { return displacement_control(p) && p.stability && p.stable_tracking; },
              "control: displacement, stability and stable_tracking: true");
    o.real("critical_point_tolerance", &PathOptions::critical_point_tolerance,
           "a critical point is located to this fraction of an increment")
        .greater_than(0)
        .less_than(1)
        .when([](const PathOptions& p) { return displacement_control(p) && p.stability && p.refine_critical_points; },
              "control: displacement, stability and refine_critical_points: true");
    o.include("newton.", &PathOptions::newton, NewtonOptions::Declared(), displacement_control, disp);
    o.include("load.", &PathOptions::load, LoadControlOptions::Declared(), load_control, "control: load");
    return o;
  }();
  return d;
}

bool PathOptions::IsValid(std::string* error) const {
  return Declared().check(*this, error) && newton.acceleration.IsValid(error) && load.acceleration.IsValid(error);
}

}  // namespace oristudio
