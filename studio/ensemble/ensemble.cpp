// oristudio sweep (ensemble.h): the ensemble's folder, resume, progress, the cases on one or many
// ranks (mpi_session.h), and the ensemble's table and summary.
#include "ensemble/ensemble.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "base/atomic_file.h"
#include <oristudio/version.h>

#include "run/checkpoint.h"
#include "common/interrupt.h"
#include "common/log.h"
#include "ensemble/mpi_session.h"
#include "common/output_folder.h"
#include "run/run.h"
#include "outputs/summary_json.h"

namespace oristudio::studio {

using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::optional<json> read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  json j = json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

// "1 min 10 s", "42 s".
std::string duration_text(double s) {
  const long t = static_cast<long>(s + 0.5);
  return t >= 60 ? std::to_string(t / 60) + " min " + std::to_string(t % 60) + " s" : std::to_string(t) + " s";
}

struct Sweep {
  const Workflow& w;
  PluginLoader& loader;
  const SweepOptions& o;
  EnsemblePlan plan;
  std::string dir;
  int rank = 0;

  std::string case_dir(int id) const { return dir + "/cases/" + case_name(id, plan.cases.size()); }

  // A full run of case `id` into its folder; never throws.
  CaseResult run_case(int id) const {
    const auto t0 = Clock::now();
    CaseResult r;
    r.id = id;
    r.rank = rank;
    try {
      const std::vector<std::string> edits = case_overrides(w, plan.cases.at(id), o.sets);
      Workflow wc;
      try {
        wc = load_workflow(o.file, edits, loader);
      } catch (const WorkflowError& e) {
        r.status = "invalid";
        r.exit_code = kExitBadInput;
        r.reason = e.messages().empty() ? e.what() : e.messages().front();
        return r;
      }
      // What an unfinished case left (the ensemble owns its cases: its lock keeps other runs out).
      std::error_code ec;
      fs::remove_all(case_dir(id), ec);
      RunOptions ro;
      ro.output_dir = case_dir(id);
      ro.quiet = ro.silent = true;
      ro.overrides = edits;
      const int rc = run_workflow(wc, loader, ro);
      // The case's lock file (output_folder.h): the ensemble's own lock keeps other runs out.
      fs::remove(dir + "/cases/." + case_name(id, plan.cases.size()) + ".lock", ec);
      if (const auto s = read_json(case_dir(id) + "/summary.json"); s && rc != kExitBadInput) {
        r = case_result(w, *s, id);
        r.rank = rank;
      } else {
        r.status = rc == kExitBadInput ? "invalid" : "error";
        r.exit_code = rc;
        r.reason = "the case wrote no summary (exit code " + std::to_string(rc) + ")";
      }
    } catch (const std::exception& e) {
      r.status = "error";
      r.exit_code = kExitInternal;
      r.reason = e.what();
    }
    r.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }

  // A case that finished in an earlier run: its folder has a summary of a run that ended.
  std::optional<CaseResult> finished(int id) const {
    const auto s = read_json(case_dir(id) + "/summary.json");
    if (!s || !s->contains("oristudio_version") || s->value("status", "") == "interrupted") return std::nullopt;
    return case_result(w, *s, id);
  }
};

// The fingerprint of the whole ensemble: the inputs of the run, the sweep's edits and every
// case's edits (run_fingerprint, checkpoint.h).
std::string plan_fingerprint(const Sweep& s) {
  std::vector<std::string> edits = s.o.sets;
  for (const auto& c : s.plan.cases) {
    edits.push_back("--case " + std::to_string(c.id));
    for (const auto& e : case_overrides(s.w, c, {})) edits.push_back(e);
  }
  return run_fingerprint(run_inputs(s.w, s.loader), edits);
}

json plan_json(const Sweep& s, const std::string& fingerprint) {
  json cases = json::array();
  for (const auto& c : s.plan.cases) {
    json v = json::object();
    for (const auto& kv : c.values) v[kv.first] = kv.second;
    cases.push_back({{"id", c.id}, {"folder", "cases/" + case_name(c.id, s.plan.cases.size())}, {"values", v}});
  }
  return {{"oristudio_version", ORISTUDIO_VERSION_STRING},
          {"workflow", s.w.file},
          {"fingerprint", fingerprint},
          {"kind", s.plan.kind},
          {"columns", s.plan.columns},
          {"cases", cases}};
}

// What rank 0 keeps while the cases run.
struct Tally {
  std::vector<std::optional<CaseResult>> results;
  size_t done = 0, failed = 0, resumed = 0, ran = 0, todo = 0;
  int interrupted = 0;  // the signal that stopped a case
  Clock::time_point t0 = Clock::now(), last_table = Clock::now();

