// The loader's handling of bad input, each example a regression test through the CLI: integers
// read as 64-bit and checked against what they index, bad input that is never an internal
// error, contradictions, quoted numbers and booleans, messages that name the real cause, an
// empty objective list. Every case is exit 2 with a `file:...: key.path: message`
// line, and nothing written.
#include "support/cli_defects.h"

using namespace cli_test;

namespace {

const std::string kWorkflows = std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/";

// `oristudio validate WORKFLOW ARGS` (or `run ... -o OUT`) in a scratch folder: exit 2, a line
// `WORKFLOW:(--set): KEY: ...` (or located in the file) containing every part, nothing written.
void refused(const std::string& name, const std::string& workflow, const std::string& args, const std::string& key,
             const std::vector<std::string>& parts, bool run = false) {
  const fs::path dir = scratch(name);
  const std::string file = kWorkflows + workflow;
  const fs::path out = dir / "out";
  const CliResult r = cli(
      std::string(run ? "run " : "validate ") + quote(file) + (run ? " -o " + quote(out.string()) : "") + " " + args,
      dir);
  INFO("stderr:\n" << r.err);
  CHECK(r.rc == 2);
  CHECK_THAT(r.err, !Contains("internal error"));
  std::string line;
  for (const auto& l : lines_of(r.err))
    if (l.rfind(file + ":", 0) == 0 && l.find(": " + key + ": ") != std::string::npos) line = l;
  REQUIRE_FALSE(line.empty());
  for (const auto& p : parts) CHECK_THAT(line, Contains(p));
  CHECK_FALSE(fs::exists(out));
}

}  // namespace

TEST_CASE("loader: integers are 64-bit and checked against what they index", "[cli][loader]") {
  SECTION("a design node beyond int (a segfault before)") {
    refused("design-node", "miura-unit-staged.yaml", "--set design.0.node=2147483648", "design[0].node",
            {"(--set)", "node 2147483648 does not exist", "9 nodes, 0..8"});
  }
  SECTION("png.every beyond int (SIGFPE before, with a partial folder)") {
    refused("png-every", "one-crease.yaml", "--set output.png.every=4294967296", "output.png.every",
            {"value 4294967296 is out of range [0, 2147483647]"}, true);
  }
  SECTION("a node id of 2^32 + 1 (node 1 before)") {
    refused("disp-node", "one-crease.yaml", "--set 'displacements.0.nodes=[4294967297]'", "displacements[0].nodes[0]",
            {"node 4294967297 does not exist", "3 nodes"});
  }
  SECTION("a support id") {
    refused("support-node", "one-crease.yaml", "--set 'supports.0.nodes=[0, 4294967296]'", "supports[0].nodes[1]",
            {"node 4294967296 does not exist"});
  }
  SECTION("a constraint vertex") {
    refused("vertex", "miura-unit-staged.yaml", "--set constraints.0.vertex=4294967300", "constraints[0].vertex",
            {"vertex 4294967300 does not exist"});
  }
  SECTION("a reach chain") {
    refused("chain", "miura-unit-staged.yaml", "--set 'constraints=[{kind: reach, chain: [0, 4294967297]}]'",
            "constraints[0].chain[1]", {"node 4294967297 does not exist"});
  }
  SECTION("max_evaluations") {
    refused("max-eval", "one-crease.yaml", "--set optimizer.max_evaluations=4294967297", "optimizer.max_evaluations",
            {"value 4294967297 is out of range [1, 2147483647]"});
  }
  SECTION("move_limit.iterations") {
    refused("move-limit", "one-crease.yaml", "--set optimizer.move_limit.iterations=4294967297",
            "optimizer.move_limit.iterations", {"out of range [0, 2147483647]"});
  }
  SECTION("beyond 64 bits") {
    refused("int64", "one-crease.yaml", "--set analysis.increments=99999999999999999999", "analysis.increments",
            {"does not fit a 64-bit integer"});
  }
}

TEST_CASE("loader: an objective's state of 2^32 + 1 is not state 1", "[cli][loader]") {
  const fs::path dir = scratch("objective-state");
  const CliResult r = cli("run " + quote(kWorkflows + "one-crease.yaml") + " -q -o " + quote((dir / "out").string()) +
                              " --unset design --set 'objective={name: stored-energy, state: 4294967297}'"
                              " --set output.png=false --set output.vtu=false --set output.plots=false",
                          dir);
  INFO("stderr:\n" << r.err);
  // A parameter that cannot fit the path is bad input found once the path is known: exit 2.
  CHECK(r.rc == 2);
  CHECK_THAT(r.err, Contains("state 4294967297 does not exist on a path of 61 states"));
  CHECK_FALSE(fs::exists(dir / "out" / "summary.json"));
}

TEST_CASE("loader: bad input is exit 2 with its location, never an internal error", "[cli][loader]") {
  SECTION("a list in a list of components") {
    refused("fix-nested", "one-crease.yaml", "--set 'supports.0.fix=[[x]]'", "supports[0].fix[0]",
            {"expected one of: x, y, z, got a list"});
  }
  SECTION("a complex mapping key") {
    const fs::path dir = scratch("complex-key");
    const fs::path file = dir / "complex.yaml";
    const std::string text = base_workflow() + "? [a, b]\n: 1\n";
    spit(file, text);
    const CliResult r = cli("validate " + quote(file.string()), dir);
    INFO("stderr:\n" << r.err);
    CHECK(r.rc == 2);
    CHECK_FALSE(line_starting(r.err, prefix(file, locate(text, "? [a, b]", 2), "<top>") + "a key must be a plain name")
                    .empty());
  }
  SECTION("a list as a design name") {
    refused("design-name", "miura-unit-staged.yaml", "--set 'design.0.name=[a]'", "design[0].name",
            {"expected a string, got a list"});
  }
  SECTION("a folder as the workflow") {
    const fs::path dir = scratch("folder");
    const CliResult r = cli("validate " + quote(dir.string()), dir);
    INFO("stderr:\n" << r.err);
    CHECK(r.rc == 2);
    CHECK_THAT(r.err, Contains(dir.string() + ": is a folder, not a workflow file"));
  }
}

