// The output folder's life cycle (studio/common/output_folder.h, docs/reliability.md), through the CLI:
// each way a folder could be lost or left half-written, as a regression test. Runs are spawned as child processes;
// signals are sent by the test (or, where the moment matters, by the run itself at a named
// point, ORISTUDIO_TEST_SIGNAL, so that nothing depends on timing).
#include <catch2/catch.hpp>

#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_util.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using json = nlohmann::json;

namespace {

using namespace clitest;

// The folder holds exactly the files its summary lists (summary.json included).
void check_consistent(const fs::path& dir) {
  const json s = json::parse(slurp(dir / "summary.json"));
  std::set<std::string> listed, present;
  for (const auto& f : s["files"]) listed.insert(f.get<std::string>());
  for (const auto& kv : contents(dir)) present.insert(kv.first);
  CHECK(listed == present);
}

// A finished one-crease analysis in `out`: a short run whose files differ from the staged ones.
void finished_run(const fs::path& dir, const fs::path& out) {
  REQUIRE(run(args({"run", workflow("one-crease.yaml").string(), "-o", out.string(), "--unset", "design"}), dir) == 0);
  check_consistent(out);
}

}  // namespace

TEST_CASE("output folder: a rerun that writes less leaves nothing of the earlier run", "[cli][output-folder]") {
  const fs::path dir = scratch("rerun-less");
  const fs::path out = dir / "out";
  REQUIRE(
      run({"run", workflow("one-crease.yaml").string(), "-o", out.string(), "-q", "--set", "output.png={every: 30}"},
          dir) == 0);
  CHECK(fs::exists(out / "history.csv"));
  CHECK(fs::exists(out / "vtu_optimal"));
  check_consistent(out);
  // The same workflow as an analysis without images: history, optimum, VTU and PNGs go.
  REQUIRE(run(args({"run", workflow("one-crease.yaml").string(), "-o", out.string(), "--unset", "design"}), dir) == 0);
  check_consistent(out);
  CHECK_FALSE(fs::exists(out / "history.csv"));
  CHECK_FALSE(fs::exists(out / "vtu_optimal"));
  CHECK_FALSE(fs::exists(out / "frames_initial"));
  CHECK(run_folders(out).empty());
}

TEST_CASE("output folder: an interrupted rerun replaces the earlier result with a summary that says so",
          "[cli][output-folder][signals]") {
  const fs::path dir = scratch("interrupted-rerun");
  const fs::path out = dir / "out";
  finished_run(dir, out);
  SECTION("SIGINT, at the end of stage 1 (sent by the run itself)") {
    const int rc = run(args({"run", workflow("three-crease-staged.yaml").string(), "-o", out.string()}), dir,
                       "after-stage=1:SIGINT");
    CHECK(rc == 130);
  }
  SECTION("SIGTERM, sent by the test while the run is stopped after stage 1") {
    const Child c = spawn(args({"run", workflow("three-crease-staged.yaml").string(), "-o", out.string()}), dir,
                          "after-stage=1:SIGSTOP");
    wait_stopped(c);
    kill(c.pid, SIGTERM);
    kill(c.pid, SIGCONT);
    CHECK(wait_for(c) == 143);
  }
  const json s = json::parse(slurp(out / "summary.json"));
  INFO(s.dump(2));
  CHECK(s["name"] == "three-crease-staged");  // the earlier summary is gone
  CHECK(s["status"] == "interrupted");
  CHECK(s["exit_code"].get<int>() >= 130);
  CHECK(s["interrupted"]["step"] == "staged");
  // What finished is kept: stages 0 and 1, complete, and the stages table with their rows.
  REQUIRE(s["stages"].size() == 2);
  for (const char* st : {"stage_00", "stage_01"}) {
    CHECK(fs::exists(out / st / "profile_optimal.csv"));
    CHECK(fs::exists(out / st / "profile_unoptimized.csv"));
  }
  CHECK_FALSE(fs::exists(out / "stage_02"));
  CHECK(fs::exists(out / "history.csv"));
  check_consistent(out);
  CHECK(run_folders(out).empty());
}

TEST_CASE("output folder: a killed rerun leaves the earlier result as it was", "[cli][output-folder][signals]") {
  const fs::path dir = scratch("killed-rerun");
  const fs::path out = dir / "out";
  finished_run(dir, out);
  const auto before = contents(out);
  const int rc = run(args({"run", workflow("three-crease-staged.yaml").string(), "-o", out.string()}), dir,
                     "after-stage=0:SIGKILL");
  CHECK(rc == 128 + SIGKILL);
  CHECK(contents(out) == before);  // byte for byte, and no file of the killed run
  // The killed run's own folder is hidden, holds stage 0 and no summary.
  const auto left = run_folders(out);
  REQUIRE(left.size() == 1);
  CHECK(fs::exists(left[0] / "stage_00" / "profile_optimal.csv"));
  CHECK_FALSE(fs::exists(left[0] / "summary.json"));
  // The next run into the folder clears it away.
  finished_run(dir, out);
  CHECK(run_folders(out).empty());
}