  std::vector<CaseResult> finished() const {
    std::vector<CaseResult> v;
    for (const auto& r : results)
      if (r) v.push_back(*r);
    return v;
  }
};

void write_tables(const Sweep& s, const Tally& t) {
  const auto v = t.finished();
  write_file_atomic(s.dir + "/ensemble.csv", ensemble_table(s.w, s.plan, v));
  write_file_atomic(s.dir + "/timings.csv", timings_table(v));
  if (s.plan.copies > 0)
    write_file_atomic(s.dir + "/cells.csv", cells_table(s.plan, ensemble_statistics(s.w, s.plan, v)));
}

// The ensemble's summary.json, written last; `plots`: the plot files written.
int write_summary(const Sweep& s, const Tally& t, int ranks, const std::vector<std::string>& plots,
                  const std::string& warning) {
  const size_t total = s.plan.cases.size();
  const bool complete = t.done == total;
  const bool none_ok = complete && t.failed == total;
  const int code = t.interrupted ? 128 + t.interrupted : !complete ? kExitInternal : none_ok ? kExitSolver : kExitOk;
  json j;
  j["oristudio_version"] = ORISTUDIO_VERSION_STRING;
  j["workflow"] = s.w.file;
  j["name"] = s.w.name;
  j["kind"] = s.plan.kind;
  j["status"] = t.interrupted ? "interrupted" : none_ok ? "failed" : complete ? "finished" : "incomplete";
  j["message"] = t.interrupted ? "interrupted by " + signal_name(t.interrupted) + " after " + std::to_string(t.done) +
                                     " of " + std::to_string(total) + " cases; rerun the same command to run the others"
                 : none_ok ? "every case failed (ensemble.csv gives each reason)"
                           : std::to_string(total) + " cases, " + std::to_string(t.failed) + " failed";
  j["exit_code"] = code;
  j["cases"] = {{"total", total}, {"finished", t.done}, {"failed", t.failed}, {"from_earlier_run", t.resumed}};
  j["columns"] = s.plan.columns;
  j["ranks"] = ranks;
  const json stats = ensemble_statistics(s.w, s.plan, t.finished());
  if (!stats.is_null()) j[s.plan.kind] = stats;
  j["settings"] = settings_json(s.w, s.dir);
  double cases_s = 0;
  for (const auto& r : t.results)
    if (r) cases_s += r->time_s;
  j["timings"] = {{"total_s", std::chrono::duration<double>(Clock::now() - t.t0).count()}, {"cases_s", cases_s}};
  j["warnings"] = warning.empty() ? json::array() : json::array({warning});
  j["files"] = {kEnsemblePlanFile, "ensemble.csv", "timings.csv"};
  if (s.plan.copies > 0) j["files"].push_back("cells.csv");
  for (const auto& p : plots) j["files"].push_back(p);
  j["files"].push_back("cases/");
  j["files"].push_back("summary.json");
  write_file_atomic(s.dir + "/summary.json", j.dump(2) + "\n");
  return code;
}

// Rank 0's folder: checked, locked, resumed or cleared, the plan written; the finished cases read.
std::unique_ptr<OutputFolder> open_folder(Sweep& s, Tally& t, Log& log) {
  auto folder = std::make_unique<OutputFolder>(s.dir, s.w.file);
  const std::string fp = plan_fingerprint(s);
  const auto old = read_json(folder->target() + "/" + kEnsemblePlanFile);
  const bool same = old && old->value("fingerprint", "") == fp;
  if (old && !same && !s.o.restart)
    log.info("the folder holds another ensemble (another workflow, other edits or another program): starting afresh");
  const bool resume = same && !s.o.restart;
  folder->start_in_place(!resume);
  s.dir = folder->target();
  if (!resume) write_file_atomic(s.dir + "/" + kEnsemblePlanFile, plan_json(s, fp).dump(2) + "\n");
  make_dirs(s.dir + "/cases");
  t.results.assign(s.plan.cases.size(), std::nullopt);
  if (!resume) return folder;
  for (const auto& c : s.plan.cases)
    if (auto r = s.finished(c.id)) {
      t.failed += !r->ok();
      t.results[c.id] = *r;
      ++t.resumed;
    }
  t.done = t.resumed;
  if (t.resumed)
    log.info("resuming: " + std::to_string(t.resumed) + " of " + std::to_string(s.plan.cases.size()) +
             " cases finished in an earlier run");
  return folder;
}

}  // namespace

