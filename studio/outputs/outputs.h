#pragma once
// Output writers: one per format (CSV tables, VTU/PVD series, PNG frames, PNG plots, FOLD/OBJ/
// STL exports, GIF/MP4 animations), behind one small interface. A writer
// receives what the run computed (the scenes, the paths, the optimization history, the stages)
// and the workflow's output options, writes its files into the run's output folder and lists
// each one for summary.json's `files`. A new format is one new OutputWriter and one line in
// make_writers() (writers.cpp).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "path/bifurcation.h"
#include "design/design.h"
#include "design/stages.h"

#include "workflow/controls.h"
#include "common/log.h"
#include "workflow/workflow.h"

namespace oristudio::studio {

/// A design whose deformation is written, under its tag ("initial", "optimal").
struct DesignOutput {
  std::string tag;
  const SceneInstance* scene = nullptr;
  const PathResult* path = nullptr;
};

/// One finished stage of a staged run.
struct StageRecord {
  std::string tag;               ///< "stage_03": the stage's folder
  StageResult result;            ///< its optimization and the analysis of its optimum
  DesignEvaluation unoptimized;  ///< the initial design analysed under the stage's parameters
};

/// One optimizer iteration, with the stage it belongs to (0 for a single optimization).
struct HistoryRow {
  int stage = 0;
  IterationRecord record;
};

/// What a run computed, as the writers see it (read-only).
struct RunResults {
  const Workflow* workflow = nullptr;  ///< the workflow, with its output options (workflow->output)
  DisplacementAxis axis;               ///< what the `displacement` columns and plot axes show
  DesignEvaluation initial;
  DesignEvaluation optimal;
  bool have_optimal = false;
  std::vector<HistoryRow> history;
  std::vector<StageRecord> stages;
  std::optional<BifurcationDiagram> bifurcation;
  /// The designs to write: "initial" when its path has states, "optimal" when there is one.
  std::vector<DesignOutput> designs() const;
};

/// The run's output folder as the writers see it: where files go, the list of files written
/// (relative to the folder, in the order written, each once) and the run's warnings.
class OutputFiles {
 public:
  OutputFiles(std::string dir, Log& log) : dir_(std::move(dir)), log_(log) {}
  const std::string& dir() const { return dir_; }
  /// dir/rel.
  std::string path(const std::string& rel) const { return dir_ + "/" + rel; }
  /// Writes `content` to dir/rel atomically (creating its folder) and lists it.
  void write(const std::string& rel, const std::string& content);
  /// Lists a file written by other means (a render call): an absolute path inside dir, or rel.
  void add(const std::string& file);
  const std::vector<std::string>& files() const { return files_; }
  /// Removes dir/rel and its entry in the list (a file that is not part of the result).
  void remove(const std::string& rel);
  /// A warning for the person (logged now) and for summary.json's `warnings`.
  void warn(const std::string& m);
  const std::vector<std::string>& warnings() const { return warnings_; }
  Log& log() { return log_; }

 private:
  std::string dir_;
  Log& log_;
  std::vector<std::string> files_, warnings_;
};

class OutputWriter {
 public:
  virtual ~OutputWriter() = default;
  /// The format, for messages ("csv", "vtu", "png", "plots").
  virtual const char* name() const = 0;
  /// A stage of a staged run has just finished: its files are written at once, so that a later
  /// failure or interruption keeps them.
  virtual void write_stage(const RunResults& run, const StageRecord& stage, OutputFiles& out) {
    (void)run, (void)stage, (void)out;
  }
  /// The run has ended (finished, failed or interrupted): writes everything else of what finished.
  virtual void write(const RunResults& run, OutputFiles& out) = 0;
};

using Writers = std::vector<std::unique_ptr<OutputWriter>>;

/// The writers `options` asks for, in the order they run (CSV first: the cheap, essential files).
/// Warns (on `out`) when the build has no render layer and images or VTU were asked for.
Writers make_writers(const OutputOptions& options, OutputFiles& out);

/// The CSV writer (csv_writer.cpp).
std::unique_ptr<OutputWriter> make_csv_writer();
/// The export writer: FOLD, OBJ, STL (export_writer.cpp).
std::unique_ptr<OutputWriter> make_export_writer();
/// The writers backed by the render layer (VTU, PNG frames, plots; render_writers.cpp), which is
/// compiled only when the render layer is built.
void add_render_writers(const OutputOptions& options, Writers& writers);

}  // namespace oristudio::studio
