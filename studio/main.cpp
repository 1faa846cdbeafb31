// oristudio: the command line of OriStudio.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include <oristudio/plugin_loader.h>
#include <oristudio/version.h>

#include "ensemble/ensemble.h"
#include "ensemble/mpi_session.h"
#include "common/output_folder.h"
#include "common/pattern_report.h"
#include "run/check_gradient.h"
#include "run/run.h"
#include "workflow/workflow.h"
#include "workflow/workflow_options.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

int print_plugins(PluginLoader& loader, const std::vector<std::string>& extra) {
  for (const auto& d : extra) loader.prepend_path(d);
  std::vector<std::string> errors;
  auto all = loader.load_all(&errors);
  std::cout << "Plugin search path:\n";
  for (const auto& d : loader.search_path()) std::cout << "  " << d << "\n";
  for (PluginKind kind : {PluginKind::Pattern, PluginKind::BarLaw, PluginKind::SpringLaw, PluginKind::Objective}) {
    std::cout << "\n" << to_string(kind) << " plugins:\n";
    for (const auto* p : all) {
      if (p->entry.kind != kind) continue;
      std::cout << "\n  " << p->entry.name << "  (" << p->library << ")\n    " << p->entry.doc << "\n";
      for (const auto& s : p->params.specs()) {
        std::cout << "    - " << s.name << " (" << to_string(s.type);
        const std::string r = s.range_string();
        if (!r.empty()) std::cout << ", " << r;
        std::cout << ", " << (s.required() ? "required" : "default " + to_string(*s.default_value)) << "): " << s.doc
                  << "\n";
      }
    }
  }
  for (const auto& e : errors) std::cerr << "oristudio: error: " << e << "\n";
  return errors.empty() ? kExitOk : kExitBadInput;
}

// `oristudio validate`: what the workflow is, its warnings; writes nothing.
int validate_command(const std::string& file, const Workflow& w) {
  if (!w.pattern_report.figures.empty())
    std::cout << file << ": pattern " << w.scene.pattern << ": " << pattern_report_text(w.pattern_report) << "\n";
  for (const auto& m : w.warnings) std::cerr << "oristudio: warning: " << m << "\n";
  std::cout << file << ": valid ("
            << (w.optimize ? "optimization of " + std::to_string(w.design.size()) + " variable(s)" : "analysis only")
            << ")\n";
  return kExitOk;
}

// `oristudio check-gradient`: 0 when the adjoint gradient agrees with central differences, 3
// when a component differs or a design does not evaluate, 2 without design variables.
int check_gradient_command(const std::string& file, const Workflow& w, PluginLoader& loader,
                           const GradientCheckOptions& o) {
  if (w.design.empty()) {
    std::cerr << file << ": check-gradient: the workflow has no design variables (a `design:` block)\n";
    return kExitBadInput;
  }
  for (const auto& m : w.warnings) std::cerr << "oristudio: warning: " << m << "\n";
  const GradientCheck c = check_gradient(w, loader, o);
  std::cout << gradient_check_text(c);
  return c.ok ? kExitOk : kExitSolver;
}

