// A run: the output folder's life cycle (output_folder.h) around the workflow's steps (steps.h).
#include "run/run.h"

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "common/interrupt.h"
#include "common/output_folder.h"
#include "run/run_context.h"
#include "run/steps.h"
#include "outputs/summary_json.h"

namespace oristudio::studio {

namespace {

// --resume: the checkpoint of the newest earlier run into the folder that is this run (same
// fingerprint); `from` receives its folder. Why none was taken goes to `notes`.
std::optional<Checkpoint> find_checkpoint(const OutputFolder& folder, const std::string& fingerprint, std::string* from,
                                          std::vector<std::string>* notes) {
  for (const std::string& dir : folder.earlier_runs()) {
    std::ifstream in(dir + "/" + kCheckpointFile);
    if (!in) continue;
    std::stringstream text;
    text << in.rdbuf();
    std::string why;
    const auto c = parse_checkpoint(text.str(), &why);
    if (!c) {
      notes->push_back("--resume: " + dir + "/" + kCheckpointFile + " is not readable (" + why +
                       "); not resumed from it");
    } else if (c->fingerprint != fingerprint) {
      notes->push_back("--resume: the checkpoint in " + dir +
                       " is of another computation (another workflow, other --set/--unset edits, or a changed input "
                       "file, plugin or program); not resumed from it");
    } else {
      *from = dir;
      return c;
    }
  }
  notes->push_back("--resume: no checkpoint of this run in or beside " + folder.target() +
                   " (only an interrupted or killed staged run leaves one); running from the start");
  return std::nullopt;
}

}  // namespace

int run_workflow(const Workflow& w, PluginLoader& loader, const RunOptions& ro) {
  Log log(ro.quiet, ro.silent);
  const std::string dir = ro.output_dir.empty() ? w.output.dir : ro.output_dir;
  const std::string bad = output_path_problem(dir);
  if (!bad.empty()) {
    std::cerr << "oristudio: error: " << bad << "; nothing was written\n";
    return kExitBadInput;
  }
  // The folder is checked, locked and proven writable before the first solve.
  std::unique_ptr<OutputFolder> folder;
  const std::string fingerprint = w.staged ? run_fingerprint(run_inputs(w, loader), ro.overrides) : "";
  std::optional<Checkpoint> resume;
  std::string resumed_from;
  std::vector<std::string> notes;
  try {
    folder = std::make_unique<OutputFolder>(dir, w.file);
    if (ro.resume && !w.staged)
      notes.push_back("--resume applies to staged runs only; running from the start");
    else if (ro.resume)
      resume = find_checkpoint(*folder, fingerprint, &resumed_from, &notes);
    folder->start();  // removes the folders of earlier killed runs: the checkpoint is read first
  } catch (const OutputFolderError& e) {
    std::cerr << "oristudio: error: " << e.what() << "; nothing was computed\n";
    return kExitOutput;
  }
  InterruptHandler interrupts;
  OutputFiles out(folder->staging(), log);
  for (const auto& m : w.warnings) out.warn(m);
  for (const auto& m : notes) out.warn(m);
  Writers writers = make_writers(w.output, out);
  RunContext c(w, loader, log, out, writers);
  c.summary["settings"] = settings_json(w, dir);  // the folder as given, not the staging one
  c.checkpoint.fingerprint = fingerprint;
  if (resume) {
    c.checkpoint = *resume;
    c.resumed_stages = resume->stages.size();
    c.summary["resumed"] = {{"from", resumed_from}, {"stages", c.resumed_stages}};
    log.info("resuming from " + resumed_from + ": " + std::to_string(c.resumed_stages) + " finished stage(s)");
    // At once, so that a run killed before its next stage still leaves the checkpoint.
    c.guarded_output("checkpoint", [&] { out.write(kCheckpointFile, checkpoint_text(c.checkpoint)); });
  }
  run_pipeline(c);
  writers.clear();  // stops a private display
  // Without its summary the run's folder is not a result: the target is left as it was.
  if (!c.summary_written) return c.code;
  try {
    folder->commit();
  } catch (const OutputFolderError& e) {
    std::cerr << "oristudio: error: " << e.what() << "\n";
    return kExitOutput;
  }
  const std::string& target = folder->target();
  if (c.code == kExitOk)
    log.info(c.message + "; outputs in " + target);
  else if (!ro.silent)  // an ensemble's case: the ensemble's progress line and table say it
    std::cerr << "oristudio: "
              << (c.interrupted           ? ""
                  : c.code == kExitSolver ? "solver/optimizer failure: "
                                          : "error: ")
              << c.message << " (outputs in " << target << ")\n";
  return c.code;
}

}  // namespace oristudio::studio
