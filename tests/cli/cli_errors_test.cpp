// The oristudio CLI on bad input (studio/main.cpp, studio/workflow/workflow.cpp): every workflow below is
// derived from workflows/one-crease.yaml with one defect, written to a scratch folder, and run
// with `oristudio run FILE -o OUT`. Each must
//   * exit with 2 (bad input),
//   * report the defect as `FILE:LINE:COLUMN: key.path: message`, with the line and column of the
//     defect in the file written here (found by searching the written text, not hard-coded),
//   * write nothing: OUT is not created, the workflow's own output.dir neither, and an existing
//     OUT with a marker file is left byte for byte as it was.
// Plus the happy paths of `validate`, `--version` and `plugins`, and usage errors.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <oristudio/version.h>

#include "support/cli_defects.h"

using namespace cli_test;

TEST_CASE("cli: unknown top-level key with a typo", "[cli][errors]") {
  const std::string text = derive("\nmaterials:", "\nmaterails:");
  const BadRun r = run_bad("typo-top", text);
  expect_message(r, locate(text, "\nmaterails:", 1), "materails",
                 {"unknown key 'materails'", "did you mean 'materials'"});
}

TEST_CASE("cli: unknown plugin parameter", "[cli][errors]") {
  const std::string text = derive("h0: 1.0}", "h00: 1.0}");
  const BadRun r = run_bad("unknown-param", text);
  expect_message(r, locate(text, "h00:"), "pattern.params.h00",
                 {"unknown parameter 'h00'", "one-crease", "did you mean 'h0'"});
}

TEST_CASE("cli: several errors are all reported", "[cli][errors]") {
  const std::string text = derive(derive("h0: 1.0}", "h00: 1.0}"), "increments: 60", "incremnts: 60");
  const BadRun r = run_bad("two-errors", text);
  expect_message(r, locate(text, "h00:"), "pattern.params.h00", {"did you mean 'h0'"});
  expect_message(r, locate(text, "incremnts:"), "analysis.incremnts", {"did you mean 'increments'"});
}

TEST_CASE("cli: wrong type of a plugin parameter", "[cli][errors]") {
  const std::string text = derive("{law: linear-bar, k: 1.0}", "{law: linear-bar, k: abc}");
  const BadRun r = run_bad("wrong-type", text);
  expect_message(r, locate(text, "k: abc", 3), "materials.bar.k", {"expected a real number", "'abc'"});
  // The value is there, only wrong: it must not also be reported as missing.
  INFO("stderr:\n" << r.err);
  CHECK(count_lines_with(r.err, "materials.bar.k:") == 1);
  CHECK_THAT(r.err, !Contains("missing required parameter 'k'"));
}

TEST_CASE("cli: calibrated bar areas cannot be combined with a shape design", "[cli][errors]") {
  const std::string text = derive("\nmaterials:", "\nmodel: {bar_areas: {thickness: 0.1}}\nmaterials:");
  const BadRun r = run_bad("bar-areas-design", text);
  expect_message(r, locate(text, "{thickness"), "model.bar_areas",
                 {"follow the panel geometry", "give the bar law's area"});
}

TEST_CASE("cli: a repeated key is an error, not silently dropped", "[cli][errors]") {
  SECTION("a top-level block given twice") {
    const std::string text = base_workflow() + "analysis:\n  increments: 7\n";
    const BadRun r = run_bad("dup-top", text);
    expect_message(r, locate(text, "analysis:\n  increments: 7", 0), "analysis", {"duplicate key 'analysis'"});
  }
  SECTION("a plugin parameter given twice") {
    const std::string text = derive("k: 0.025}", "k: 0.025, k: 0.5}");
    const BadRun r = run_bad("dup-param", text);
    expect_message(r, locate(text, "k: 0.5"), "materials.spring.k", {"duplicate key 'k'"});
  }
}

TEST_CASE("cli: a plugin folder that does not exist is an error", "[cli][errors]") {
  const std::string text = "plugin_paths: [/nonexistent/oristudio-plugins]\n" + base_workflow();
  const BadRun r = run_bad("plugin-path-missing", text);
  expect_message(r, locate(text, "/nonexistent"), "plugin_paths[0]", {"does not exist"});
}

TEST_CASE("cli: loads under displacement control are accepted with a warning", "[cli]") {
  const fs::path dir = scratch("loads-warning");
  const fs::path file = dir / "loads.yaml";
  spit(file, base_workflow() + "loads:\n  - {nodes: joint, force: {y: -1}}\n");
  const CliResult r = cli("validate " + quote(file.string()), dir);
  INFO("stderr:\n" << r.err);
  CHECK(r.rc == 0);
  CHECK_THAT(r.err, Contains("warning"));
  CHECK_THAT(r.err, Contains("loads have no effect under displacement control"));
}