int run_sweep(const Workflow& w, PluginLoader& loader, const SweepOptions& o) {
  const MpiSession* mpi = o.mpi;
  const int rank = mpi ? mpi->rank() : 0, ranks = mpi ? mpi->size() : 1;
  Log log(o.quiet || rank != 0);
  Sweep s{w, loader, o, make_plan(w), o.output_dir.empty() ? w.output.dir : o.output_dir, rank};
  // A case that is not a valid workflow is a result (a corner of a map may be no design at all),
  // but an ensemble none of whose cases is valid (a swept key that is not a workflow key) is bad
  // input: the first case's messages say why.
  std::vector<std::string> first_errors;
  for (const auto& c : s.plan.cases) {
    try {
      load_workflow(o.file, case_overrides(w, c, o.sets), loader);
      first_errors.clear();
      break;
    } catch (const WorkflowError& e) {
      if (first_errors.empty()) first_errors = e.messages();
    }
  }
  if (!first_errors.empty()) {
    if (rank == 0) {
      for (const auto& m : first_errors) std::cerr << m << "\n";
      std::cerr << "oristudio: no case of the ensemble is a valid workflow (the first: "
                << s.plan.cases.front().values.front().first << "=" << s.plan.cases.front().values.front().second
                << ", ...); nothing was written\n";
    }
    return kExitBadInput;
  }
  Tally t;
  std::unique_ptr<OutputFolder> folder;
  int status = kExitOk;
  if (rank == 0) {
    try {
      folder = open_folder(s, t, log);
    } catch (const std::exception& e) {
      std::cerr << "oristudio: error: " << e.what() << "; nothing was computed\n";
      status = kExitOutput;
    }
  }
  if (mpi) status = mpi->broadcast(status);
  if (status != kExitOk) return status;
  if (mpi) s.dir = fs::weakly_canonical(fs::absolute(s.dir)).string();
  const CaseRunner runner = [&](int id) { return s.run_case(id); };
  if (rank != 0) {
    mpi_worker(*mpi, runner);
    return kExitOk;
  }
  std::vector<int> todo;
  for (const auto& c : s.plan.cases)
    if (!t.results[c.id]) todo.push_back(c.id);
  t.todo = todo.size();
  log.info("ensemble of " + std::to_string(s.plan.cases.size()) + " cases (" + s.plan.kind + "), " +
           std::to_string(todo.size()) + " to run on " + std::to_string(ranks) + " rank(s); outputs in " + s.dir);
  InterruptHandler interrupts;
  const CaseDone done = [&](const CaseResult& r) {
    if (r.exit_code == 128 + 2 || r.exit_code == 128 + 15) {  // the case was interrupted: not finished
      t.interrupted = r.exit_code - 128;
      return false;
    }
    t.results[r.id] = r;
    ++t.done;
    ++t.ran;
    t.failed += !r.ok();
    const double el = std::chrono::duration<double>(Clock::now() - t.t0).count();
    const double left = el / t.ran * (t.todo - t.ran);
    log.info("ensemble: " + std::to_string(t.done) + "/" + std::to_string(s.plan.cases.size()) + " cases done, " +
             std::to_string(t.failed) + " failed, " + duration_text(el) + " elapsed, about " + duration_text(left) +
             " left" + (r.ok() ? "" : " (case " + std::to_string(r.id) + ": " + r.status + ")"));
    if (Clock::now() - t.last_table > std::chrono::seconds(2)) {
      write_tables(s, t);
      t.last_table = Clock::now();
    }
    if (const int sig = interrupt_signal()) t.interrupted = sig;
    return t.interrupted == 0;
  };
  if (mpi && mpi->size() > 1) {
    mpi_run_cases(*mpi, todo, runner, done);
  } else {
    for (int id : todo) {
      if (const int sig = interrupt_signal()) {
        t.interrupted = sig;
        break;
      }
      if (!done(s.run_case(id))) break;
    }
  }
  try {
    write_tables(s, t);
    std::vector<std::string> plots;
    std::string warning;
#if ORISTUDIO_HAVE_RENDER
    if (!t.interrupted) plots = write_ensemble_plots(w, s.plan, t.finished(), s.dir, &warning);
    if (!warning.empty()) log.warn(warning);
#endif
    const int code = write_summary(s, t, ranks, plots, warning);
    if (code == kExitOk || code == kExitSolver)
      log.info("ensemble " + std::string(code ? "failed" : "finished") + ": " + std::to_string(t.done) + " cases, " +
               std::to_string(t.failed) + " failed; table in " + s.dir + "/ensemble.csv");
    else
      std::cerr << "oristudio: ensemble interrupted after " << t.done << " cases; rerun to resume\n";
    return code;
  } catch (const std::exception& e) {
    std::cerr << "oristudio: error: " << e.what() << "\n";
    return kExitOutput;
  }
}

}  // namespace oristudio::studio