TEST_CASE("loader: contradictions are refused naming both places", "[cli][loader]") {
  SECTION("one dof prescribed twice with different values") {
    const fs::path dir = scratch("two-values");
    const fs::path file = dir / "two.yaml";
    const std::string text =
        derive("    value: {y: -1.5}\n", "    value: {y: -1.5}\n  - {nodes: [1], value: {y: -1.0}}\n");
    spit(file, text);
    const CliResult r = cli("validate " + quote(file.string()), dir);
    INFO("stderr:\n" << r.err);
    CHECK(r.rc == 2);
    const std::string line = line_starting(r.err, prefix(file, locate(text, "[1], value"), "displacements[1].nodes"));
    REQUIRE_FALSE(line.empty());
    CHECK_THAT(
        line,
        Contains("node 1 y is prescribed -1 here and -1.5 at " +
                 prefix(file, locate(text, "joint   "), "displacements[0].nodes").substr(0, file.string().size())));
    CHECK_THAT(line, Contains("displacements[0].nodes"));
  }
  SECTION("the same value twice is one prescription") {
    const fs::path dir = scratch("same-value");
    const fs::path file = dir / "same.yaml";
    spit(file, derive("    value: {y: -1.5}\n", "    value: {y: -1.5}\n  - {nodes: [1], value: {y: -1.5}}\n"));
    CHECK(cli("validate " + quote(file.string()), dir).rc == 0);
  }
  SECTION("a design variable listed twice") {
    refused("design-twice", "one-crease.yaml",
            "--set 'design=[{param: h0, lower: 0.1, upper: 1.9}, {param: h0, lower: 0.2, upper: 1.8}]'", "design[1]",
            {"parameter h0 is already a design variable at", "design[0]"});
  }
  SECTION("a coordinate in two variables") {
    refused("coordinate-twice", "miura-unit-staged.yaml",
            "--set 'design.1={coordinates: [{node: 4, component: x, factor: -1}], lower: -26.4, upper: -21.4}'",
            "design[1]", {"node 4 x is already a design variable at", "design[0]"});
  }
}

TEST_CASE("loader: quoted numbers and booleans are strings, refused where numbers are expected", "[cli][loader]") {
  refused("quoted-int", "one-crease.yaml", "--set 'analysis.increments=\"20\"'", "analysis.increments",
          {"expected an integer, got the quoted string \"20\"", "write 20 without"});
  refused("quoted-bool", "one-crease.yaml", "--set 'output.png=\"false\"'", "output.png",
          {"expected true or false, got the quoted string \"false\""});
  refused("quoted-param", "one-crease.yaml", "--set 'materials.bar.k=\"1.0\"'", "materials.bar.k",
          {"expected a real number, got the quoted string \"1.0\""});
  // A string is a string, quoted or not.
  const fs::path dir = scratch("quoted-string");
  CHECK(
      cli("validate " + quote(kWorkflows + "one-crease.yaml") + " --set 'optimizer.algorithm=\"LD_SLSQP\"'", dir).rc ==
      0);
}

TEST_CASE("loader: messages name the real cause", "[cli][loader]") {
  SECTION("infinity") {
    refused("inf", "one-crease.yaml", "--set analysis.newton.residual_tolerance=.inf",
            "analysis.newton.residual_tolerance", {"value .inf is infinite: only finite numbers are accepted"});
    refused("nan", "one-crease.yaml", "--set materials.bar.k=.nan", "materials.bar.k", {"value .nan is not a number"});
    refused("overflow", "one-crease.yaml", "--set materials.bar.k=1e999", "materials.bar.k",
            {"value 1e999 is beyond the largest double"});
  }
  SECTION("nesting too deep") {
    const fs::path dir = scratch("deep");
    const fs::path file = dir / "deep.yaml";
    spit(file, "a: " + std::string(3000, '[') + std::string(3000, ']') + "\n");
    const CliResult r = cli("validate " + quote(file.string()), dir);
    INFO("stderr:\n" << r.err);
    CHECK(r.rc == 2);
    CHECK_THAT(r.err, Contains("<yaml>: nested too deep") && Contains("2000 levels"));
    CHECK_THAT(r.err, !Contains("bad file"));
  }
  SECTION("a file as a plugin folder") {
    refused("plugin-file", "one-crease.yaml", "--set 'plugin_paths=[" + kWorkflows + "one-crease.yaml]'",
            "plugin_paths[0]", {"is a file, not a folder of plugins"});
  }
  SECTION("a tolerance below machine precision is refused when the workflow is read, saying why") {
    refused("tiny-tolerance", "one-crease.yaml", "--set analysis.newton.residual_tolerance=1e-20",
            "analysis.newton.residual_tolerance",
            {"value 1e-20 is out of range [1e-15, 0.001]", "machine epsilon 2.2e-16", "cannot be reached"});
  }
}

TEST_CASE("loader: an empty objective list with a design is an error, not a converged optimization", "[cli][loader]") {
  refused("empty-objective", "one-crease.yaml", "--set 'objective=[]'", "objective",
          {"an empty list names no objective"});
}