TEST_CASE("cli: wrong type of a core key", "[cli][errors]") {
  const std::string text = derive("increments: 60", "increments: sixty");
  const BadRun r = run_bad("wrong-type-core", text);
  expect_message(r, locate(text, "sixty"), "analysis.increments", {"expected an integer", "'sixty'"});
}

TEST_CASE("cli: plugin parameter out of its declared range", "[cli][errors]") {
  SECTION("k: -1 for linear-bar (k >= 0)") {
    const std::string text = derive("{law: linear-bar, k: 1.0}", "{law: linear-bar, k: -1}");
    const BadRun r = run_bad("range-k", text);
    expect_message(r, locate(text, "k: -1", 3), "materials.bar.k", {"out of range", "[0, "});
    INFO("stderr:\n" << r.err);
    CHECK(count_lines_with(r.err, "materials.bar.k:") == 1);
    CHECK_THAT(r.err, !Contains("missing required parameter 'k'"));
  }
  SECTION("h0: -1 for one-crease (h0 > 0)") {
    const std::string text = derive("h0: 1.0}", "h0: -1}");
    const BadRun r = run_bad("range-h0", text);
    expect_message(r, locate(text, "h0: -1", 4), "pattern.params.h0", {"out of range", "(0, "});
  }
}

TEST_CASE("cli: h0: 3 is inside h0's declared range but not a valid design", "[cli][errors]") {
  SECTION("with the design block, the design variable's bounds catch it first") {
    const std::string text = derive("h0: 1.0}", "h0: 3}");
    const BadRun r = run_bad("h0-3-design", text);
    expect_message(r, locate(text, "{param: h0"), "design[0]", {"initial value", "outside [lower, upper]"});
  }
  SECTION("without it, the pattern generator refuses h0 >= l0, located at the pattern block") {
    const std::string text = without_design(derive("h0: 1.0}", "h0: 3}"));
    REQUIRE(text.find("design:") == std::string::npos);
    const BadRun r = run_bad("h0-3-pattern", text);
    INFO("stderr:\n" << r.err);
    // The pattern block: its first line (the mapping) or its params line.
    const Loc block = locate(text, "\npattern:\n  name:", 12), params = locate(text, "params: {l0");
    const std::string a = line_starting(r.err, prefix(r.file, block, "pattern"));
    const std::string b = line_starting(r.err, prefix(r.file, params, "pattern.params"));
    const std::string b2 = line_starting(r.err, prefix(r.file, params, "pattern"));
    const std::string line = !a.empty() ? a : !b.empty() ? b : b2;
    REQUIRE_FALSE(line.empty());
    CHECK_THAT(line, Contains("h0 = 3") && Contains("l0 = 2"));
  }
}

TEST_CASE("cli: missing required parameter", "[cli][errors]") {
  const std::string text = derive("{law: linear-bar, k: 1.0}", "{law: linear-bar}");
  const BadRun r = run_bad("missing-k", text);
  expect_message(r, locate(text, "{law: linear-bar}"), "materials.bar.k",
                 {"missing required parameter 'k'", "linear-bar"});
}

TEST_CASE("cli: missing required parameter of a plugin without its params block", "[cli][errors]") {
  // test-good (tests/unit/core/plugin/plugins/good.cpp) declares a required `length`.
  const std::string good = std::string(ORISTUDIO_TEST_PLUGIN_DIR) + "/good";
  INFO("the loader test plugins are built by tests/loader (target ori-test-good)");
  REQUIRE(fs::exists(good + "/ori-test-good.so"));
  std::string text = derive("pattern:\n  name: one-crease\n", "pattern:\n  name: test-good\n");
  text = derive(text, "  params: {l0: 2.0, h0: 1.0}", "");
  text = without_design("plugin_paths: [" + good + "]\n" + text);
  const BadRun r = run_bad("missing-no-block", text);
  INFO("stderr:\n" << r.err);
  const std::string line = line_starting(r.err, r.file.string() + ":");
  REQUIRE_THAT(line, Contains("pattern.params.length: missing required parameter 'length'"));
  // Located in the file (the pattern block), not as if it came from --set.
  CHECK_THAT(line, !Contains("(--set)"));
  const Loc block = locate(text, "\npattern:\n", 1), name = locate(text, "name: test-good");
  const bool at_block = line.rfind(prefix(r.file, block, "pattern.params.length"), 0) == 0 ||
                        line.rfind(prefix(r.file, name, "pattern.params.length"), 0) == 0 ||
                        line.rfind(r.file.string() + ":" + std::to_string(name.line) + ":", 0) == 0;
  CHECK(at_block);
}

