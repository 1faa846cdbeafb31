// Every core option is declared once, and that one declaration is what the
// loader, IsValid(), the key reference (docs/workflow-keys.md) and summary.json's settings use.
#include <catch2/catch.hpp>

#include <climits>
#include <cmath>
#include <fstream>
#include <sstream>

#include "workflow/workflow.h"
#include "workflow/workflow_options.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

const std::string kOneCrease = std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/one-crease.yaml";

std::string with_digits(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// A value just outside the declared range or choices: (YAML text, the value), several per
// option (below the lower and above the upper bound). Integers beyond int have no value (the
// field cannot hold them: only the loader sees them).
struct Outside {
  std::string yaml;
  std::optional<ParamValue> value;
};
std::vector<Outside> outside(const OptionInfo& o) {
  const ParamSpec& s = o.spec;
  std::vector<Outside> v;
  if (!s.choices.empty())
    return {{"no-such-" + s.name.substr(s.name.rfind('.') + 1), ParamValue(std::string("no-such"))}};
  if (s.type == ParamType::Integer) {
    for (double b : {s.lower - 1, s.upper + 1}) {
      const bool fits = b >= INT_MIN && b <= INT_MAX;
      v.push_back({std::to_string(static_cast<long>(b)),
                   fits ? std::optional<ParamValue>(static_cast<long>(b)) : std::nullopt});
    }
    return v;
  }
  if (s.type != ParamType::Real && s.type != ParamType::RealList) return v;
  if (std::isfinite(s.lower))
    v.push_back({"", ParamValue(s.lower_open ? s.lower : std::nextafter(s.lower, -INFINITY))});
  if (std::isfinite(s.upper))
    v.push_back({"", ParamValue(s.upper_open ? s.upper : std::nextafter(s.upper, INFINITY))});
  else if (!o.infinity_ok)
    v.push_back({"", ParamValue(INFINITY)});
  for (auto& x : v) {
    x.yaml = with_digits(std::get<double>(*x.value));
    if (s.type == ParamType::RealList) {
      x.yaml = "[" + x.yaml + "]";
      x.value = ParamValue(std::vector<double>{std::get<double>(*x.value)});
    }
  }
  return v;
}

// IsValid() of the struct that owns the workflow key, on w.
bool owner_is_valid(const Workflow& w, const std::string& key, std::string* err) {
  auto under = [&](const char* p) { return key.rfind(p, 0) == 0; };
  if (under("analysis.load.monitor.") || key == "fidelity" || key == "analysis.merlin2_steps")
    return workflow_options().check(w, err);
  if (under("analysis.")) return w.path.IsValid(err);
  if (under("model.") && CalibrationPreset::Declared().find(key.substr(6))) return w.calibration.IsValid(err);
  if (under("model.")) return w.scene.model_options.IsValid(err);
  if (under("optimizer.")) return w.optimizer.IsValid(err);
  if (under("stages.")) return w.stages.IsValid(err);
  if (under("bifurcation.")) return w.bifurcation_options.IsValid(err);
  if (under("output.")) return w.output.IsValid(err);
  if (under("imperfection.")) return w.imperfection.IsValid(err);
  if (under("ensemble.")) return w.ensemble.IsValid(err);
  FAIL("no owner for " << key);
  return false;
}

// Turns on every switch above `key` (its options are checked only then), giving the switch's
// required options (whose defaults stand for "not given") a value inside their range.
void switch_on(Workflow& w, const std::string& key) {
  for (auto dot = key.find('.'); dot != std::string::npos; dot = key.find('.', dot + 1)) {
    const std::string sw = key.substr(0, dot);
    const auto* o = workflow_options().find(sw);
    if (!o || o->spec.type != ParamType::Boolean) continue;
    o->set(w, ParamValue(true));
    for (const auto& r : workflow_options().options())
      if (r.required && r.key().rfind(sw + ".", 0) == 0 && r.spec.type == ParamType::Real &&
          !r.admits(r.get(w), nullptr))
        r.set(w, ParamValue(r.spec.lower + 1));
  }
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("options: the defaults of every declaration are admitted by it", "[options]") {
  Workflow w;
  std::string err;
  CHECK(workflow_options().check(w, &err));
  INFO(err);
  CHECK(PathOptions().IsValid(&err));
  CHECK(LoadPathOptions().IsValid(&err));
  CHECK(NewtonOptions().IsValid(&err));
  CHECK(OptimizerOptions().IsValid(&err));
  CHECK(BifurcationOptions().IsValid(&err));
  CHECK(StageSchedule().IsValid(&err));
  CHECK(ModelOptions().IsValid(&err));
  CHECK(CalibrationPreset().IsValid(&err));
  CHECK(OutputOptions().IsValid(&err));
  // The defaults are the structs' own member values, not restated.
  CHECK(std::get<long>(*PathOptions::Declared().find("increments")->spec.default_value) == PathOptions().increments);
  CHECK(std::get<double>(*PathOptions::Declared().find("load.residual_tolerance")->spec.default_value) ==
        LoadControlOptions().residual_tolerance);
}

TEST_CASE(
    "options: a value just outside any declared range is refused by the loader and by IsValid, "
    "with the same range text",
    "[options]") {
  int tested = 0;
  for (const auto& o : workflow_options().options()) {
    for (const auto& x : outside(o)) {
      const std::string range = o.range_string();
      INFO(o.key() << " = " << x.yaml << " (declared range " << range << ")");
      REQUIRE_FALSE(range.empty());
      // The loader, through --set on the one-crease workflow.
      PluginLoader loader;
      std::vector<std::string> messages;
      try {
        load_workflow(kOneCrease, {o.key() + "=" + x.yaml}, loader);
      } catch (const WorkflowError& e) {
        messages = e.messages();
      }
      std::string line;
      for (const auto& m : messages)
        if (m.find(":(--set): " + o.key() + ": ") != std::string::npos) line = m;
      INFO("loader: " << (messages.empty() ? "accepted" : messages.front()));
      REQUIRE_FALSE(line.empty());
      CHECK_THAT(line, Catch::Contains(range));
      // IsValid of the struct that holds it.
      if (x.value) {
        Workflow w;
        switch_on(w, o.key());
        o.set(w, *x.value);
        if (o.get(w) != *x.value) continue;  // an enum holds none but its named values
        std::string err;
        CHECK_FALSE(owner_is_valid(w, o.key(), &err));
        INFO("IsValid: " << err);
        CHECK_THAT(err, Catch::Contains(range));
        CHECK_THAT(err, Catch::Contains(o.key().substr(o.key().find('.') + 1)));
      }
      ++tested;
    }
  }
  CHECK(tested > 100);
}

TEST_CASE("options: IsValid and the loader agree where they used to differ (max_cuts)", "[options]") {
  PathOptions p;
  p.max_cuts = 61;
  std::string err;
  CHECK_FALSE(p.IsValid(&err));
  CHECK(err == "max_cuts: value 61 is out of range [0, 60]");
  PluginLoader loader;
  try {
    load_workflow(kOneCrease, {"analysis.max_cuts=61"}, loader);
    FAIL("accepted");
  } catch (const WorkflowError& e) {
    CHECK_THAT(e.messages().front(), Catch::EndsWith(":(--set): analysis.max_cuts: value 61 is out of range [0, 60]"));
  }
}

TEST_CASE("options: docs/workflow-keys.md is the generated reference", "[options][docs]") {
  const std::string committed = slurp(std::string(ORISTUDIO_SOURCE_DIR) + "/docs/workflow-keys.md");
  INFO(
      "docs/workflow-keys.md is stale: regenerate it with\n  build/studio/oristudio options --markdown > "
      "docs/workflow-keys.md");
  CHECK(committed == options_reference(true));
  // Every declared and every structured key is in it.
  for (const auto& o : workflow_options().options()) CHECK_THAT(committed, Catch::Contains("| `" + o.key() + "` |"));
  for (const auto& s : structured_keys()) CHECK_THAT(committed, Catch::Contains("| `" + s.key + "` |"));
  for (const char* k :
       {"analysis.load.correction_tolerance", "analysis.load.residual_tolerance", "analysis.load.max_iterations"})
    CHECK_THAT(committed, Catch::Contains(std::string("| `") + k + "` |"));
}

TEST_CASE("options: summary settings list every option in force, by path control", "[options][summary]") {
  PluginLoader loader;
  SECTION("displacement control, a planar pattern, an optimization") {
    const Workflow w = load_workflow(kOneCrease, {}, loader);
    const auto s = workflow_settings(w, "");
    CHECK(s.at("analysis.control") == "displacement");
    CHECK(s.at("analysis.increments") == 60);
    CHECK(s.at("analysis.newton.residual_tolerance") == 1e-12);
    CHECK(s.at("optimizer.algorithm") == "LD_MMA");
    CHECK(s.at("output.png.every") == 5);
    CHECK(s.at("fidelity") == "none");
    CHECK_FALSE(s.contains("analysis.load.increments"));
    CHECK_FALSE(s.contains("model.panels"));       // no panels
    CHECK_FALSE(s.contains("bifurcation.steps"));  // no bifurcation block
    CHECK_FALSE(s.contains("optimizer.move_limit.iterations"));
    // Exactly the options in force, each once.
    size_t in_force = 0;
    for (const auto& o : workflow_options().options()) in_force += workflow_options().in_force(w, o);
    CHECK(s.size() == in_force);
  }
  SECTION("load control") {
    const Workflow w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/merlin-miura5x5.yaml", {}, loader);
    const auto s = workflow_settings(w, "elsewhere");
    CHECK(s.at("analysis.control") == "load");
    CHECK(s.at("analysis.load.increments") == 160);
    CHECK(s.at("analysis.load.initial_load_factor") == 0.06);
    CHECK(s.at("analysis.load.residual_tolerance") == 1e-8);
    CHECK(s.at("analysis.load.monitor.node") == 60);
    CHECK(s.at("analysis.load.monitor.component") == "z");
    CHECK(s.at("model.panels") == "N4B5");
    CHECK(s.at("output.dir") == "elsewhere");
    CHECK(s.at("analysis.stability") == false);
    CHECK_FALSE(s.contains("analysis.eigenvalues"));  // stability is off
    CHECK_FALSE(s.contains("analysis.increments"));
    CHECK_FALSE(s.contains("analysis.newton.residual_tolerance"));
    CHECK_FALSE(s.contains("optimizer.algorithm"));  // no design
  }
}

TEST_CASE("options: a fidelity preset is applied first and explicit keys override it", "[options]") {
  PluginLoader loader;
  const Workflow a = load_workflow(kOneCrease, {"fidelity=exact", "analysis.increments=7"}, loader);
  CHECK(a.path.increments == 7);
  CHECK(a.path.newton.correction_tolerance == 1e-12);
  CHECK(a.scene.model_options.panels == PanelScheme::N5B8);
  const Workflow b = load_workflow(kOneCrease, {"fidelity=draft"}, loader);
  CHECK(b.path.increments == 60);                     // the workflow's own key
  CHECK(b.path.newton.residual_tolerance == 1e-12);   // ditto
  CHECK(b.path.newton.correction_tolerance == 1e-6);  // the preset's
}

TEST_CASE("options: a switch takes true/false or the mapping of its settings", "[options]") {
  PluginLoader loader;
  CHECK_FALSE(load_workflow(kOneCrease, {"output.png=false"}, loader).output.png);
  const Workflow w = load_workflow(kOneCrease, {"optimizer.move_limit={iterations: 5}"}, loader);
  CHECK(w.optimizer.move_limit);
  CHECK(w.optimizer.move_limit_iterations == 5);
  try {
    load_workflow(kOneCrease, {"model.bar_areas=true"}, loader);
    FAIL("accepted");
  } catch (const WorkflowError& e) {
    CHECK_THAT(e.messages().front(), Catch::Contains("model.bar_areas.thickness: missing required key 'thickness'"));
  }
}

TEST_CASE("options: a key that moved says where to", "[options]") {
  PluginLoader loader;
  try {
    load_workflow(kOneCrease, {"analysis.newton.threads=2"}, loader);
    FAIL("accepted");
  } catch (const WorkflowError& e) {
    CHECK_THAT(e.messages().front(), Catch::Contains("analysis.newton.threads: this key moved to analysis.threads"));
  }
  CHECK(load_workflow(kOneCrease, {"analysis.threads=2", "analysis.linear_solver=dense"}, loader).path.threads == 2);
}
