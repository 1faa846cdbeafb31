// A run: the output folder's life cycle (output_folder.h) around the workflow's steps (steps.h).
#include "run.h"

#include <iostream>
#include <memory>

#include "interrupt.h"
#include "output_folder.h"
#include "run_context.h"
#include "steps.h"

namespace oristudio::studio {

int run_workflow(const Workflow& w, PluginLoader& loader, const RunOptions& ro) {
  Log log(ro.quiet);
  const std::string dir = ro.output_dir.empty() ? w.output.dir : ro.output_dir;
  const std::string bad = output_path_problem(dir);
  if (!bad.empty()) {
    std::cerr << "oristudio: error: " << bad << "; nothing was written\n";
    return kExitBadInput;
  }
  // The folder is checked, locked and proven writable before the first solve.
  std::unique_ptr<OutputFolder> folder;
  try {
    folder = std::make_unique<OutputFolder>(dir, w.file);
    folder->start();
  } catch (const OutputFolderError& e) {
    std::cerr << "oristudio: error: " << e.what() << "; nothing was computed\n";
    return kExitOutput;
  }
  InterruptHandler interrupts;
  OutputFiles out(folder->staging(), log);
  for (const auto& m : w.warnings) out.warn(m);
  Writers writers = make_writers(w.output, out);
  RunContext c(w, loader, log, out, writers);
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
  if (c.code == kExitOk) log.info(c.message + "; outputs in " + target);
  else
    std::cerr << "oristudio: "
              << (c.interrupted ? "" : c.code == kExitSolver ? "solver/optimizer failure: " : "error: ") << c.message
              << " (outputs in " << target << ")\n";
  return c.code;
}

}  // namespace oristudio::studio
