#pragma once
// Staged (continuation) optimization, the paper's Section 3.3 strategy: material parameters and
// optimizer tolerances are moved from initial to final values over M steps (eq. 26-27), each
// stage warm-started from the previous optimum, so the optimizer follows a stable branch.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "design/design.h"

namespace oristudio {

enum class ScheduleLaw {
  Cubic,     ///< v_k = v_ini + (v_fin - v_ini) k^3 / M^3   (eq. 26-27)
  Linear,    ///< v_k = v_ini + (v_fin - v_ini) k / M
  Geometric  ///< v_k = v_ini (v_fin / v_ini)^(k / M)       (same-sign, non-zero ends)
};
const char* to_string(ScheduleLaw l);

/// One scheduled quantity. `key` is "materials.<family>.<parameter>" or one of
/// "optimizer.xtol_rel", "optimizer.ftol_rel", "optimizer.optimality_tolerance".
struct ScheduleEntry {
  std::string key;
  double initial = 0, final = 0;
  ScheduleLaw law = ScheduleLaw::Cubic;
  std::string where;
};

struct StageSchedule {
  int M = 10;  ///< stages k = 0..M (M + 1 optimizations)
  /// The law of entries that name none (the studio copies it into each entry it reads).
  ScheduleLaw law = ScheduleLaw::Cubic;
  std::vector<ScheduleEntry> entries;
  /// Value of entry e at stage k.
  static double value(const ScheduleEntry& e, int k, int M);
  /// The declared options (count, law); the entries are a list of their own.
  static const OptionSpecList<StageSchedule>& Declared();
  /// The declared options, then every entry (finite ends, a key that can be scheduled, a
  /// geometric law between values of one sign).
  bool IsValid(std::string* error) const;
};

/// The bistability verdict of a design along its path (paper Sections 2-4): a second stable
/// state with zero reaction exists, confirmed by releasing the load there and checking the
/// tangent's eigenvalues.
struct BistabilityVerdict {
  bool bistable = false;
  /// false when the path cannot tell (no prescribed displacement, or fewer than 3 states: an
  /// interior minimum needs a state on each side); `bistable` is then false and means nothing.
  bool decided = true;
  int state = -1;             ///< path state nearest the second stable state
  double displacement = 0;    ///< of the released equilibrium along the imposed direction
  double energy = 0;          ///< stored energy there (> 0: metastable)
  double min_eigenvalue = 0;  ///< of the released tangent (> 0: stable)
  std::string message;
};

/// Looks for interior local minima of the energy profile (the reaction changes sign from
/// negative to positive); at each, releases the prescribed dofs, re-converges (energy descent)
/// and accepts the state if it is a strict minimum (lowest eigenvalue > 0) away from the
/// undeformed configuration.
BistabilityVerdict assess_bistability(const SceneInstance& scene, const PathResult& path);

/// The energy barrier of a profile (find_energy_barrier, objective.h) with peaks from state 1
/// on; 0 if the profile has no local minimum after a peak. `peak`/`valley` receive the state
/// indices (or -1).
double energy_barrier(const PathResult& path, int* peak = nullptr, int* valley = nullptr);

struct StageResult {
  int stage = 0;
  std::map<std::string, double> parameters;  ///< scheduled values at this stage
  OptimizationSummary optimization;
  DesignEvaluation evaluation;  ///< analysis of the stage optimum
  BistabilityVerdict bistability;
  double energy_barrier = 0;
};

struct StagedSummary {
  Termination termination = Termination::Failed;
  std::string message;
  int failed_stage = -1;  ///< -1: every stage finished
  std::vector<StageResult> stages;
  double seconds = 0;
};

using StageCallback = std::function<void(const StageResult&)>;
using StageIterationCallback = std::function<void(int stage, const IterationRecord&)>;

/// Runs the stages. `scene` is modified (material parameters set per stage). A stage whose
/// optimization fails (infeasible, diverged) stops the run: the summary names the stage and why,
/// and `on_stage` has already been called for every stage that finished. An exception thrown by a
/// callback (on_stage, on_iteration, problem.path.progress) ends the run and propagates, after
/// on_stage was called for the stages that finished before it.
/// Resuming a run: `finished` holds the optimizations of stages 0 .. n-1 from an earlier run of
/// the same problem and schedule (e.g. read back from a checkpoint). They are not optimized
/// again: each is re-analysed at its stage's parameters (its evaluation, bistability verdict and
/// barrier are recomputed, bitwise as the first time) and passed to on_stage; the run goes on at
/// stage n, warm-started from stage n-1's optimum, and gives what an uninterrupted run gives.
StagedSummary run_stages(SceneBuilder& scene, const DesignProblem& problem, const StageSchedule& schedule,
                         StageCallback on_stage = nullptr, StageIterationCallback on_iteration = nullptr,
                         const std::vector<OptimizationSummary>& finished = {});

}  // namespace oristudio
