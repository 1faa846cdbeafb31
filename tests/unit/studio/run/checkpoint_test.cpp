// The resume checkpoint (studio/run/checkpoint.h): every number of a stage's optimization reads back
// bitwise, whatever it is; a file that is not a checkpoint is refused with the reason; the
// fingerprint tells computations apart.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "run/checkpoint.h"
#include "support/cli_util.h"

using namespace oristudio;
using namespace oristudio::studio;
using Catch::Matchers::Contains;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) return false;
  for (int k = 0; k < a.size(); ++k)
    if (!same_bits(a[k], b[k])) return false;
  return true;
}

Eigen::VectorXd awkward() {
  Eigen::VectorXd v(6);
  v << 0.1, -0.0, std::numeric_limits<double>::denorm_min(), std::nextafter(1.0, 2.0), -1e308, 1.0 / 3.0;
  return v;
}

}  // namespace

TEST_CASE("checkpoint: a stage's optimization reads back bitwise", "[resume]") {
  OptimizationSummary o;
  o.termination = Termination::StepLimit;
  o.message = "stopped on \"max_evaluations\"";
  o.nlopt_result = "MAXEVAL_REACHED";
  o.initial_design = awkward();
  o.design = awkward().reverse();
  o.initial_objective = std::nextafter(0.7396, 1.0);
  o.objective = -std::numeric_limits<double>::min();
  o.iterations = 7;
  o.evaluations = 9;
  o.rejected = 2;
  o.constraint_residuals = Eigen::VectorXd::Constant(1, 1e-300);
  o.seconds = 12.5;
  o.numerical_geometry_jacobian = true;
  IterationRecord it;
  it.iteration = 3;
  it.evaluation = 4;
  it.objective = 1.0 / 7.0;
  it.design = awkward();
  it.first_order_optimality = std::numeric_limits<double>::quiet_NaN();  // derivative-free optimizers
  it.step = std::numeric_limits<double>::infinity();
  it.max_constraint_violation = 5e-324;
  o.history = {it, it};
  Checkpoint c{"0123456789abcdef", {o, OptimizationSummary{}}};

  std::string why;
  const auto back = parse_checkpoint(checkpoint_text(c), &why);
  REQUIRE(back);
  CHECK(back->fingerprint == c.fingerprint);
  REQUIRE(back->stages.size() == 2);
  const OptimizationSummary& b = back->stages[0];
  CHECK(b.termination == o.termination);
  CHECK(b.message == o.message);
  CHECK(b.nlopt_result == o.nlopt_result);
  CHECK(same_bits(b.initial_design, o.initial_design));
  CHECK(same_bits(b.design, o.design));
  CHECK(same_bits(b.initial_objective, o.initial_objective));
  CHECK(same_bits(b.objective, o.objective));
  CHECK(b.iterations == 7);
  CHECK(b.evaluations == 9);
  CHECK(b.rejected == 2);
  CHECK(same_bits(b.constraint_residuals, o.constraint_residuals));
  CHECK(same_bits(b.seconds, o.seconds));
  CHECK(b.numerical_geometry_jacobian);
  REQUIRE(b.history.size() == 2);
  const IterationRecord& h = b.history[1];
  CHECK(h.iteration == 3);
  CHECK(h.evaluation == 4);
  CHECK(same_bits(h.objective, it.objective));
  CHECK(same_bits(h.design, it.design));
  CHECK(std::isnan(h.first_order_optimality));
  CHECK(same_bits(h.step, it.step));
  CHECK(same_bits(h.max_constraint_violation, it.max_constraint_violation));
  CHECK(back->stages[1].termination == Termination::Failed);
  CHECK(back->stages[1].design.size() == 0);
}

TEST_CASE("checkpoint: what is not a checkpoint is refused, with the reason", "[resume]") {
  Checkpoint c{"ff", {OptimizationSummary{}}};
  const std::string good = checkpoint_text(c);
  std::string why;
  CHECK_FALSE(parse_checkpoint("", &why));
  CHECK_FALSE(why.empty());
  CHECK_FALSE(parse_checkpoint("{\"stages\": []}", &why));
  std::string other = good;
  other.replace(other.find("\"oristudio_checkpoint\": 1"), 25, "\"oristudio_checkpoint\": 2");
  CHECK_FALSE(parse_checkpoint(other, &why));
  CHECK_THAT(why, Contains("version"));
  std::string garbled = good;
  garbled.replace(garbled.find("\"0x0p+0\""), 8, "\"0x1p+0z\"");
  CHECK_FALSE(parse_checkpoint(garbled, &why));
  CHECK_THAT(why, Contains("0x1p+0z"));
  std::string bad_term = good;
  bad_term.replace(bad_term.find("\"failed\""), 8, "\"done\"");
  CHECK_FALSE(parse_checkpoint(bad_term, &why));
  CHECK_THAT(why, Contains("done"));
  CHECK(parse_checkpoint(good, &why));
}

TEST_CASE("checkpoint: the fingerprint is the bytes of the inputs and the edits in order", "[resume]") {
  const auto dir = clitest::scratch("fingerprint");
  const std::string a = (dir / "a.yaml").string(), b = (dir / "b.yaml").string(), c = (dir / "c.fold").string();
  clitest::spit(a, "name: x\n");
  clitest::spit(b, "name: x\n");
  clitest::spit(c, "{}");
  CHECK(run_fingerprint({a}, {}) == run_fingerprint({b}, {}));  // bytes, not names
  CHECK(run_fingerprint({a, c}, {}) != run_fingerprint({a}, {}));
  CHECK(run_fingerprint({a}, {"k=1", "j=2"}) != run_fingerprint({a}, {"j=2", "k=1"}));
  CHECK(run_fingerprint({a}, {"k=1"}) != run_fingerprint({a}, {}));
  CHECK(run_fingerprint({a}, {"k=1"}) != run_fingerprint({a}, {"k=", "1"}));
  const std::string before = run_fingerprint({a, c}, {});
  clitest::spit(c, "{ }");
  CHECK(run_fingerprint({a, c}, {}) != before);
}

TEST_CASE("checkpoint: a run's inputs are the program, the workflow, its plugins and the files they read", "[resume]") {
  PluginLoader loader;
  const std::string file = std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/fold-square-twist.yaml";
  const Workflow w = load_workflow(file, {}, loader);
  const std::vector<std::string> in = run_inputs(w, loader);
  REQUIRE(in.size() >= 5);
  CHECK(in[0] == "/proc/self/exe");
  CHECK(in[1] == file);
  auto has = [&](const std::string& tail) {
    for (const auto& f : in)
      if (f.size() >= tail.size() && f.compare(f.size() - tail.size(), tail.size(), tail) == 0) return true;
    return false;
  };
  CHECK(has("ori-fold-file.so"));
  CHECK(has("tests/data/fold/square_twist_flat.fold"));  // the pattern's `file`
  CHECK(has("ori-ogden-bar.so"));
  CHECK(has("ori-enhanced-linear-spring.so"));
}
