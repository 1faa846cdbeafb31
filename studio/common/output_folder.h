#pragma once
// The life cycle of a run's output folder (docs/reliability.md, "The output folder"):
//   1. before anything is computed: the path is checked (not empty, not the file-system root,
//      not the current folder or one of its parents; an existing folder must be empty or an
//      earlier OriStudio result), its parent folders are created, and a lock is taken
//      (flock on <parent>/.<name>.lock): a second run into the same folder is refused;
//   2. the run writes into a fresh folder beside the target, <parent>/.<name>.run-XXXXXX,
//      which proves the file system writable before the first solve;
//   3. when the run ends with its summary (finished, failed with exit 3, interrupted), commit()
//      puts that folder in the target's place in one rename (an exchange of the two names where
//      the file system can) and removes the earlier result. A run killed before that leaves the
//      target as it was and its own folder, without summary.json, under the hidden name; the
//      next run into the target removes it (or, with --resume, continues from its checkpoint).
#include <stdexcept>
#include <string>
#include <vector>

namespace oristudio::studio {

/// An output path that is bad input (exit code 2): empty, or the file-system root.
/// Returns "" when `dir` is acceptable, else what is wrong with it.
std::string output_path_problem(const std::string& dir);

/// The output folder cannot be used (exit code 4): not writable, locked by another run, or an
/// existing folder that is not an OriStudio result.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFolder {
 public:
  /// Step 1 above. `dir` is the folder as given (relative paths are relative to the current
  /// working directory); `workflow_file` must not lie inside it. Throws OutputFolderError.
  OutputFolder(const std::string& dir, const std::string& workflow_file);
  /// Removes the run's folder if it was not committed and holds no checkpoint.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The target, absolute.
  const std::string& target() const { return target_; }
  /// The folder the run writes into (empty before start()).
  const std::string& staging() const { return staging_; }

  /// Folders an earlier run of this target left, newest first: run folders of killed runs, then
  /// the target itself. (--resume looks for a checkpoint in them.)
  std::vector<std::string> earlier_runs() const;
  /// Step 2: creates the run's folder and removes those of earlier killed runs.
  void start();
  /// Step 3. Throws OutputFolderError if the target could not be replaced (the run's folder is
  /// then kept, and named in the message).
  void commit();
  /// Instead of start() and commit(), for an ensemble (docs/ensembles.md): it writes into the
  /// target itself, whose finished cases must outlive an interrupted ensemble (each case is a run
  /// with its own folder life cycle inside it; the ensemble's files are written atomically).
  /// Creates the target and proves it writable; `clear`: removes what it holds first (an
  /// earlier result, checked by the constructor).
  void start_in_place(bool clear);

 private:
  std::string target_, parent_, name_, staging_;
  int lock_fd_ = -1;
  bool committed_ = false;
  std::vector<std::string> stale_runs() const;
};

/// The file a run keeps its resume checkpoint in, inside its folder (checkpoint.h).
extern const char* const kCheckpointFile;
/// The file an ensemble writes first into its folder: an unfinished ensemble is a result too.
extern const char* const kEnsemblePlanFile;

}  // namespace oristudio::studio
