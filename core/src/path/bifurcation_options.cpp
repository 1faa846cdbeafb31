// Declaration of the bifurcation tracer's options (bifurcation.h): the one place their keys,
// ranges and doc lines are stated.
#include "path/bifurcation.h"
#include "path/path_options.h"

namespace oristudio {

const OptionSpecList<BifurcationOptions>& BifurcationOptions::Declared() {
  static const OptionSpecList<BifurcationOptions> d = [] {
    using B = BifurcationOptions;
    OptionSpecList<B> o;
    o.integer("steps", &B::steps, "displacement steps: points at t = k / steps").at_least(1).at_most(100000);
    o.integer("max_branches", &B::max_branches, "stop creating branches once this many exist")
        .at_least(1)
        .at_most(1000);
    o.integer("max_iterations", &B::max_iterations, "Newton iterations (plain and deflated) per solve")
        .at_least(1)
        .at_most(100000);
    o.real("residual_tolerance", &B::residual_tolerance, "converged when |R| <= this * force scale ...")
        .relative_tolerance();
    o.real("correction_tolerance", &B::correction_tolerance, "... and the last correction <= this * size")
        .relative_tolerance();
    o.real("deflation_power", &B::deflation_power, "exponent p of the deflation operator").at_least(1).at_most(100);
    o.real("deflation_shift", &B::deflation_shift, "shift sigma of the deflation operator").at_least(0);
    o.integer("eigenvectors", &B::eigenvectors, "lowest modes of each solution perturbed to search for new ones")
        .at_least(0)
        .at_most(100);
    o.real_list("perturbations", &B::perturbations, "search amplitudes, relative to the structure size")
        .greater_than(0);
    o.integer("search_every", &B::search_every, "search for new solutions every this many steps")
        .at_least(1)
        .at_most(100000);
    o.boolean("search_initial", &B::search_initial,
              "also search at t = 0 for equilibria other than the undeformed state");
    o.boolean("continue_backwards", &B::continue_backwards,
              "continue new branches backwards until they meet a known one");
    o.real("max_energy", &B::max_energy, "the search discards new solutions storing more energy (.inf: no limit)")
        .at_least(0)
        .or_infinity();
    o.real("same_solution_tolerance", &B::same_solution_tolerance,
           "two solutions are one when |u_a - u_b| <= this * size")
        .greater_than(0)
        .less_than(1);
    o.real("max_jump", &B::max_jump, "a continued point moving more than this times the expected step jumped branches")
        .greater_than(0);
    o.real("stability_tolerance", &B::stability_tolerance,
           "the stability rule (docs/solver.md): stable when lambda_min >= -this * max |K_ii|")
        .at_least(0)
        .less_than(1);
    o.integer("eigenvalues", &B::num_eigenvalues, "lowest eigenvalues stored per point").at_least(1).at_most(100);
    return o;
  }();
  return d;
}

bool BifurcationOptions::IsValid(std::string* error) const { return Declared().check(*this, error); }

}  // namespace oristudio