TEST_CASE("output folder: a second run into a folder in use is refused", "[cli][output-folder]") {
  const fs::path dir = scratch("two-runs");
  const fs::path out = dir / "out";
  // The first run holds the folder, stopped after its stage 0.
  const Child first = spawn(args({"run", workflow("three-crease-staged.yaml").string(), "-o", out.string()}), dir,
                            "after-stage=0:SIGSTOP");
  wait_stopped(first);
  const fs::path second_dir = scratch("two-runs-second");
  const Child second = spawn(args({"run", workflow("one-crease.yaml").string(), "-o", out.string()}), second_dir);
  const int rc = wait_for(second);
  INFO(second.err());
  CHECK(rc == 4);
  CHECK_THAT(second.err(), Contains("another oristudio run (pid " + std::to_string(first.pid) + ")"));
  CHECK_THAT(second.err(), Contains("nothing was computed"));
  CHECK_THAT(second.err(), !Contains("analysing"));
  kill(first.pid, SIGTERM);
  kill(first.pid, SIGCONT);
  CHECK(wait_for(first) == 143);
  const json s = json::parse(slurp(out / "summary.json"));
  CHECK(s["name"] == "three-crease-staged");  // only the first run's files
  check_consistent(out);
}

TEST_CASE("output folder: SIGINT during one optimization keeps the history so far", "[cli][output-folder][signals]") {
  const fs::path dir = scratch("sigint-optimization");
  const fs::path out = dir / "out";
  const int rc =
      run(args({"run", workflow("one-crease.yaml").string(), "-o", out.string()}), dir, "after-iteration=2:SIGINT");
  CHECK(rc == 130);
  const json s = json::parse(slurp(out / "summary.json"));
  CHECK(s["status"] == "interrupted");
  CHECK(s["interrupted"]["signal"] == "SIGINT");
  CHECK(s["interrupted"]["step"] == "optimise");
  CHECK(fs::exists(out / "profile_initial.csv"));
  CHECK_FALSE(fs::exists(out / "profile_optimal.csv"));
  // history.csv: the header and the rows of iterations 0..2, recorded before the signal.
  std::istringstream h(slurp(out / "history.csv"));
  std::string line;
  int rows = -1;
  while (std::getline(h, line)) rows += !line.empty();
  CHECK(rows == 3);
  check_consistent(out);
}

TEST_CASE("output folder: empty and root paths are bad input", "[cli][output-folder][errors]") {
  const fs::path dir = scratch("bad-paths");
  const std::string wf = workflow("one-crease.yaml").string();
  SECTION("output.dir: \"\"") {
    const Child c = spawn({"run", wf, "--set", "output.dir=\"\""}, dir);
    CHECK(wait_for(c) == 2);
    CHECK_THAT(c.err(), Contains(":(--set): output.dir: the output folder is empty"));
  }
  SECTION("output.dir: /") {
    const Child c = spawn({"run", wf, "--set", "output.dir=/"}, dir);
    CHECK(wait_for(c) == 2);
    CHECK_THAT(c.err(), Contains("output.dir: the output folder '/' is the file-system root"));
  }
  SECTION("-o ''") {
    const Child c = spawn({"run", wf, "-o", ""}, dir);
    CHECK(wait_for(c) == 2);
    CHECK_THAT(c.err(), Contains("-o: the output folder is empty"));
  }
  SECTION("-o / and -o /tmp/../") {
    for (const std::string o : {"/", "//", "/tmp/.."}) {
      const Child c = spawn({"run", wf, "-o", o}, dir);
      CHECK(wait_for(c) == 2);
      CHECK_THAT(c.err(), Contains("is the file-system root"));
    }
  }
  // Nothing was written anywhere near.
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.insert(e.path().filename().string());
  CHECK(left == std::set<std::string>{"child.stderr", "child.stdout"});
}

TEST_CASE("output folder: a folder that cannot be used is refused before anything is computed",
          "[cli][output-folder]") {
  const fs::path dir = scratch("unusable");
  const std::string wf = workflow("three-crease-staged.yaml").string();
  auto refused = [&](const std::string& o, const std::string& why) {
    const Child c = spawn({"run", wf, "-o", o}, dir);
    CHECK(wait_for(c) == 4);
    INFO(c.err());
    CHECK_THAT(c.err(), Contains(why));
    CHECK_THAT(c.err(), Contains("nothing was computed"));
    CHECK_THAT(c.err(), !Contains("analysing"));
  };
  { std::ofstream(dir / "plain") << "a file\n"; }
  SECTION("a parent that is a file") {
    refused((dir / "plain" / "out").string(), "cannot create the output folder's parent");
  }
  SECTION("a file") { refused((dir / "plain").string(), "exists and is not a folder"); }
  SECTION("a folder of other files") {
    fs::create_directories(dir / "mine");
    { std::ofstream(dir / "mine" / "notes.txt") << "mine\n"; }
    refused((dir / "mine").string(), "not an OriStudio result");
    CHECK(slurp(dir / "mine" / "notes.txt") == "mine\n");
  }
  SECTION("the current folder") { refused(".", "is the current folder or contains it"); }
}

TEST_CASE("output folder: a relative path is relative to the current folder", "[cli][output-folder]") {
  const fs::path dir = scratch("relative");
  fs::create_directories(dir / "here");
  REQUIRE(run(args({"run", workflow("one-crease.yaml").string(), "-o", "rel/out", "--unset", "design"}),
              dir / "here") == 0);
  CHECK(fs::exists(dir / "here" / "rel" / "out" / "summary.json"));
}