TEST_CASE("cli: unknown plugins", "[cli][errors]") {
  SECTION("law") {
    const std::string text = derive("law: linear-bar,", "law: linear-barr,");
    const BadRun r = run_bad("unknown-law", text);
    expect_message(r, locate(text, "linear-barr"), "materials.bar.law",
                   {"'linear-barr'", "did you mean 'linear-bar'", "oristudio plugins"});
  }
  SECTION("pattern") {
    const std::string text = derive("  name: one-crease\n", "  name: one-creas\n");
    const BadRun r = run_bad("unknown-pattern", text);
    expect_message(r, locate(text, "one-creas\n"), "pattern.name", {"'one-creas'", "did you mean 'one-crease'"});
  }
  SECTION("objective") {
    const std::string text = derive("objective: stored-energy", "objective: stored-energie");
    const BadRun r = run_bad("unknown-objective", text);
    expect_message(r, locate(text, "stored-energie"), "objective",
                   {"'stored-energie'", "did you mean 'stored-energy'"});
  }
}

TEST_CASE("cli: a plugin built against another API version, listed through plugin_paths", "[cli][errors]") {
  const std::string dir = std::string(ORISTUDIO_TEST_PLUGIN_DIR) + "/badver";
  const std::string lib = dir + "/ori-test-badver.so";
  REQUIRE(fs::exists(lib));
  const std::string text =
      without_design("plugin_paths: [" + dir + "]\n" + derive("  name: one-crease\n", "  name: test-badver\n"));
  const BadRun r = run_bad("bad-version", text);
  expect_message(r, locate(text, "test-badver\n"), "pattern.name",
                 {lib, "version 999", "version " + std::to_string(ORISTUDIO_API_VERSION)});
}

TEST_CASE("cli: malformed YAML", "[cli][errors]") {
  const std::regex yaml_error("^(.*):([0-9]+):([0-9]+): <yaml>: malformed YAML: .+$");
  auto located_line = [&](const BadRun& r) {
    for (const auto& l : lines_of(r.err)) {
      std::smatch m;
      if (std::regex_match(l, m, yaml_error) && m[1] == r.file.string()) return std::stoi(m[2]);
    }
    return -1;
  };
  SECTION("a tab in the indentation") {
    const std::string text = derive("\n  increments: 60", "\n\tincrements: 60");
    const BadRun r = run_bad("tab", text);
    INFO("stderr:\n" << r.err);
    CHECK(located_line(r) == locate(text, "\tincrements").line);
  }
  // yaml-cpp notices a missing ] or } where the next mapping key starts: the bracket's line or the next.
  SECTION("an unclosed [") {
    const std::string text = derive("fix: [x, y]", "fix: [x, y");
    const BadRun r = run_bad("unclosed-seq", text);
    INFO("stderr:\n" << r.err);
    const int at = located_line(r), bracket = locate(text, "fix: [x, y").line;
    CHECK((at == bracket || at == bracket + 1));
  }
  SECTION("an unclosed {") {
    const std::string text = derive("h0: 1.0}", "h0: 1.0");
    const BadRun r = run_bad("unclosed-map", text);
    INFO("stderr:\n" << r.err);
    const int at = located_line(r), bracket = locate(text, "params: {").line;
    CHECK((at == bracket || at == bracket + 1));
  }
}

TEST_CASE("cli: unknown node set", "[cli][errors]") {
  const std::string text = derive("nodes: joint", "nodes: jiont");
  const BadRun r = run_bad("node-set", text);
  expect_message(r, locate(text, "jiont"), "displacements[0].nodes",
                 {"unknown node set 'jiont'", "did you mean 'joint'"});
}

TEST_CASE("cli: --set overrides with bad values", "[cli][errors]") {
  const std::string& text = base_workflow();
  SECTION("wrong type: reported as coming from --set, not from a line of the file") {
    const BadRun r = run_bad("set-type", text, "--set materials.bar.k=abc");
    INFO("stderr:\n" << r.err);
    const std::string line = line_starting(r.err, r.file.string() + ":");
    REQUIRE_THAT(line, Contains("materials.bar.k: expected a real number, got 'abc'"));
    CHECK_THAT(line, Contains("(--set)"));
    CHECK(line.rfind(r.file.string() + ":1:1:", 0) != 0);  // line 1 of the file is a comment
    CHECK(count_lines_with(r.err, "materials.bar.k:") == 1);
  }
  SECTION("out of range") {
    const BadRun r = run_bad("set-range", text, "--set pattern.params.h0=-2");
    INFO("stderr:\n" << r.err);
    const std::string line = line_starting(r.err, r.file.string() + ":");
    REQUIRE_THAT(line, Contains("pattern.params.h0: value -2 is out of range"));
    CHECK_THAT(line, Contains("(--set)"));
  }
  SECTION("unknown key") {
    const BadRun r = run_bad("set-key", text, "--set materials.bar.kk=1");
    INFO("stderr:\n" << r.err);
    const std::string line = line_starting(r.err, r.file.string() + ":(--set): materials.bar.kk: ");
    REQUIRE_FALSE(line.empty());
    CHECK_THAT(line, Contains("did you mean 'k'"));
  }
  SECTION("no =") {
    const BadRun r = run_bad("set-noeq", text, "--set materials.bar.k");
    INFO("stderr:\n" << r.err);
    CHECK_THAT(r.err, Contains("(--set)") && Contains("expected key.path=value"));
  }
}

