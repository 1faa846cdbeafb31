// Path methods are strategies registered by name (oristudio/path_method.h): a third method
// registered here, in the test binary, runs through solve_path() like the built-in ones.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "path/path_method.h"
#include "path/solver.h"

#include "support/test_arch.h"

using namespace oristudio;

namespace {

// Natural-parameter continuation without a predictor: every state t = k / increments solved by
// solve_equilibrium() from the previous one. Labels nothing; enough on a path without folds.
class PlainContinuation : public PathMethod {
 public:
  PathResult solve(const Model& model, const BoundaryConditions& bc, const PathOptions& options) const override {
    PathResult res;
    res.free_dofs = bc.free_dofs(model.num_dofs());
    Eigen::VectorXd u = Eigen::VectorXd::Zero(model.num_dofs());
    for (int k = 0; k <= options.increments; ++k) {
      const double t = static_cast<double>(k) / options.increments;
      for (const auto& p : bc.prescribed) u[p.dof] = p.value * t;
      const Summary s = solve_equilibrium(model, bc, res.free_dofs, u, options.newton);
      if (!s.ok()) {
        res.summary = s;
        return res;
      }
      PathState st;
      st.step = k;
      st.load_factor = t;
      st.displacement = t * bc.prescribed_norm();
      st.energy = model.energy(u);
      st.newton_iterations = s.iterations;
      st.u = u;
      res.states.push_back(st);
      res.summary.iterations += s.iterations;
    }
    res.summary.termination = Termination::Converged;
    res.summary.message = "plain continuation: " + std::to_string(options.increments) + " increments";
    return res;
  }
};

ORISTUDIO_REGISTER_PATH_METHOD(PlainContinuation, "test-plain-continuation", Displacements,
                               "Each increment by Newton from the previous state, no predictor.");

// The arch of test_arch.h, node 2 pushed down a little (no fold).
BoundaryConditions arch_bc() {
  BoundaryConditions bc = test::arch_bc();
  bc.prescribed = {{5, -0.2}};
  return bc;
}

Model make_arch() { return test::make_arch(test::arch_X0()); }

}  // namespace

TEST_CASE("path methods: the registry lists built-in and registered methods", "[path-method]") {
  const std::vector<std::string> names = path_method_names();
  CHECK(std::is_sorted(names.begin(), names.end()));
  for (const char* n : {"displacement", "load", "test-plain-continuation"})
    CHECK(std::find(names.begin(), names.end(), n) != names.end());
  REQUIRE(find_path_method("load") != nullptr);
  CHECK(find_path_method("load")->drive == PathDrive::Loads);
  CHECK(find_path_method("displacement")->drive == PathDrive::Displacements);
  CHECK(find_path_method("test-plain-continuation")->drive == PathDrive::Displacements);
  CHECK(find_path_method("arc-length") == nullptr);
  CHECK(PathOptions().control == PathControl::Displacement);
  CHECK(PathControl::Load.name == "load");
  // A name is registered once.
  CHECK_THROWS_AS(
      register_path_method({"load", PathDrive::Loads, "again", std::make_shared<const PlainContinuation>()}),
      std::invalid_argument);
  CHECK_THROWS_AS(register_path_method({"no-method", PathDrive::Loads, "", nullptr}), std::invalid_argument);
}

TEST_CASE("path methods: a method registered in the test binary runs through solve_path", "[path-method]") {
  const Model m = make_arch();
  const BoundaryConditions bc = arch_bc();
  PathOptions o;
  o.increments = 8;
  const PathResult reference = solve_path(m, bc, o);
  REQUIRE(reference.summary.ok());
  CHECK(reference.summary.message.find("path completed") == 0);
  o.control = PathControl{"test-plain-continuation"};
  const PathResult plain = solve_path(m, bc, o);
  INFO(plain.summary.message);
  REQUIRE(plain.summary.ok());
  CHECK(plain.summary.message == "plain continuation: 8 increments");
  // The same equilibria as displacement control's (no fold on this path: no cut, no switch).
  REQUIRE(reference.events.empty());
  REQUIRE(plain.states.size() == reference.states.size());
  for (size_t k = 0; k < plain.states.size(); ++k) {
    CHECK(plain.states[k].load_factor == Approx(reference.states[k].load_factor).margin(1e-15));
    CHECK((plain.states[k].u - reference.states[k].u).norm() < 1e-8);
    CHECK(plain.states[k].energy.total() == Approx(reference.states[k].energy.total()).epsilon(1e-8));
  }
}

TEST_CASE("path methods: an unknown control fails with the registered names", "[path-method]") {
  PathOptions o;
  o.control = PathControl{"arc-lenght"};
  const PathResult r = solve_path(make_arch(), arch_bc(), o);
  CHECK(r.summary.termination == Termination::Failed);
  CHECK(r.summary.message.find("'arc-lenght'") != std::string::npos);
  CHECK(r.summary.message.find("displacement, load, test-plain-continuation") != std::string::npos);
  CHECK(r.states.empty());
}