// Loads the workflow; on bad input prints every message and returns false with *code set.
bool load_or_report(const std::string& file, const std::vector<std::string>& sets, PluginLoader& loader,
                    const MpiSession* mpi, Workflow* w, int* code) {
  try {
    *w = load_workflow(file, sets, loader);
    return true;
  } catch (const WorkflowError& e) {
    *code = kExitBadInput;
    if (mpi && mpi->rank() != 0) return false;  // rank 0 says it
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    std::cerr << "oristudio: " << e.messages().size() << " error(s) in " << file << "; nothing was written\n";
  } catch (const PluginError& e) {
    *code = kExitBadInput;
    std::cerr << file << ": " << e.what() << "\noristudio: nothing was written\n";
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"OriStudio: shape optimization of non-rigid origami (bar-and-hinge model)"};
  app.set_version_flag("--version", std::string("oristudio ") + ORISTUDIO_VERSION_STRING + " (plugin API " +
                                        std::to_string(ORISTUDIO_API_VERSION) + ")");
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 internal error, 2 bad input, 3 solver/optimizer failure, 4 output not written or "
      "output folder unusable (e.g. in use by another run), 130/143 interrupted by SIGINT/SIGTERM.");

  std::string file, outdir;
  std::vector<std::string> sets, plugin_dirs;
  bool quiet = false;
  // --set and --unset edit the workflow in command-line order (each occurrence is appended as it
  // is parsed); --unset key.path is passed on as key.path=~, which removes the key.
  auto add_edits = [&](CLI::App* cmd) {
    cmd->add_option_function<std::vector<std::string>>(
           "--set", [&](const std::vector<std::string>& v) { sets.insert(sets.end(), v.begin(), v.end()); },
           "override a workflow value: key.path=value (repeatable; value ~ or null removes the key)")
        ->trigger_on_parse();
    cmd->add_option_function<std::vector<std::string>>(
           "--unset",
           [&](const std::vector<std::string>& v) {
             for (const auto& k : v) {
               if (k.empty() || k.find('=') != std::string::npos)
                 throw CLI::ValidationError("--unset", "expected key.path (no '='), got '" + k + "'");
               sets.push_back(k + "=~");
             }
           },
           "remove a workflow key: key.path (repeatable; e.g. --unset design for an analysis only)")
        ->trigger_on_parse();
  };
  auto* run = app.add_subcommand("run", "Validate and run a workflow, writing every output");
  run->add_option("FILE", file, "workflow YAML file")->required();
  auto* output_opt =
      run->add_option("-o,--output", outdir, "output folder (overrides output.dir; relative to the current folder)");
  add_edits(run);
  run->add_flag("-q,--quiet", quiet, "only warnings and errors");
  bool resume = false;
  run->add_flag("--resume", resume,
                "a staged run continues after the stages that an interrupted or killed run of the same workflow "
                "and edits into the same output folder finished");
  auto* sweep =
      app.add_subcommand("sweep", "Run a workflow's ensemble block: every case a full run (docs/ensembles.md)");
  sweep->add_option("FILE", file, "workflow YAML file with an ensemble block")->required();
  auto* sweep_output = sweep->add_option("-o,--output", outdir, "ensemble folder (overrides output.dir)");
  add_edits(sweep);
  sweep->add_flag("-q,--quiet", quiet, "only warnings and errors");
  bool restart = false;
  sweep->add_flag("--restart", restart,
                  "run every case again (by default a rerun into the same folder skips the cases that finished)");
  auto* validate = app.add_subcommand("validate", "Check a workflow against the plugins' declarations; write nothing");
  validate->add_option("FILE", file, "workflow YAML file")->required();
  add_edits(validate);
  auto* check = app.add_subcommand("check-gradient",
                                   "Check the adjoint design gradient against central differences at the start design");
  check->add_option("FILE", file, "workflow YAML file with a design block")->required();
  add_edits(check);
  GradientCheckOptions gc;
  check->add_option("--step", gc.step, "relative central-difference step (of each variable's range or size)")
      ->check(CLI::PositiveNumber);
  check->add_option("--tolerance", gc.tolerance, "largest error, relative to the largest gradient component")
      ->check(CLI::PositiveNumber);
  auto* plugins = app.add_subcommand("plugins", "List every plugin on the search path with its parameters");
  plugins->add_option("--path", plugin_dirs, "extra plugin folder (repeatable)");
  bool markdown = false;
  auto* options = app.add_subcommand("options", "List every workflow key: type, default, range, when it applies");
  options->add_flag("--markdown", markdown, "as Markdown (docs/workflow-keys.md is this output)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }
  std::unique_ptr<MpiSession> mpi;
  if (*sweep) {
    mpi = std::make_unique<MpiSession>(&argc, &argv);
    if (!mpi->error().empty()) {
      if (mpi->rank() == 0) std::cerr << "oristudio: error: " << mpi->error() << "; nothing was written\n";
      return kExitBadInput;
    }
    if (mpi->rank() != 0) quiet = true;
  }
  if ((*run && output_opt->count() > 0) || (*sweep && sweep_output->count() > 0)) {
    const std::string bad = output_path_problem(outdir);
    if (!bad.empty()) {
      std::cerr << "oristudio: -o: " << bad << "; nothing was written\n";
      return kExitBadInput;
    }
  }
  try {
    PluginLoader loader;
    if (*plugins) return print_plugins(loader, plugin_dirs);
    if (*options) {
      std::cout << options_reference(markdown);
      return kExitOk;
    }
    Workflow w;
    int code = kExitOk;
    if (!load_or_report(file, sets, loader, mpi.get(), &w, &code)) return code;
    if (*validate) return validate_command(file, w);
    if (*check) return check_gradient_command(file, w, loader, gc);
    if (*sweep) {
      if (!w.has_ensemble) {
        std::cerr << file << ": sweep: the workflow has no ensemble block (docs/ensembles.md); nothing was written\n";
        return kExitBadInput;
      }
      SweepOptions so;
      so.file = file;
      so.sets = sets;
      so.output_dir = outdir;
      so.quiet = quiet;
      so.restart = restart;
      so.mpi = mpi.get();
      return run_sweep(w, loader, so);
    }
    if (w.has_ensemble)
      w.warnings.push_back(file +
                           ": ensemble: `oristudio run` runs the base workflow; `oristudio sweep` runs the ensemble");
    RunOptions ro;
    ro.output_dir = outdir;
    ro.quiet = quiet;
    ro.overrides = sets;
    ro.resume = resume;
    return run_workflow(w, loader, ro);
  } catch (const std::exception& e) {
    std::cerr << "oristudio: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
