#pragma once
// Ensembles (docs/ensembles.md): `oristudio sweep FILE` runs the cases an `ensemble:` block
// describes (a sweep of --set key paths, a multi-start of the optimization, imperfect copies),
// each a full run in cases/NNNN/ with its own summary.json, serially or on MPI ranks, and writes
// ensemble.csv (bitwise the same whatever the number of ranks), timings.csv and summary.json.
#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "workflow/workflow.h"

namespace oristudio::studio {

class MpiSession;

/// One case: the values of the plan's columns, as --set values (key=value).
struct EnsembleCase {
  int id = 0;
  std::vector<std::pair<std::string, std::string>> values;
};

struct EnsemblePlan {
  std::string kind;                  ///< sweep | multistart | imperfections
  std::vector<std::string> columns;  ///< the key of each value of a case
  std::vector<EnsembleCase> cases;
  /// A sweep with imperfections: the imperfect copies of each cell of the sweep (cases
  /// cell * copies .. cell * copies + copies - 1, the first parameters' columns the cell's); 0 for
  /// a plain sweep (one case per cell).
  int copies = 0;
  size_t sweep_columns = 0;  ///< the columns that are the sweep's parameters
  /// A grid sweep: the grid lines of each parameter, as the cases write them (the cells of the
  /// sweep run through them, the last parameter fastest); empty for samples, starts and
  /// imperfections alone.
  std::vector<std::vector<std::string>> grid;
};

/// The cases of `w`'s ensemble block, in id order. Grid: the first parameter varies slowest.
/// Numbers of ranges and samples are written with %.17g (they read back to the same double).
EnsemblePlan make_plan(const Workflow& w);
/// The --set edits of case `c`: the sweep's own edits `sets`, the case's values, the case output
/// settings (minimal: no VTU, PNG, plots) and the removal of the ensemble block.
std::vector<std::string> case_overrides(const Workflow& w, const EnsembleCase& c, const std::vector<std::string>& sets);
/// "0007": the case's folder name under cases/ (at least 4 digits).
std::string case_name(int id, size_t count);

/// What ensemble.csv says of one case (read from its summary.json).
struct CaseResult {
  int id = 0;
  std::string status;  ///< the case's summary status; invalid (bad input), error (no summary)
  int exit_code = 0;
  std::string reason;  ///< the summary's message when the case did not converge
  std::optional<double> objective, barrier, second_displacement, second_energy;
  std::optional<bool> bistable;
  std::optional<long> iterations, newton_iterations;
  std::vector<std::optional<double>> design;  ///< final value of each design variable (w.design order)
  double time_s = 0;                          ///< timings.csv only: wall time of the case
  int rank = 0;                               ///< timings.csv only
  bool ok() const { return exit_code == 0; }
  nlohmann::json to_json() const;
  static CaseResult from_json(const nlohmann::json& j);
};
/// The result of case `id` from its summary.json `s` (design names from `w`).
CaseResult case_result(const Workflow& w, const nlohmann::json& s, int id);

/// ensemble.csv: one row per case in id order; numbers %.17g; no time, no rank (timings.csv).
std::string ensemble_table(const Workflow& w, const EnsemblePlan& plan, const std::vector<CaseResult>& results);
/// timings.csv: case, rank, time_s.
std::string timings_table(const std::vector<CaseResult>& results);
/// summary.json's `multistart` (distinct optima, clustered), `imperfections` (P(bistable) with
/// its sample size and the barrier's spread) or, for a sweep of imperfect copies, `sweep` (the
/// same statistics per cell); null for a plain sweep.
nlohmann::json ensemble_statistics(const Workflow& w, const EnsemblePlan& plan, const std::vector<CaseResult>& results);
/// cells.csv of a sweep of imperfect copies: one row per cell (its parameter values, copies,
/// P(bistable) with its 95 % interval, the barrier's spread), from ensemble_statistics().
std::string cells_table(const EnsemblePlan& plan, const nlohmann::json& stats);

/// The ensemble's plots into `dir` (render layer; with output.plots): a 1D sweep's barrier and
/// verdicts (ensemble_barrier.png), a 2D sweep's verdict map (ensemble_map.png, no barrier
/// contours), a multi-start's distinct optima (ensemble_optima.png). Returns the files written;
/// `warning` says why a plot was not drawn.
std::vector<std::string> write_ensemble_plots(const Workflow& w, const EnsemblePlan& plan,
                                              const std::vector<CaseResult>& results, const std::string& dir,
                                              std::string* warning);

/// Runs cases: a callable that runs case `id` and returns its result.
using CaseRunner = std::function<CaseResult(int id)>;
/// Called on rank 0 for each finished case, in the order they finish; false stops the ensemble.
using CaseDone = std::function<bool(const CaseResult&)>;

struct SweepOptions {
  std::string file;
  std::vector<std::string> sets;  ///< --set / --unset of the sweep, applied to every case
  std::string output_dir;         ///< -o; else the workflow's output.dir
  bool quiet = false;
  bool restart = false;             ///< discard finished cases of an earlier run of this ensemble
  const MpiSession* mpi = nullptr;  ///< the ranks (mpi_session.h); nullptr: serial
};

/// `oristudio sweep`: returns the exit code (0: every case ran, whatever its result; 2 bad input;
/// 3 no case succeeded; 4 output folder; 130/143 interrupted: rerun to resume).
int run_sweep(const Workflow& w, PluginLoader& loader, const SweepOptions& o);

}  // namespace oristudio::studio