TEST_CASE("cli: malformed YAML in a --set value is bad input naming the --set", "[cli][errors]") {
  const std::string& text = base_workflow();
  SECTION("no space after the colons of a flow mapping") {
    const std::string arg = "supports=[{nodes:[0],fix:[x,y]}]";
    const BadRun r = run_bad("set-yaml", text, "--set " + quote(arg));
    INFO("stderr:\n" << r.err);
    const std::string line = line_starting(r.err, r.file.string() + ":(--set): supports: ");
    REQUIRE_FALSE(line.empty());
    CHECK_THAT(line, Contains("malformed YAML in '--set " + arg + "'"));
    CHECK_THAT(line, Contains("space after each colon"));
    CHECK_THAT(r.err, !Contains("internal error"));
  }
  SECTION("a path through a value") {
    const BadRun r = run_bad("set-scalar", text, "--set name.x=1");
    INFO("stderr:\n" << r.err);
    CHECK_FALSE(line_starting(r.err, r.file.string() + ":(--set): name.x: 'name' is a value").empty());
    CHECK_THAT(r.err, !Contains("internal error"));
  }
  SECTION("a word to index a list") {
    const BadRun r = run_bad("set-list", text, "--set supports.nodes=0");
    INFO("stderr:\n" << r.err);
    CHECK_FALSE(line_starting(r.err, r.file.string() + ":(--set): supports.nodes: 'supports' is a list").empty());
  }
}

TEST_CASE("cli: --unset removes a key, and --set key=~ does the same", "[cli]") {
  const fs::path dir = scratch("unset");
  const fs::path file = dir / "miura.yaml";
  spit(file, slurp(fs::path(ORISTUDIO_SOURCE_DIR) / "workflows" / "miura-unit-staged.yaml"));
  SECTION("an optimization without its optimization is an analysis of the initial design") {
    const CliResult v =
        cli("validate " + quote(file.string()) + " --unset design --unset constraints --unset stages", dir);
    INFO("stderr:\n" << v.err);
    CHECK(v.rc == 0);
    CHECK_THAT(v.out, Contains("analysis only"));
    const CliResult n =
        cli("validate " + quote(file.string()) + " --set 'design=~' --set constraints=null --set 'stages=~'", dir);
    CHECK(n.rc == 0);
    CHECK_THAT(n.out, Contains("analysis only"));
    const fs::path out = dir / "out-analysis";
    const CliResult r =
        cli("run " + quote(file.string()) + " -q -o " + quote(out.string()) +
                " --unset design --unset constraints --unset stages --set output.png=false --set output.vtu=false",
            dir);
    INFO("stderr:\n" << r.err);
    CHECK(r.rc == 0);
    CHECK(fs::exists(out / "profile_initial.csv"));
    CHECK_FALSE(fs::exists(out / "profile_optimal.csv"));
    CHECK_FALSE(fs::exists(out / "stages.csv"));
    const std::string summary = slurp(out / "summary.json");
    CHECK_THAT(summary, Contains("\"status\": \"converged\""));
    CHECK_THAT(summary, !Contains("\"optimizer\""));
  }
  SECTION("edits apply in command-line order") {
    const CliResult a =
        cli("validate " + quote(file.string()) + " --set optimizer.algorithm=LD_BOGUS --unset optimizer", dir);
    INFO("stderr:\n" << a.err);
    CHECK(a.rc == 0);
    const CliResult b =
        cli("validate " + quote(file.string()) + " --unset optimizer --set optimizer.algorithm=LD_BOGUS", dir);
    CHECK(b.rc == 2);
    CHECK_THAT(b.err, Contains("(--set): optimizer.algorithm: unknown NLopt algorithm 'LD_BOGUS'"));
  }
  SECTION("a list element") {
    const CliResult r = cli("validate " + quote(file.string()) + " --unset design.2", dir);
    INFO("stderr:\n" << r.err);
    CHECK(r.rc == 0);
    CHECK_THAT(r.out, Contains("optimization of 2 variable(s)"));
  }
}

