// Resume (studio/run/checkpoint.h, docs/reliability.md "Resume"): a staged run killed or
// interrupted after its stage 4, or killed during stage 5, continues with `oristudio run FILE
// --resume` and ends with the files of an uninterrupted run, bitwise (the three-crease staged
// workflow, 11 stages).
#include <catch2/catch.hpp>

#include <signal.h>

#include <map>
#include <nlohmann/json.hpp>

#include "support/cli_util.h"

using namespace clitest;
using json = nlohmann::json;
using Catch::Matchers::Contains;

namespace {

// summary.json without what differs between two runs of one computation by design.
json comparable(const std::string& text) {
  json s = json::parse(text);
  s.erase("timings");
  s.erase("resumed");
  s["settings"].erase("output.dir");  // the folder written: each run has its own
  return s;
}

const std::string kWorkflow = workflow("three-crease-staged.yaml").string();

}  // namespace

TEST_CASE("resume: a staged run stopped after stage 4 resumes to the uninterrupted run's files, bitwise",
          "[cli][resume][signals]") {
  const fs::path dir = scratch("resume");
  const fs::path full = dir / "full", out = dir / "out";
  // The uninterrupted run, every output (CSV, VTU, PNG frames, plots).
  REQUIRE(run({"run", kWorkflow, "-o", full.string(), "-q"}, dir) == 0);
  SECTION("killed (SIGKILL) after stage 4") {
    CHECK(run({"run", kWorkflow, "-o", out.string(), "-q"}, dir, "after-stage=4:SIGKILL") == 128 + SIGKILL);
    CHECK_FALSE(fs::exists(out));  // never committed
    const auto left = run_folders(out);
    REQUIRE(left.size() == 1);
    const json cp = json::parse(slurp(left[0] / "checkpoint.json"));
    CHECK(cp["stages"].size() == 5);
  }
  SECTION("killed (SIGKILL) in the middle of stage 5's optimization") {
    CHECK(run({"run", kWorkflow, "-o", out.string(), "-q"}, dir, "in-stage=5:SIGKILL") == 128 + SIGKILL);
    CHECK_FALSE(fs::exists(out));
    const auto left = run_folders(out);
    REQUIRE(left.size() == 1);
    const json cp = json::parse(slurp(left[0] / "checkpoint.json"));
    CHECK(cp["stages"].size() == 5);  // stages 0-4; stage 5 is optimized again
  }
  SECTION("interrupted (SIGINT) after stage 4") {
    CHECK(run({"run", kWorkflow, "-o", out.string(), "-q"}, dir, "after-stage=4:SIGINT") == 130);
    const json s = json::parse(slurp(out / "summary.json"));
    CHECK(s["status"] == "interrupted");
    CHECK(s["stages"].size() == 5);
    CHECK(std::find(s["files"].begin(), s["files"].end(), "checkpoint.json") != s["files"].end());
  }
  const Child r = spawn({"run", kWorkflow, "-o", out.string(), "--resume"}, dir);
  CHECK(wait_for(r) == 0);
  INFO(r.err());
  CHECK_THAT(r.err(), Contains("resuming from") && Contains("5 finished stage(s)"));
  CHECK_THAT(r.err(), !Contains("stage 4/10  iteration"));  // stages 0-4 were not optimized again
  CHECK_THAT(r.err(), Contains("stage 5/10  iteration"));
  const auto a = contents(full), b = contents(out);
  std::vector<std::string> names_a, names_b;
  for (const auto& kv : a) names_a.push_back(kv.first);
  for (const auto& kv : b) names_b.push_back(kv.first);
  REQUIRE(names_a == names_b);  // no checkpoint left, nothing missing
  for (const auto& kv : a) {
    INFO(kv.first);
    if (kv.first == "summary.json")
      CHECK(comparable(kv.second) == comparable(b.at(kv.first)));
    else
      CHECK(kv.second == b.at(kv.first));  // bitwise
  }
  const json s = json::parse(b.at("summary.json"));
  CHECK(s["resumed"]["stages"] == 5);
  CHECK(run_folders(out).empty());
}

TEST_CASE("resume: a checkpoint of another computation is not used", "[cli][resume]") {
  const fs::path dir = scratch("resume-other");
  const fs::path out = dir / "out";
  CHECK(run(args({"run", kWorkflow, "-o", out.string()}), dir, "after-stage=1:SIGINT") == 130);
  // Other edits: another computation, run from the start.
  const auto second = args({"run", kWorkflow, "-o", out.string(), "--resume", "--set", "stages.count=3"});
  const Child r = spawn(second, dir);
  CHECK(wait_for(r) == 0);
  CHECK_THAT(r.err(), Contains("is of another computation"));
  CHECK_THAT(r.err(), Contains("no checkpoint of this run"));
  const json s = json::parse(slurp(out / "summary.json"));
  CHECK_FALSE(s.contains("resumed"));
  CHECK(s["stages"].size() == 4);
  // Nothing to resume at all: a warning, and a run from the start.
  const Child again = spawn(second, dir);
  CHECK(wait_for(again) == 0);
  CHECK_THAT(again.err(), Contains("no checkpoint of this run"));
}
