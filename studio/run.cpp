// A run: the workflow's steps (steps.h) over one RunContext, writing into the output folder.
#include "run.h"

#include <iostream>

#include "run_context.h"
#include "steps.h"

namespace oristudio::studio {

int run_workflow(const Workflow& w, PluginLoader& loader, const RunOptions& ro) {
  Log log(ro.quiet);
  std::string dir = ro.output_dir.empty() ? w.output.dir : ro.output_dir;
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  OutputFiles out(dir, log);
  for (const auto& m : w.warnings) out.warn(m);
  Writers writers = make_writers(w.output, out);
  RunContext c(w, loader, log, out, writers);
  for (const Step& step : run_steps())
    if (step.applies(c)) step.run(c);
  if (!c.summary_written) return c.code;
  if (c.code == kExitOk) log.info(c.message + "; outputs in " + out.dir());
  else
    std::cerr << "oristudio: " << (c.code == kExitSolver ? "solver/optimizer failure: " : "error: ") << c.message
              << " (outputs in " << out.dir() << ")\n";
  return c.code;
}

}  // namespace oristudio::studio