TEST_CASE("cli: --unset of a required or a missing key is bad input", "[cli][errors]") {
  const std::string& text = base_workflow();
  SECTION("a required key: the usual message") {
    const BadRun r = run_bad("unset-required", text, "--unset materials");
    INFO("stderr:\n" << r.err);
    CHECK_THAT(r.err, Contains(": materials: missing required key 'materials'"));
  }
  SECTION("a required plugin parameter") {
    const BadRun r = run_bad("unset-param", text, "--unset materials.bar.k");
    INFO("stderr:\n" << r.err);
    CHECK_THAT(r.err, Contains("materials.bar.k") && Contains("missing required"));
  }
  SECTION("a key that is not there") {
    const BadRun r = run_bad("unset-typo", text, "--unset desing");
    INFO("stderr:\n" << r.err);
    CHECK_FALSE(
        line_starting(r.err, r.file.string() + ":(--set): desing: no key 'desing' to remove (did you mean 'design'?)")
            .empty());
  }
  SECTION("an index out of range") {
    const BadRun r = run_bad("unset-index", text, "--unset supports.7");
    CHECK_THAT(r.err, Contains("(--set): supports.7: index 7 is out of range"));
  }
  SECTION("key=value") {
    const fs::path dir = scratch("unset-value");
    const CliResult r = cli("validate " + quote((dir / "x.yaml").string()) + " --unset design=1", dir);
    CHECK(r.rc == 2);
    CHECK_THAT(r.err, Contains("--unset") && Contains("no '='"));
  }
}

TEST_CASE("cli: an energy-barrier skip beyond the path is bad input naming skip and the path length", "[cli][errors]") {
  // Found once the initial path is solved (61 states), before anything is written.
  const std::string text = derive("objective: stored-energy", "objective: {name: energy-barrier, skip: 100}");
  const BadRun r = run_bad("barrier-skip", text);
  expect_message(r, locate(text, "{name: energy-barrier"), "objective", {"skip = 100", "61 states", "at most 59"});
}

TEST_CASE("cli: an analysis whose objective is undefined at its design ends infeasible, saying why", "[cli][barrier]") {
  // h0 = 1: the profile only falls after its peak, so it has no energy barrier.
  const fs::path dir = scratch("barrier-undefined");
  const fs::path file = dir / "undefined.yaml";
  spit(file, without_design(derive("objective: stored-energy", "objective: energy-barrier")));
  const CliResult r =
      cli("run " + quote(file.string()) + " -o out -q --set output.png=false --set output.plots=false", dir);
  INFO("stderr:\n" << r.err);
  CHECK(r.rc == 3);
  const std::string summary = slurp(dir / "out" / "summary.json");
  CHECK_THAT(summary, Contains("\"status\": \"infeasible\""));
  CHECK_THAT(summary, Contains("undefined at this design: no energy barrier"));
  CHECK(fs::exists(dir / "out" / "profile_initial.csv"));  // the analysis itself is kept
}

TEST_CASE("cli: a refused workflow leaves an existing output folder byte for byte untouched", "[cli][errors]") {
  const fs::path dir = scratch("existing-out");
  const fs::path out = dir / "existing";
  fs::create_directories(out / "sub");
  spit(out / "marker.txt", "do not touch\n");
  spit(out / "sub" / "summary.json", "{\"status\": \"old\"}\n");
  const auto t0 = fs::last_write_time(out / "marker.txt");
  for (const std::string& bad : {derive("\nmaterials:", "\nmaterails:"), derive("nodes: joint", "nodes: jiont"),
                                 derive("fix: [x, y]", "fix: [x, y")}) {
    const fs::path file = dir / "bad.yaml";
    spit(file, bad);
    const CliResult r = cli("run " + quote(file.string()) + " -o " + quote(out.string()), dir);
    INFO("stderr:\n" << r.err);
    CHECK(r.rc == 2);
    std::vector<std::string> entries;
    for (const auto& e : fs::recursive_directory_iterator(out)) entries.push_back(fs::relative(e.path(), out).string());
    std::sort(entries.begin(), entries.end());
    CHECK(entries == std::vector<std::string>{"marker.txt", "sub", "sub/summary.json"});
    CHECK(slurp(out / "marker.txt") == "do not touch\n");
    CHECK(slurp(out / "sub" / "summary.json") == "{\"status\": \"old\"}\n");
    CHECK(fs::last_write_time(out / "marker.txt") == t0);
  }
}

