// `oristudio check-gradient` (studio/run/check_gradient.h): the adjoint gradient of a workflow's
// objective against central differences. Exit 0 when every component agrees, 3 when one differs,
// 2 without a design; each row names the variable.
#include <catch2/catch.hpp>

#include "support/cli_defects.h"

using namespace cli_test;
using Catch::Matchers::Contains;
using clitest::workflow;

TEST_CASE("cli: check-gradient agrees on the paper's designs", "[cli][check-gradient]") {
  const fs::path dir = scratch("check-gradient-ok");
  for (const char* wf : {"one-crease.yaml", "three-crease-staged.yaml", "miura-unit-staged.yaml"}) {
    const CliResult r = cli("check-gradient " + quote(workflow(wf).string()), dir);
    INFO(wf << "\nstdout:\n" << r.out << "\nstderr:\n" << r.err);
    CHECK(r.rc == 0);
    CHECK_THAT(r.out, Contains("the adjoint gradient agrees with central differences"));
    CHECK_THAT(r.out, !Contains("DIFFERS"));
  }
  const CliResult r = cli("check-gradient " + quote(workflow("miura-unit-staged.yaml").string()), dir);
  for (const char* v : {"node4.x", "node4.y", "node4.z"}) CHECK_THAT(r.out, Contains(v));
}

TEST_CASE("cli: check-gradient refuses a wrong objective gradient, naming the variable", "[cli][check-gradient]") {
  const fs::path dir = scratch("check-gradient-wrong");
  const std::string plugins = std::string(ORISTUDIO_TEST_PLUGIN_DIR) + "/wrong-gradient";
  std::string text = "plugin_paths: [" + plugins + "]\n" + base_workflow();
  text = derive(text, "objective: stored-energy", "objective: {name: test-wrong-gradient, factor: 1.1}");
  const fs::path file = dir / "wrong.yaml";
  spit(file, text);
  const CliResult r = cli("check-gradient " + quote(file.string()), dir);
  INFO("stdout:\n" << r.out << "\nstderr:\n" << r.err);
  CHECK(r.rc == 3);
  CHECK_THAT(r.out, Contains("h0"));
  CHECK_THAT(r.out, Contains("DIFFERS"));
  CHECK_THAT(r.out, Contains("1 of 1 components of the adjoint gradient differ"));
  // factor 1 is the exact gradient: the same objective then passes.
  spit(file, derive(text, "factor: 1.1", "factor: 1"));
  CHECK(cli("check-gradient " + quote(file.string()), dir).rc == 0);
}

TEST_CASE("cli: check-gradient without a design is bad input", "[cli][check-gradient]") {
  const fs::path dir = scratch("check-gradient-nodesign");
  const CliResult r = cli("check-gradient " + quote(workflow("one-crease.yaml").string()) + " --unset design", dir);
  CHECK(r.rc == 2);
  CHECK_THAT(r.err, Contains("has no design variables"));
}