TEST_CASE("cli: validate a good workflow", "[cli]") {
  const fs::path dir = scratch("validate-good");
  const fs::path file = dir / "good.yaml";
  spit(file, base_workflow());
  const CliResult r = cli("validate " + quote(file.string()), dir);
  INFO("stdout:\n" << r.out << "\nstderr:\n" << r.err);
  CHECK(r.rc == 0);
  CHECK_THAT(r.out, Contains("valid"));
  CHECK_FALSE(fs::exists(dir / "out"));  // validate writes nothing
  // --set with a good value is accepted.
  const CliResult s =
      cli("validate " + quote(file.string()) + " --set analysis.increments=10 --set materials.bar.k=2", dir);
  INFO("stderr:\n" << s.err);
  CHECK(s.rc == 0);
}

TEST_CASE("cli: --version", "[cli]") {
  const fs::path dir = scratch("version");
  const CliResult r = cli("--version", dir);
  CHECK(r.rc == 0);
  CHECK_THAT(r.out + r.err, Contains(ORISTUDIO_VERSION_STRING));
}

TEST_CASE("cli: plugins lists the built-in plugins with their parameters and docs", "[cli]") {
  const fs::path dir = scratch("plugins");
  const CliResult r = cli("plugins", dir);
  INFO("stdout:\n" << r.out << "\nstderr:\n" << r.err);
  CHECK(r.rc == 0);
  const std::string& o = r.out;
  CHECK_THAT(o, Contains("Plugin search path:"));
  CHECK_THAT(o, Contains(std::string(ORISTUDIO_BINARY_DIR) + "/plugins"));
  CHECK_THAT(o, Contains("\npattern plugins:"));
  CHECK_THAT(o, Contains("\n  one-crease  (") && Contains("/ori-one-crease.so)"));
  CHECK_THAT(o, Contains("- l0 (real, (0, ") && Contains("default 2): length of each bar"));
  CHECK_THAT(o, Contains("- h0 (real, (0, ") && Contains("height of the middle joint"));
  CHECK_THAT(o, Contains("\nbar-law plugins:"));
  CHECK_THAT(o, Contains("\n  linear-bar  (") && Contains("/ori-linear-bar.so)"));
  CHECK_THAT(o, Contains("- k (real, [0, inf), required): axial stiffness"));
  CHECK_THAT(o, Contains("\nspring-law plugins:"));
  CHECK_THAT(o, Contains("\n  linear-spring  (") && Contains("- k (real, [0, inf), required): rotational stiffness"));
  CHECK_THAT(o, Contains("\nobjective plugins:"));
  CHECK_THAT(o, Contains("\n  stored-energy  (") && Contains("- state (integer, default -1): path state"));
  // Each plugin's doc line follows its name line.
  const auto lines = lines_of(o);
  for (const std::string n : {"one-crease", "linear-bar", "linear-spring", "stored-energy"}) {
    bool documented = false;
    for (size_t k = 0; k + 1 < lines.size(); ++k)
      if (lines[k].rfind("  " + n + "  (", 0) == 0)
        documented = lines[k + 1].size() > 8 && lines[k + 1].rfind("    ", 0) == 0 && lines[k + 1][4] != '-';
    CHECK(documented);
  }
}

TEST_CASE("cli: usage errors exit with 2", "[cli][errors]") {
  const fs::path dir = scratch("usage");
  SECTION("run without a file") {
    const CliResult r = cli("run", dir);
    CHECK(r.rc == 2);
    CHECK_THAT(r.err, Contains("FILE"));
  }
  SECTION("no subcommand") { CHECK(cli("", dir).rc == 2); }
  SECTION("a file that does not exist") {
    const CliResult r = cli("run nothere.yaml -o " + quote((dir / "o").string()), dir);
    CHECK(r.rc == 2);
    CHECK_THAT(r.err, Contains("nothere.yaml") && Contains("cannot open"));
    CHECK_FALSE(fs::exists(dir / "o"));
  }
  SECTION("an unknown option") { CHECK(cli("run x.yaml --frobnicate", dir).rc == 2); }
}

TEST_CASE("cli: on a terminal a run shows the optimizer's iteration and the path's increment", "[cli]") {
  if (std::system("command -v script > /dev/null 2>&1") != 0) {
    WARN("util-linux 'script' is not installed: no pseudo-terminal to test the progress line on");
    return;
  }
  const fs::path dir = scratch("progress-tty");
  const fs::path file = dir / "good.yaml";
  spit(file, base_workflow());
  const std::string run = quote(ORISTUDIO_CLI) + " run " + quote(file.string()) + " -o " +
                          quote((dir / "out").string()) + " --set output.png=false --set output.vtu=false";
  // script(1) runs the command on a pseudo-terminal; its output is what a person would see.
  const std::string cmd = "cd " + quote(dir.string()) + " && env -u ORISTUDIO_PLUGIN_PATH script -qec " + quote(run) +
                          " /dev/null > " + quote((dir / "tty.log").string()) + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string tty = slurp(dir / "tty.log");
  INFO("terminal:\n" << tty);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK_THAT(tty, Contains("iteration "));
  CHECK_THAT(tty, Contains("increment "));
  CHECK_THAT(tty, Contains("% of the path"));
  // Without a terminal (a log file) the increment ticker stays out of the log.
  const CliResult plain = cli("run " + quote(file.string()) + " -o " + quote((dir / "out2").string()) +
                                  " --set output.png=false --set output.vtu=false",
                              dir);
  CHECK(plain.rc == 0);
  CHECK_THAT(plain.err, !Contains("% of the path"));
}

TEST_CASE("cli: a diverging stage ends the run with the stage and the reason, keeping earlier stages",
          "[cli][stages]") {
  // The three-crease staged run with spring 1 made of a law that breaks above k = 0.9, and a
  // schedule that moves its k 0.8 -> 1.0 over 4 stages: stages 0..2 (k = 0.8, 0.85, 0.9)
  // finish, stage 3 (k = 0.95) cannot be analysed.
  const fs::path dir = scratch("diverging-stage");
  const std::string plugins = std::string(ORISTUDIO_TEST_PLUGIN_DIR) + "/fragile";
  std::string text = slurp(fs::path(ORISTUDIO_SOURCE_DIR) / "workflows" / "three-crease-staged.yaml");
  const auto sub = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  };
  sub("spring1: {law: linear-spring, k: 0.8}", "spring1: {law: test-fragile-spring, k: 0.8, k_break: 0.9}");
  text = "plugin_paths: [" + plugins + "]\n" + text;
  const fs::path file = dir / "fragile.yaml";
  spit(file, text);
  const fs::path out = dir / "out";
  const CliResult r = cli("run " + quote(file.string()) + " -q -o " + quote(out.string()) +
                              " --set stages.count=4 --set stages.law=linear"
                              " --set 'stages.schedule=[{key: materials.spring1.k, initial: 0.8, final: 1.0}]'"
                              " --set output.png=false --set output.vtu=false",
                          dir);
  INFO("stderr:\n" << r.err);
  CHECK(r.rc == 3);  // kExitSolver
  CHECK_THAT(r.err, Contains("stage 3 of 4 failed"));
  CHECK_THAT(r.err, Contains("spring 0"));             // the element ...
  CHECK_THAT(r.err, Contains("test-fragile-spring"));  // ... and its law
  CHECK_THAT(r.err, Contains("increment 1"));          // ... and the increment
  // The finished stages' outputs are there, complete; nothing of the failed one.
  for (const char* s : {"stage_00", "stage_01", "stage_02"}) {
    CHECK(fs::exists(out / s / "profile_optimal.csv"));
    CHECK(fs::exists(out / s / "profile_unoptimized.csv"));
  }
  CHECK_FALSE(fs::exists(out / "stage_03"));
  const std::string summary = slurp(out / "summary.json");
  CHECK_THAT(summary, Contains("\"failed_stage\": 3"));
  CHECK_THAT(summary, Contains("\"stages_status\": \"infeasible\""));
  // stages.csv lists the three finished stages (header + 3 rows)
  const auto rows = lines_of(slurp(out / "stages.csv"));
  int data = 0;
  for (const auto& l : rows) data += !l.empty() && l[0] != '#' && l.rfind("stage", 0) != 0;
  CHECK(data == 3);
}

TEST_CASE("cli: a stage that ends outside its constraint's tolerance is infeasible, not converged", "[cli][stages]") {
  // The Miura unit started away from developable (z5 = 11.0, residual 0.0799) with one
  // evaluation and an optimality tolerance any gradient meets: the start is the final design,
  // violating its tolerance 0.01 (but inside the 10x that used to pass as feasible).
  const fs::path dir = scratch("infeasible-stage");
  const fs::path file = dir / "miura.yaml";
  spit(file, slurp(fs::path(ORISTUDIO_SOURCE_DIR) / "workflows" / "miura-unit-staged.yaml"));
  const std::string sets =
      " --set design.2.initial=11.0 --set constraints.0.tolerance=0.01 --set optimizer.max_evaluations=1"
      " --set optimizer.optimality_tolerance=1000 --set output.png=false --set output.vtu=false --set "
      "output.plots=false";
  SECTION("staged: the run stops at stage 0") {
    const fs::path out = dir / "staged";
    const CliResult r =
        cli("run " + quote(file.string()) + " -q -o " + quote(out.string()) + sets + " --set stages.count=1", dir);
    INFO("stderr:\n" << r.err);
    CHECK(r.rc == 3);  // kExitSolver
    CHECK_THAT(r.err, Contains("stage 0 of 1 failed (infeasible)") && Contains("developability@4") &&
                          Contains("residual 0.0799") && Contains("tolerance 0.01"));
    CHECK_FALSE(fs::exists(out / "stage_00"));
    const std::string summary = slurp(out / "summary.json");
    CHECK_THAT(summary, Contains("\"stages_status\": \"infeasible\""));
    CHECK_THAT(summary, Contains("\"failed_stage\": 0"));
    CHECK_THAT(summary, Contains("\"failed_stage_optimization\""));
    CHECK_THAT(summary, Contains("\"developability@4\": 0.0799"));
  }
  SECTION("one optimization") {
    const fs::path out = dir / "single";
    const CliResult r =
        cli("run " + quote(file.string()) + " -q -o " + quote(out.string()) + sets + " --unset stages", dir);
    INFO("stderr:\n" << r.err);
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Contains("violates constraint developability@4"));
    const std::string summary = slurp(out / "summary.json");
    CHECK_THAT(summary, Contains("\"status\": \"infeasible\""));
    CHECK_THAT(summary, !Contains("OPTIMALITY_REACHED"));
  }
}

TEST_CASE("cli: a FOLD file path is relative to the workflow, so a workflow runs from any folder", "[cli]") {
  const fs::path dir = scratch("fold-path");
  const std::string wf = std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/fold-square-twist.yaml";
  const CliResult r = cli("validate " + quote(wf), dir);  // run from a scratch folder, not the repository
  INFO("stderr:\n" << r.err);
  CHECK(r.rc == 0);
  // A path relative to the current folder instead is not found, with the path it tried.
  const fs::path copy = dir / "sub" / "twist.yaml";
  fs::create_directories(copy.parent_path());
  spit(copy, slurp(wf));
  const CliResult bad = cli("validate " + quote(copy.string()), dir);
  CHECK(bad.rc == 2);
  CHECK_THAT(bad.err, Contains("sub/../tests/data/fold/square_twist_flat.fold"));
}

TEST_CASE("cli: a pattern of triangular panels needs no bend material; N5B8 on it is a warning", "[cli][families]") {
  // Two triangles folding about their diagonal (tests/data/fold/triangle_sheet.fold).
  const std::string fold =
      (fs::path(ORISTUDIO_SOURCE_DIR) / "tests" / "data" / "fold" / "triangle_sheet.fold").string();
  const std::string text =
      "name: triangles\n"
      "pattern: {name: fold-file, params: {file: " +
      fold +
      "}}\n"
      "materials:\n"
      "  bar:  {law: linear-bar, k: 100.0}\n"
      "  fold: {law: linear-spring, k: 0.1}\n"
      "supports:\n"
      "  - {nodes: [0, 1, 3], fix: [x, y, z]}\n"
      "displacements:\n"
      "  - {nodes: [2], value: {z: 0.3}}\n"
      "analysis: {increments: 5}\n"
      "output: {png: false, plots: false, vtu: false}\n";
  const fs::path dir = scratch("triangles");
  const fs::path file = dir / "triangles.yaml";
  spit(file, text);
  SECTION("bar and fold suffice, and the sheet folds") {
    const CliResult v = cli("validate " + quote(file.string()), dir);
    INFO("stderr:\n" << v.err);
    CHECK(v.rc == 0);
    CHECK_THAT(v.err, !Contains("warning"));
    const CliResult r = cli("run " + quote(file.string()) + " -o out -q", dir);
    INFO("stderr:\n" << r.err);
    CHECK(r.rc == 0);
    CHECK_THAT(slurp(dir / "out" / "summary.json"), Contains("\"E_fold\""));
  }
  SECTION("a bend material is refused, saying why there is no bend family") {
    const std::string bend = derive(text, "  fold: {law", "  bend: {law: linear-spring, k: 1.0}\n  fold: {law");
    const BadRun r = run_bad("triangles-bend", bend);
    expect_message(r, locate(bend, "bend: {law"), "materials.bend", {"no element family 'bend'", "no bending hinges"});
  }
  SECTION("N5B8 validates with a warning that it changes nothing") {
    spit(file, text + "model: {panels: N5B8}\n");
    const CliResult v = cli("validate " + quote(file.string()), dir);
    INFO("stderr:\n" << v.err);
    CHECK(v.rc == 0);
    const std::string w = file.string() + ":" + std::to_string(locate(text + "model: {panels: N5B8}\n", "N5B8").line);
    CHECK_THAT(v.err, Contains("warning: " + w) && Contains("model.panels: N5B8 changes nothing"));
  }
}
